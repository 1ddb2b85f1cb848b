#!/usr/bin/env python3
"""The link-length optimization of `gaitcam optimize` as an independent numpy/scipy implementation:
the baseline of GitHub issue 6.

Problem (the reference design designs/thesis_foot_release.toml with its own 0.6 in roller, i.e. its
[optimize] section without "roller": `gaitcam optimize ... --set 'optimize.variables=["r1","r3","r4"]'`):
minimise the cam's outer radius, the largest outer-flank radius over both legs' samples + the rim (5 mm),
over r1, r3, r4 within 0.6x .. 1.6x of the design's values, subject at every sample of both legs to

  assembly          (c / r3)^2 - (1 - m)^2 <= 0                 m = 1e-3 (gaitcam's ASSEMBLY_MARGIN)
  pressure angle    +-alpha / 30 deg - 1 <= 0
  flank curvature   +-kappa rho_f (1.5 + 1) - 1 <= 0            rho_f = roller radius 0.3 in
  transmission      1 - mu / 40 deg <= 0,  mu / 140 deg - 1 <= 0
  least r2          1 - r2 / r2_min <= 0                        r2_min from the shaft check (22.04 mm)
  contact stress    F / F_flat - (1 -+ rho_f kappa) <= 0         Hertz line contact on both flanks, for
                                                                 F = |N| and F = the simulated 7245 N
  where |N| = M |cos(theta3 - theta2)| / (r4 |sin(theta3 - theta4)| cos(alpha)), M = 77.5 N*m (the load
  envelope), F_flat = pi l c p_allow^2 rho_f with the roller width l and the allowable p_allow from
  `gaitcam check` (11 mm, 2055 MPa) and c = sum (1 - nu^2) / E of the default cam and roller materials

solved as g + 1e-6 <= 0 (gaitcam's back-off, so that an active limit ends just inside), in the epigraph
form of gaitcam (src/optimize/problem.rs): variables xi in [0, 1]^3 (r = lower +
(upper - lower) xi) and zeta in [0, 1e3]; minimise zeta subject to the rows above and
outer_i / scale - zeta <= 0 at every sample i, scale = the starting design's outer radius. Start: the
design's r1, r3, r4 normalised (xi = 0.4 each) and zeta = 1, as gaitcam's second SQP start.

Model, written from the equations (brief sections 2 and 3, docs/theory.md), not from gaitcam's code:

  hip series  the thesis convention: all 51 samples of the Winter table are one period (t_n = n / 51);
              the hip column negated, fitted by np.fft.rfft with harmonics 1, 2, 3, 5, 8, 10, and
              theta4 = -(series) * pi / 180; the left leg fitted to the samples circularly shifted by 25
              (x'_n = x_((n + 25) mod 51)). Samples t = i / 100, i = 0..99 (the closed sampling's
              t = 1 repeats t = 0), both legs: 200 rows per rule.
  closed form c = r1 sin(theta1 - theta2) + r4 sin(theta4 - theta2) - e, g = sqrt(r3^2 - c^2),
              r2 = r1 cos(theta1 - theta2) + r4 cos(theta4 - theta2) - g (outward branch),
              theta3 = theta2 + atan2(c, g); d/dtheta4 by hand, then the chain rule to t, then phi = 2 pi t.
  cam         pitch curve P(phi) = R(phi) (r2 u + e n) and its first two derivatives, curvature
              (P' x P'') / |P'|^3, outer flank P - rho_f J P' / |P'|, pressure angle atan2(r2' - e, r2),
              transmission angle |wrap(theta3 - theta4)|.

Solved with scipy.optimize.minimize(method="SLSQP"): the objective's gradient is exact (it is zeta), the
constraint Jacobian is scipy's default forward difference, ftol 1e-12 (scipy's default 1e-6 stops
with r1 about 2e-9 short; both runs are printed). Evaluations are counted as gaitcam counts
them: one per design point xi evaluated (perturbing only zeta needs no new model evaluation, a cache
sees to that). Wall time: the best of 5 solves, each including the fit.

    python3 benches/optimize_scipy.py                # solve, time, compare with gaitcam (cargo run --release)
    python3 benches/optimize_scipy.py --gaitcam target/release/gaitcam
    python3 benches/optimize_scipy.py --no-compare
    python3 benches/optimize_scipy.py --starts 30    # also SLSQP from 30 random starts (untimed)
    OPENBLAS_NUM_THREADS=2 python3 benches/optimize_scipy.py   # default here: 1 (see below)

scipy: `python3 -m pip install scipy` if missing.
"""

