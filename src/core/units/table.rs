//! The unit table: every unit gaitcam reads, its dimension and its exact factor to SI.

use std::fmt;

/// The physical dimension a design-file value must have.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Dimension {
    /// Length, SI unit m.
    Length,
    /// Plane angle, SI unit rad.
    Angle,
    /// Force, SI unit N.
    Force,
    /// Moment or torque, SI unit N*m.
    Torque,
    /// Time, SI unit s.
    Time,
    /// Power, SI unit W.
    Power,
    /// Mass, SI unit kg.
    Mass,
    /// Pressure, stress or elastic modulus, SI unit Pa.
    Pressure,
    /// Angular speed, SI unit rad/s.
    AngularSpeed,
    /// Linear speed, SI unit m/s.
    Speed,
    /// Contact or spring stiffness, SI unit N/m.
    Stiffness,
    /// Viscous damping coefficient, SI unit N*s/m.
    Damping,
    /// Density, SI unit kg/m^3.
    Density,
}

impl Dimension {
    /// The SI unit gaitcam uses inside.
    pub fn si_unit(self) -> &'static str {
        match self {
            Dimension::Length => "m",
            Dimension::Angle => "rad",
            Dimension::Force => "N",
            Dimension::Torque => "N*m",
            Dimension::Time => "s",
            Dimension::Power => "W",
            Dimension::Mass => "kg",
            Dimension::Pressure => "Pa",
            Dimension::AngularSpeed => "rad/s",
            Dimension::Speed => "m/s",
            Dimension::Stiffness => "N/m",
            Dimension::Damping => "N*s/m",
            Dimension::Density => "kg/m^3",
        }
    }

    /// A valid example value, for error messages.
    pub fn example(self) -> &'static str {
        match self {
            Dimension::Length => "5 in",
            Dimension::Angle => "-90 deg",
            Dimension::Force => "7245 N",
            Dimension::Torque => "77.5 N*m",
            Dimension::Time => "1.1 s",
            Dimension::Power => "485 W",
            Dimension::Mass => "73.5 kg",
            Dimension::Pressure => "200 GPa",
            Dimension::AngularSpeed => "100 rpm",
            Dimension::Speed => "1e-5 m/s",
            Dimension::Stiffness => "25000 N/m",
            Dimension::Damping => "200 N*s/m",
            Dimension::Density => "7850 kg/m^3",
        }
    }
}

impl fmt::Display for Dimension {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = match self {
            Dimension::Length => "length",
            Dimension::Angle => "angle",
            Dimension::Force => "force",
            Dimension::Torque => "torque",
            Dimension::Time => "time",
            Dimension::Power => "power",
            Dimension::Mass => "mass",
            Dimension::Pressure => "pressure",
            Dimension::AngularSpeed => "angular speed",
            Dimension::Speed => "speed",
            Dimension::Stiffness => "stiffness",
            Dimension::Damping => "damping coefficient",
            Dimension::Density => "density",
        };
        f.write_str(name)
    }
}

/// One inch in metres (exact by definition).
pub const INCH_M: f64 = 0.0254;
/// International avoirdupois pound-force: 0.45359237 kg * 9.80665 m/s^2 (exact by definition).
pub const LBF_N: f64 = 4.448_221_615_260_5;
/// One lbf*in in N*m (exact from the lbf and the inch).
pub const N_M_PER_LBF_IN: f64 = LBF_N * INCH_M;
/// One psi (lbf / in^2) in Pa (exact from the lbf and the inch).
pub const PA_PER_PSI: f64 = LBF_N / (INCH_M * INCH_M);
/// One foot per minute in m/s (exact).
pub const M_S_PER_FT_MIN: f64 = 12.0 * INCH_M / 60.0;
const DEG_RAD: f64 = std::f64::consts::PI / 180.0;

