//! The figures of a catalog row as serde reads them: [`Quantity`], a figure written with its unit
//! ("16 mm", "3660 N", "80 oz*in") and converted to SI by `core::units::parse_si`, the parser the design
//! file uses; [`Positive`], a bare number > 0 whose unit is in the field's name (`rotor-inertia-g-cm2`,
//! `gear-ratio`). Both are finite and > 0: every catalog figure is a size, a rating or a ratio.
//!
//! A wrong value is a serde error that quotes it ("\"8000 mm\" is a length, expected a force ..."); the
//! reader (`read`) adds the catalog, the row and the field.

use std::fmt;
use std::marker::PhantomData;

use serde::de::{self, Deserialize, Deserializer, Visitor};

use crate::core::units::{parse_si, Dimension};

/// The dimension a [`Quantity`] field is read in (a marker type per dimension).
pub trait Dim {
    /// The dimension.
    const DIMENSION: Dimension;
}

macro_rules! dims {
    ($($name:ident),*) => {$(
        #[doc = concat!("Marker of `Dimension::", stringify!($name), "`.")]
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct $name;
        impl Dim for $name {
            const DIMENSION: Dimension = Dimension::$name;
        }
    )*};
}
dims!(Length, Angle, Force, Torque, Power, AngularSpeed);

/// A catalog figure with its unit, in SI (finite, > 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity<D> {
    si: f64,
    dim: PhantomData<D>,
}

impl<D> Quantity<D> {
    /// The value in SI units (m, rad, N, N*m, W, rad/s).
    pub fn si(self) -> f64 {
        self.si
    }
}

struct QuantityVisitor<D>(PhantomData<D>);

impl<D: Dim> Visitor<'_> for QuantityVisitor<D> {
    type Value = Quantity<D>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "a {} with its unit, as text, e.g. \"{}\"",
            D::DIMENSION,
            D::DIMENSION.example()
        )
    }

    fn visit_str<E: de::Error>(self, text: &str) -> Result<Self::Value, E> {
        let si = parse_si(text, D::DIMENSION).map_err(E::custom)?;
        if si.is_finite() && si > 0.0 {
            Ok(Quantity {
                si,
                dim: PhantomData,
            })
        } else {
            Err(E::custom(format!("must be > 0, got \"{text}\"")))
        }
    }
}

impl<'de, D: Dim> Deserialize<'de> for Quantity<D> {
    fn deserialize<De: Deserializer<'de>>(d: De) -> Result<Self, De::Error> {
        d.deserialize_any(QuantityVisitor(PhantomData))
    }
}

/// A bare catalog number (its unit in the field's name), finite and > 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Positive(pub f64);

impl<'de> Deserialize<'de> for Positive {
    fn deserialize<De: Deserializer<'de>>(d: De) -> Result<Self, De::Error> {
        let x = f64::deserialize(d)?;
        if x.is_finite() && x > 0.0 {
            Ok(Self(x))
        } else {
            Err(de::Error::custom(format!("must be a number > 0, got {x}")))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    struct Row {
        width: Quantity<Length>,
        rating: Option<Quantity<Force>>,
    }

    fn row(text: &str) -> Result<Row, String> {
        toml::from_str::<Row>(text).map_err(|e| e.message().to_string())
    }

    /// A figure is read with the design file's unit parser, into SI.
    #[test]
    fn a_quantity_reads_its_unit_into_si() {
        let r = row("width = \"0.75 in\"\nrating = \"1000 lbf\"").unwrap();
        assert!((r.width.si() - 0.01905).abs() < 1e-15);
        assert!((r.rating.unwrap().si() - 4_448.221_615_260_5).abs() < 1e-9);
        assert!(row("width = \"16 mm\"").unwrap().rating.is_none());
    }

    /// Each wrong value is refused with the value and what was expected: the wrong dimension, no unit,
    /// a bare number, zero, and a number that is not finite.
    #[test]
    fn a_quantity_says_which_value_is_wrong() {
        let e = row("width = \"5 N\"").unwrap_err();
        assert!(
            e.contains("\"5 N\"") && e.contains("expected a length"),
            "{e}"
        );
        let e = row("width = \"5\"").unwrap_err();
        assert!(e.contains("\"5\" has no unit"), "{e}");
        let e = row("width = 5").unwrap_err();
        assert!(e.contains("with its unit") && e.contains("\"5 in\""), "{e}");
        let e = row("width = \"0 mm\"").unwrap_err();
        assert!(e.contains("must be > 0, got \"0 mm\""), "{e}");
        let e = row("width = \"inf mm\"").unwrap_err();
        assert!(e.contains("inf"), "{e}");
    }

    /// A bare number must be finite and > 0.
    #[test]
    fn a_positive_number_refuses_zero_and_nan() {
        #[derive(Debug, serde::Deserialize)]
        struct R {
            #[allow(dead_code)]
            x: Positive,
        }
        assert_eq!(toml::from_str::<R>("x = 3").unwrap().x, Positive(3.0));
        for bad in ["x = 0", "x = -1.5", "x = nan"] {
            let e = toml::from_str::<R>(bad).unwrap_err();
            assert!(e.message().contains("must be a number > 0"), "{bad}: {e}");
        }
    }
}