import argparse
import json
import os
import platform
import re
import shlex
import subprocess
import sys
import time
import tomllib
from pathlib import Path

# scipy's SLSQP does its subproblems with OpenBLAS, whose worker threads cost more than they save on
# a small, loaded machine (on the 2 shared cores of docs/performance.md: about 17 ms per optimization
# with one thread, 60 to 125 ms with two). One thread unless the environment says otherwise; printed.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

try:
    import numpy as np
    import scipy
    from scipy.optimize import minimize
except ImportError:  # pragma: no cover
    sys.exit("numpy/scipy missing: python3 -m pip install scipy")

ROOT = Path(__file__).resolve().parent.parent
DESIGN = ROOT / "designs" / "thesis_foot_release.toml"
TAU = 2.0 * np.pi

# Exact unit factors (as gaitcam's src/core/units/table.rs) for the quantities of the design file.
UNITS = {"m": 1.0, "mm": 1e-3, "in": 0.0254, "rad": 1.0, "deg": np.pi / 180.0, "s": 1.0, "N": 1.0}

ASSEMBLY_MARGIN = 1e-3   # gaitcam's tolerance::ASSEMBLY_MARGIN: |c| / r3 <= 1 - m
RIM_WIDTH_M = 0.005      # hip-cam.rim-width default (src/design/validate.rs)
EPIGRAPH_MAX = 1e3       # upper bound of zeta (gaitcam's tolerance::EPIGRAPH_MAX)
BACKOFF = 1e-6           # gaitcam's tolerance::CONSTRAINT_BACKOFF: the rows are solved as g + b <= 0
# Least r2 if gaitcam is not run: the larger of the two legs' shaft-check bounds (`gaitcam check
# designs/thesis_foot_release.toml --format json`, legs.*.shaft.r2_lower_bound_m; gaitcam's
# limits_from_checks takes the larger).
R2_MIN_FALLBACK_M = 0.022042986763305662
# Contact figures if gaitcam is not run: legs.*.contact.roller_width_m and allowable_pa of `gaitcam check`.
WIDTH_FALLBACK_M = 0.011
ALLOWABLE_FALLBACK_PA = 298.0e3 * 6894.757293168361  # 298 ksi, RBC's allowable at HRC 58
# The default materials of docs/design-file.md: AISI 8620 cam (Shigley A-5: 207 GPa, 0.292) and an SAE
# 52100 roller (208 GPa, 0.3).
COMPLIANCE_PER_PA = (1 - 0.292**2) / 207e9 + (1 - 0.3**2) / 208e9
VARIABLES = '["r1","r3","r4"]'  # the design's own roller (no "roller" variable)

REPEATS = 5
AGREEMENT = 1e-6         # relative, optimum variables and outer radius