/// (unit, dimension, factor to SI, offset to SI). Matching is exact; a few spellings are listed twice.
const UNITS: &[(&str, Dimension, f64, f64)] = &[
    ("m", Dimension::Length, 1.0, 0.0),
    ("cm", Dimension::Length, 0.01, 0.0),
    ("mm", Dimension::Length, 0.001, 0.0),
    ("um", Dimension::Length, 1e-6, 0.0),
    ("in", Dimension::Length, INCH_M, 0.0),
    ("ft", Dimension::Length, 12.0 * INCH_M, 0.0),
    ("rad", Dimension::Angle, 1.0, 0.0),
    ("deg", Dimension::Angle, DEG_RAD, 0.0),
    ("N", Dimension::Force, 1.0, 0.0),
    ("kN", Dimension::Force, 1000.0, 0.0),
    ("lbf", Dimension::Force, LBF_N, 0.0),
    ("N*m", Dimension::Torque, 1.0, 0.0),
    ("N m", Dimension::Torque, 1.0, 0.0),
    ("Nm", Dimension::Torque, 1.0, 0.0),
    ("N*mm", Dimension::Torque, 0.001, 0.0),
    ("lbf*in", Dimension::Torque, LBF_N * INCH_M, 0.0),
    ("lbf*ft", Dimension::Torque, LBF_N * 12.0 * INCH_M, 0.0),
    ("oz*in", Dimension::Torque, LBF_N * INCH_M / 16.0, 0.0),
    ("s", Dimension::Time, 1.0, 0.0),
    ("ms", Dimension::Time, 0.001, 0.0),
    ("min", Dimension::Time, 60.0, 0.0),
    ("W", Dimension::Power, 1.0, 0.0),
    ("kW", Dimension::Power, 1000.0, 0.0),
    ("hp", Dimension::Power, 745.699_871_582_270_2, 0.0),
    ("kg", Dimension::Mass, 1.0, 0.0),
    ("g", Dimension::Mass, 0.001, 0.0),
    ("lb", Dimension::Mass, 0.453_592_37, 0.0),
    ("Pa", Dimension::Pressure, 1.0, 0.0),
    ("kPa", Dimension::Pressure, 1e3, 0.0),
    ("MPa", Dimension::Pressure, 1e6, 0.0),
    ("GPa", Dimension::Pressure, 1e9, 0.0),
    ("psi", Dimension::Pressure, LBF_N / (INCH_M * INCH_M), 0.0),
    (
        "ksi",
        Dimension::Pressure,
        1000.0 * LBF_N / (INCH_M * INCH_M),
        0.0,
    ),
    ("rad/s", Dimension::AngularSpeed, 1.0, 0.0),
    ("deg/s", Dimension::AngularSpeed, DEG_RAD, 0.0),
    (
        "rpm",
        Dimension::AngularSpeed,
        2.0 * std::f64::consts::PI / 60.0,
        0.0,
    ),
    ("m/s", Dimension::Speed, 1.0, 0.0),
    ("mm/s", Dimension::Speed, 0.001, 0.0),
    ("km/h", Dimension::Speed, 1.0 / 3.6, 0.0),
    ("N/m", Dimension::Stiffness, 1.0, 0.0),
    ("kN/m", Dimension::Stiffness, 1000.0, 0.0),
    ("N/mm", Dimension::Stiffness, 1000.0, 0.0),
    ("lbf/in", Dimension::Stiffness, LBF_N / INCH_M, 0.0),
    ("N*s/m", Dimension::Damping, 1.0, 0.0),
    ("kN*s/m", Dimension::Damping, 1000.0, 0.0),
    ("lbf*s/in", Dimension::Damping, LBF_N / INCH_M, 0.0),
    ("kg/m^3", Dimension::Density, 1.0, 0.0),
    ("g/cm^3", Dimension::Density, 1000.0, 0.0),
    (
        "lb/in^3",
        Dimension::Density,
        0.453_592_37 / (INCH_M * INCH_M * INCH_M),
        0.0,
    ),
];

/// Looks a unit up: its dimension, factor and offset to SI.
pub(super) fn lookup(unit: &str) -> Option<(Dimension, f64, f64)> {
    UNITS
        .iter()
        .find(|(name, ..)| *name == unit)
        .map(|&(_, d, f, o)| (d, f, o))
}

/// The names of the units of one dimension, in table order.
pub fn unit_names(dimension: Dimension) -> Vec<&'static str> {
    UNITS
        .iter()
        .filter(|(_, d, ..)| *d == dimension)
        .map(|(n, ..)| *n)
        .collect()
}