def quantity(text):
    """'5 in' -> 0.127 (SI)."""
    m = re.fullmatch(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(\S+)\s*", str(text))
    if not m or m.group(2) not in UNITS:
        raise ValueError(f"cannot read {text!r}")
    return float(m.group(1)) * UNITS[m.group(2)]


def load_design(path):
    """What the optimization needs from the design file, SI."""
    d = tomllib.loads(Path(path).read_text())
    g, c, lim = d["gait"], d["hip-cam"], d["limits"]
    assert g.get("data", "winter") == "winter" and g["period"] == "thesis"
    assert g["hip"].get("method", "least-squares") == "least-squares"
    assert g["opposite-leg"]["method"] == "sample-shift"
    assert c.get("branch", "outward") == "outward" and c["sampling"] == "closed"
    o = d.get("optimize", {})
    # The roller and the drive parts are discrete choices; the problem here is the three link lengths
    # with the design's own roller.
    discrete = {"roller", "foot-release-motor", "worm-set", "hip-motor"}
    assert set(o) <= {"variables"} and set(o.get("variables", [])) <= {"r1", "r3", "r4"} | discrete, \
        "only the default bounds, objective and seed are implemented here"
    assert quantity(c.get("crank-offset", "0 deg")) == 0.0
    out = {
        "column": g["hip"]["column"],
        "harmonics": np.array(g["hip"]["harmonics"]),
        "negate": g["hip"]["negate"],
        "shift": g["opposite-leg"]["shift-samples"],
        "samples": c["samples"],
        "theta1": quantity(c["theta1"]),
        "theta2": quantity(c["theta2"]),
        "e": quantity(c.get("guide-offset", "0 m")),
        "rho_f": 0.5 * quantity(c["roller-diameter"]),
        "rim": quantity(c["rim-width"]) if "rim-width" in c else RIM_WIDTH_M,
        "alpha_max": quantity(lim["pressure-angle-max"]),
        "k1": lim["flank-curvature-ratio-min"] + 1.0,
        "mu_min": quantity(lim["transmission-angle-min"]),
        "mu_max": quantity(lim["transmission-angle-max"]),
        "moment": quantity(d["load-case"]["hip-moment-peak"].replace("N*m", "N")),
        "f_sim": quantity(d["load-case"]["follower-force-peak"]),
    }
    start = np.array([quantity(c[k]) for k in ("r1", "r3", "r4")])
    out["start"] = start
    out["lower"], out["upper"] = 0.6 * start, 1.6 * start  # the [optimize] default bounds
    return out


def winter_column(column):
    """One column of data/winter_natural_cadence_angles.csv (51 samples, 0 % .. 100 %), degrees."""
    lines = [l for l in (ROOT / "data" / "winter_natural_cadence_angles.csv").read_text().splitlines()
             if l and not l.startswith("#")]
    j = lines[0].split(",").index(column)
    return np.array([float(l.split(",")[j]) for l in lines[1:]])


def theta4_jets(design, table_deg):
    """theta4 and its first two derivatives in t at t = i / (samples - 1), i < samples - 1, both legs
    concatenated (right, then left); and the stride fractions."""
    sign = -1.0 if design["negate"] else 1.0
    data = sign * table_deg  # thesis convention: all 51 samples are one period
    k = design["harmonics"]
    n = len(data)
    t = np.arange(design["samples"] - 1) / (design["samples"] - 1)
    w = TAU * k
    cos, sin = np.cos(np.multiply.outer(w, t)), np.sin(np.multiply.outer(w, t))
    jets = []
    for x in (data, np.roll(data, -design["shift"])):
        spectrum = np.fft.rfft(x) / n  # X_k / N = (a_k - i b_k) / 2 for 0 < k < N/2
        mean, a, b = spectrum[0].real, 2.0 * spectrum[k].real, -2.0 * spectrum[k].imag
        f = sign * np.pi / 180.0
        jets.append((f * (mean + a @ cos + b @ sin),
                     f * ((w * b) @ cos - (w * a) @ sin),
                     -f * ((w**2 * a) @ cos + (w**2 * b) @ sin)))
    th = tuple(np.concatenate([jets[0][j], jets[1][j]]) for j in range(3))
    return th, np.concatenate([t, t])


class Model:
    """Per-sample constraint rows and outer radii of a design point, both legs."""

    def __init__(self, design, table_deg, r2_min, contact):
        self.d = design
        self.r2_min = r2_min
        width, allowable = contact
        self.f_flat = np.pi * width * COMPLIANCE_PER_PA * allowable**2 * design["rho_f"]
        (self.th0, self.th1, self.th2), self.t = theta4_jets(design, table_deg)
        dd = self.th0 - design["theta2"]
        self.sd, self.cd = np.sin(dd), np.cos(dd)  # depend on theta4 only, not on r1, r3, r4
        self.rot = np.cos(TAU * self.t), np.sin(TAU * self.t)
        self.evaluations = 0

    def lengths(self, xi):
        return self.d["lower"] + (self.d["upper"] - self.d["lower"]) * np.asarray(xi)

    def evaluate(self, xi):
        """The rows g <= 0 by group, the outer radius (m) per sample, and whether the loop assembles at
        every sample (|c| / r3 < 1 - m), at the normalised point xi."""
        self.evaluations += 1
        d = self.d
        r1, r3, r4 = self.lengths(xi)
        th2g, e, rho_f = d["theta2"], d["e"], d["rho_f"]
        sd, cd, th1, th2 = self.sd, self.cd, self.th1, self.th2
        # Closed form on the outward branch (s = +1) and its derivatives with respect to theta4.
        c = r1 * np.sin(d["theta1"] - th2g) + r4 * sd - e
        margin = 1.0 - ASSEMBLY_MARGIN
        assembles = bool(np.all(np.abs(c) < margin * r3))
        g = np.sqrt(np.maximum(r3 * r3 - c * c, 1e-300))
        r2 = r1 * np.cos(d["theta1"] - th2g) + r4 * cd - g
        c1, c2 = r4 * cd, -r4 * sd
        p1, p2 = -r4 * sd, -r4 * cd
        g1 = -c * c1 / g
        g2 = -(c1 * c1 + c * c2 + g1 * g1) / g
        r2_a, r2_aa = p1 - g1, p2 - g2
        # Chain rule to the stride fraction t, then to the cam angle phi = 2 pi t.
        dr = r2_a * th1 / TAU
        ddr = (r2_aa * th1 * th1 + r2_a * th2) / TAU**2
        theta3 = th2g + np.arctan2(c, g)
        alpha = np.arctan2(dr - e, r2)
        mu = np.abs((theta3 - self.th0 + np.pi) % TAU - np.pi)
        # Pitch curve in the cam frame: q = r2 u + e n rotated by phi, with d/dphi and d2/dphi2.
        ux, uy = np.cos(th2g), np.sin(th2g)
        cr, sr = self.rot

        def to_cam(along_u, along_n):
            gx, gy = along_u * ux - along_n * uy, along_u * uy + along_n * ux
            return cr * gx - sr * gy, sr * gx + cr * gy

        px, py = to_cam(r2, e)
        dpx, dpy = to_cam(dr - e, r2)
        ddpx, ddpy = to_cam(ddr - r2, 2.0 * dr - e)
        speed = np.hypot(dpx, dpy)
        kappa = (dpx * ddpy - dpy * ddpx) / speed**3
        # Outer flank: P - rho_f J T, T = P' / |P'|, J (x, y) = (-y, x).
        ox, oy = px - rho_f * (-dpy / speed), py - rho_f * (dpx / speed)
        outer = np.hypot(ox, oy) + d["rim"]
        force = d["moment"] * np.abs(np.cos(theta3 - th2g)) / (
            r4 * np.abs(np.sin(theta3 - self.th0)) * np.cos(alpha))
        rk = rho_f * kappa
        rows = {
            "assembly": (c / r3) ** 2 - margin**2,
            "pressure-angle": np.concatenate([alpha / d["alpha_max"] - 1.0, -alpha / d["alpha_max"] - 1.0]),
            "flank-curvature": np.concatenate([kappa * rho_f * d["k1"] - 1.0, -kappa * rho_f * d["k1"] - 1.0]),
            "transmission-min": 1.0 - mu / d["mu_min"],
            "transmission-max": mu / d["mu_max"] - 1.0,
            "least-radius": 1.0 - r2 / self.r2_min,
            "contact-stress": np.concatenate([force / self.f_flat - (1 - rk), force / self.f_flat - (1 + rk)]),
            "contact-simulated": np.concatenate([d["f_sim"] / self.f_flat - (1 - rk),
                                                 d["f_sim"] / self.f_flat - (1 + rk)]),
        }
        return rows, outer, assembles


class Epigraph:
    """The epigraph problem over x = (xi, zeta) with one model evaluation per distinct xi."""

    def __init__(self, model):
        self.model = model
        rows, outer, ok = model.evaluate(self.xi0())
        assert ok, "the starting design assembles"
        self.scale = outer.max()
        self.cache = {}
        self.not_assembled = 0

    def xi0(self):
        d = self.model.d
        return (d["start"] - d["lower"]) / (d["upper"] - d["lower"])

    def rows(self, xi):
        key = np.asarray(xi, dtype=float).tobytes()
        if key not in self.cache:
            if len(self.cache) > 64:
                self.cache.clear()
            rows, outer, ok = self.model.evaluate(xi)
            self.not_assembled += not ok
            self.cache[key] = (np.concatenate(list(rows.values())), outer / self.scale)
        return self.cache[key]

    def constraints(self, x):
        """scipy's form: every entry >= 0."""
        g, outer = self.rows(x[:3])
        return -np.concatenate([g + BACKOFF, outer - x[3]])

    def x0(self):
        return np.append(self.xi0(), 1.0)


def slsqp(problem, x0, ftol):
    """SLSQP on the epigraph problem from x0."""
    return minimize(
        lambda x: x[3],
        x0,
        jac=lambda x: np.array([0.0, 0.0, 0.0, 1.0]),
        method="SLSQP",
        bounds=[(0.0, 1.0)] * 3 + [(0.0, EPIGRAPH_MAX)],
        constraints=[{"type": "ineq", "fun": problem.constraints}],
        options={"maxiter": 200, "ftol": ftol},
    )


def solve(design, table_deg, r2_min, contact, ftol):
    """Builds the problem (fit included) and runs SLSQP from the starting design."""
    model = Model(design, table_deg, r2_min, contact)
    problem = Epigraph(model)
    return slsqp(problem, problem.x0(), ftol), model, problem


def random_starts(design, table_deg, r2_min, contact, ftol, count, seed):
    """SLSQP from `count` random points of the box where the loop assembles (zeta lifted to the peak):
    how often it converges, and to which cam outer radii. What gaitcam's global phase is for."""
    model = Model(design, table_deg, r2_min, contact)
    problem = Epigraph(model)
    rng = np.random.default_rng(seed)
    found, failed, tried = [], 0, 0
    while tried < count:
        xi = rng.random(3)
        with np.errstate(all="ignore"):  # points that do not assemble give infinities; SLSQP copes
            _, outer, ok = model.evaluate(xi)
            if not ok:
                continue
            tried += 1
            r = slsqp(problem, np.append(xi, outer.max() / problem.scale), ftol)
            g, _ = problem.rows(np.clip(r.x[:3], 0.0, 1.0))
        if r.status == 0 and g.max() <= 1e-9:
            found.append(1e3 * r.x[3] * problem.scale)
        else:
            failed += 1
    return found, failed


def summary(model, xi):
    """Worst row per group and the outer radius at xi (SI)."""
    rows, outer, ok = model.evaluate(xi)
    worst = {k: (v.max(), model.t[np.argmax(v) % len(model.t)]) for k, v in rows.items()}
    return worst, outer.max(), ok


# gaitcam names each constraint group by the id of the check for the same rule (src/optimize/evaluate.rs).
GROUP_OF_CHECK = {
    "assembly": "assembly",
    "pressure_angle": "pressure-angle",
    "flank_curvature": "flank-curvature",
    "transmission_angle.min": "transmission-min",
    "transmission_angle.max": "transmission-max",
    "shaft.r2_min": "least-radius",
    "contact": "contact-stress",
    "contact.simulated_force": "contact-simulated",
}


def gaitcam_json(command, args):
    """gaitcam's JSON output (exit 1 = ran, a check failed or infeasible: still a report)."""
    run = subprocess.run(shlex.split(command) + ["-q"] + args, cwd=ROOT, capture_output=True, text=True)
    if run.returncode not in (0, 1) or not run.stdout.strip():
        sys.exit(f"{command} {' '.join(args)} failed ({run.returncode}):\n{run.stderr}")
    return json.loads(run.stdout)


def rel(a, b):
    return abs(a - b) / abs(b)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gaitcam", default="cargo run --release -q --",
                    help="how to run gaitcam (default: %(default)s)")
    ap.add_argument("--no-compare", action="store_true", help="do not run gaitcam")
    ap.add_argument("--ftol", type=float, default=1e-12,
                    help="SLSQP's ftol (default %(default)s; scipy's own default 1e-6 stops early)")
    ap.add_argument("--starts", type=int, default=0, metavar="N",
                    help="also run SLSQP from N random starts that assemble (seed 1), untimed")
    args = ap.parse_args()
    print(f"numpy {np.__version__}, scipy {scipy.__version__}, Python {platform.python_version()}, "
          f"{platform.machine()}, OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}")

    design = load_design(DESIGN)
    table = winter_column(design["column"])
    if args.no_compare:
        r2_min, ref = R2_MIN_FALLBACK_M, None
        contact = (WIDTH_FALLBACK_M, ALLOWABLE_FALLBACK_PA)
    else:
        # The study's load case (77.5 N*m envelope, 7245 N), as the model here writes it: gaitcam's own
        # default sizes the parts from the walking dynamics instead.
        override = ["--set", "load-case.use=override"]
        check = gaitcam_json(args.gaitcam, ["check", str(DESIGN), "--format", "json"] + override)
        r2_min = max(leg["shaft"]["r2_lower_bound_m"] for leg in check["legs"].values())
        legs = list(check["legs"].values())
        contact = (legs[0]["contact"]["roller_width_m"], legs[0]["contact"]["allowable_pa"])
        ref = gaitcam_json(args.gaitcam, ["optimize", str(DESIGN), "--seed", "7", "--format", "json",
                                          "--set", f"optimize.variables={VARIABLES}"] + override)["outcome"]
    print(f"least r2 {1e3 * r2_min:.6f} mm; contact: roller width {1e3 * contact[0]:.3f} mm, "
          f"allowable {contact[1] / 1e6:.1f} MPa")

    for ftol in (1e-6, args.ftol):
        result, model, problem = solve(design, table, r2_min, contact, ftol)
        xi = np.clip(result.x[:3], 0.0, 1.0)
        r = model.lengths(xi)
        evaluations = model.evaluations
        worst, outer, _ = summary(model, xi)
        print(f"\nSLSQP, ftol {ftol:g}: {result.message} (status {result.status}), {result.nit} iterations, "
              f"{evaluations} model evaluations (scipy: nfev {result.nfev}, njev {result.njev}); "
              f"points that do not assemble: {problem.not_assembled}")
        print(f"  optimum r1 {1e3 * r[0]:.9f} mm, r3 {1e3 * r[1]:.9f} mm, r4 {1e3 * r[2]:.9f} mm "
              f"(xi {xi[0]:.12f} {xi[1]:.12f} {xi[2]:.12f}); cam outer radius {1e3 * outer:.9f} mm")
    for k, (v, t) in worst.items():
        print(f"  {k:17s} worst g {v:+.3e} at t = {t:.2f}")

    times = []
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        solve(design, table, r2_min, contact, args.ftol)
        times.append(time.perf_counter() - t0)
    per_eval = []
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        for _ in range(200):
            model.evaluate(xi)
        per_eval.append((time.perf_counter() - t0) / 200)
    print(f"\nwall time (ftol {args.ftol:g}), best of {REPEATS}: {1e3 * min(times):.2f} ms per optimization "
          f"(all: {', '.join(f'{1e3 * t:.2f}' for t in times)} ms); one model evaluation "
          f"{1e6 * min(per_eval):.1f} us, so the model is about {1e3 * evaluations * min(per_eval):.1f} ms "
          f"of it and scipy's SLSQP (its QP subproblems, {len(problem.constraints(result.x))} rows) the rest")

    if args.starts:
        found, failed = random_starts(design, table, r2_min, contact, args.ftol, args.starts, seed=1)
        radii = ", ".join(f"{v:.6f}" for v in sorted(set(np.round(found, 6))))
        print(f"\nSLSQP from {args.starts} random starts (seed 1): {len(found)} converged to a feasible point "
              f"(cam outer radius {radii} mm), {failed} stopped infeasible or failed")

    if ref is None:
        return
    g_opt = ref["optimum"]
    gx = np.array([v["value_si"] for v in g_opt["variables"]])
    g_outer = g_opt["objective_terms"][0]["value_si"]
    print(f"\ngaitcam optimize --seed 7: {ref['result']['status']}, {ref['evaluations']} evaluations "
          f"({ref['global_evaluations']} global), local stop {ref['local_stop']}")
    worst_diff = 0.0
    for name, ours, theirs in zip(("r1", "r3", "r4"), r, gx):
        worst_diff = max(worst_diff, rel(ours, theirs))
        print(f"  {name}  scipy {1e3 * ours:.9f} mm  gaitcam {1e3 * theirs:.9f} mm  rel {rel(ours, theirs):.1e}")
    worst_diff = max(worst_diff, rel(outer, g_outer))
    print(f"  cam outer radius  scipy {1e3 * outer:.9f} mm  gaitcam {1e3 * g_outer:.9f} mm  "
          f"rel {rel(outer, g_outer):.1e}")
    # The model itself, at gaitcam's two points: the outer radius and every group's worst row.
    model_diff = 0.0
    for label, cand in (("start", ref["start"]), ("optimum", g_opt)):
        xi_g = (np.array([v["value_si"] for v in cand["variables"]]) - design["lower"]) / (
            design["upper"] - design["lower"])
        w, o, _ = summary(model, xi_g)
        model_diff = max(model_diff, rel(o, cand["objective_terms"][0]["value_si"]))
        for grp in cand["constraints"]:
            model_diff = max(model_diff, abs(w[GROUP_OF_CHECK[grp["group"]]][0] - grp["worst_g"]))
    print(f"  this model at gaitcam's start and optimum: outer radius and worst g per group agree with "
          f"gaitcam's report to {model_diff:.1e}")
    verdict = "agree" if worst_diff <= AGREEMENT else "DO NOT agree"
    print(f"  optima {verdict} (largest relative difference {worst_diff:.1e}, tolerance {AGREEMENT:.0e})")


if __name__ == "__main__":
    main()
