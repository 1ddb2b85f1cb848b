#!/usr/bin/env python3
"""The hip cam of one leg as a vectorised numpy closed form: the baseline of GitHub issue 3, item 10.

An independent implementation of what `gaitcam cam` computes per sample, written the way a user would
write it in numpy (no Newton, no self-intersection test):

  hip series  theta4(t) = sign * pi/180 * (mean + sum_k a_k cos(2 pi k t) + b_k sin(2 pi k t)), with its
              first three derivatives in t; the coefficients from np.fft.rfft of the gait table (on an
              equispaced grid the least-squares fit of a harmonic subset below N/2 is the DFT).
  closed form r3 sin(theta3 - theta2) = c = r1 sin(theta1 - theta2) + r4 sin(theta4 - theta2) - e,
              r2 = r1 cos(theta1 - theta2) + r4 cos(theta4 - theta2) - s sqrt(r3^2 - c^2), s = +1 outward;
              derivatives of r2 in t by the chain rule through c(t) and g(t) = sqrt(r3^2 - c^2).
  cam         pressure angle atan2(dr2/dphi - e, r2); the pitch curve rotated into the cam frame by
              2 pi t with its first two derivatives; curvature (P' x P'') / |P'|^3; flank offsets
              P +- rho_f J T; transmission angle |wrap(theta3 - theta4)|; SVAJ; the min/max reductions.

It checks its figures against `gaitcam cam DESIGN --format json --samples N` (to 1e-9 relative) and times
the kernel with timeit (best of several repeats) at 101 and 3600 samples, printing ns per sample.

    python3 benches/numpy_cam.py                  # compare + time (runs `cargo run --release`)
    python3 benches/numpy_cam.py --gaitcam target/release/gaitcam
    python3 benches/numpy_cam.py --no-compare     # timing only

numpy: `python3 -m pip install numpy` if missing. OPENBLAS_CORETYPE (set on some machines to pick
OpenBLAS's kernels) is irrelevant here: the work is element-wise ufuncs; only the 6-harmonic series
sums go through a small matrix-vector product. The script prints it anyway.
"""

import argparse
import json
import os
import platform
import re
import shlex
import subprocess
import sys
import timeit
import tomllib
from pathlib import Path

try:
    import numpy as np
except ImportError:  # pragma: no cover
    sys.exit("numpy is missing: python3 -m pip install numpy")

ROOT = Path(__file__).resolve().parent.parent
TAU = 2.0 * np.pi

# Exact factors of the units the two example designs use (as gaitcam's src/core/units/table.rs).
UNITS = {"m": 1.0, "mm": 1e-3, "in": 0.0254, "rad": 1.0, "deg": np.pi / 180.0, "s": 1.0}

# The sample counts of issue 3.
SAMPLES = (101, 3600)

# Agreement required with gaitcam's figures.
RELATIVE_TOLERANCE = 1e-9


def quantity(text):
    """'5 in' (or '5in') -> 0.127 (SI)."""
    m = re.fullmatch(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(\S+)\s*", str(text))
    if not m or m.group(2) not in UNITS:
        raise ValueError(f"cannot read {text!r} (units known here: {', '.join(UNITS)})")
    return float(m.group(1)) * UNITS[m.group(2)]


def load_design(path):
    """The numbers of a design file that the cam needs, in SI."""
    d = tomllib.loads(Path(path).read_text())
    g, c = d["gait"], d["hip-cam"]
    assert g.get("data", "winter") == "winter", "only the embedded Winter table is supported"
    assert g["hip"].get("method", "least-squares") == "least-squares"
    assert c.get("branch", "outward") == "outward"
    return {
        "name": d["name"],
        "period": g["period"],  # "exact": drop the repeated 100 % sample; "thesis": all 51 samples
        "stride_period_s": quantity(g["stride-period"]),
        "column": g["hip"]["column"],
        "harmonics": np.array(g["hip"]["harmonics"]),
        "negate": g["hip"]["negate"],
        "opposite_leg": g["opposite-leg"],
        "samples": c["samples"],
        "sampling": c["sampling"],
        "r1": quantity(c["r1"]),
        "r3": quantity(c["r3"]),
        "r4": quantity(c["r4"]),
        "theta1": quantity(c["theta1"]),
        "theta2": quantity(c["theta2"]),
        "e": quantity(c.get("guide-offset", "0 m")),
        "s": 1.0,  # outward branch
        "rho_f": 0.5 * quantity(c["roller-diameter"]),
    }


def winter_column(column):
    """One column of data/winter_natural_cadence_angles.csv (51 samples, 0 % .. 100 %)."""
    path = ROOT / "data" / "winter_natural_cadence_angles.csv"
    lines = [l for l in path.read_text().splitlines() if l and not l.startswith("#")]
    header = lines[0].split(",")
    j = header.index(column)
    return np.array([float(l.split(",")[j]) for l in lines[1:]])


def fit(samples_deg, harmonics):
    """Least-squares fit of mean + the harmonics to one period of equispaced samples, via the DFT:
    X_k = sum_n x_n exp(-2 pi i k n / N) = N/2 (a_k - i b_k) for 0 < k < N/2, mean = X_0 / N."""
    x = np.asarray(samples_deg, dtype=float)
    spectrum = np.fft.rfft(x) / len(x)
    assert harmonics.max() < len(x) / 2
    return spectrum[0].real, 2.0 * spectrum[harmonics].real, -2.0 * spectrum[harmonics].imag


def hip_series(design, table_deg):
    """(mean, k, a, b, sign) of each leg's series in degrees, {'right': ..., 'left': ...}, from the
    design's gait-table column (51 samples, degrees)."""
    sign = -1.0 if design["negate"] else 1.0
    data = sign * table_deg
    period = data[:-1] if design["period"] == "exact" else data
    k = design["harmonics"]
    right = fit(period, k)
    rule = design["opposite_leg"]
    if rule["method"] == "phase-shift":
        # s'(t) = s(t + dt): a' = a cos(2 pi k dt) + b sin(2 pi k dt), b' = b cos - a sin.
        cs, sn = np.cos(TAU * k * rule["phase-shift"]), np.sin(TAU * k * rule["phase-shift"])
        mean, a, b = right
        left = (mean, a * cs + b * sn, b * cs - a * sn)
    elif rule["method"] == "sample-shift":
        # The study's x'_n = x_((n + shift) mod N) before fitting.
        left = fit(np.roll(period, -rule["shift-samples"]), k)
    else:
        raise ValueError(rule["method"])
    return {leg: (m, k, a, b, sign) for leg, (m, a, b) in (("right", right), ("left", left))}


def stride_fractions(n, sampling):
    """Periodic t = i/N or the study's closed t = i/(N - 1)."""
    return np.arange(n) / (n if sampling == "periodic" else n - 1)


def theta4_jet(t, series):
    """theta4 and its first three derivatives in t (rad per unit stride fraction^j)."""
    mean, k, a, b, sign = series
    f = sign * np.pi / 180.0
    w = TAU * k
    wt = np.multiply.outer(w, t)  # harmonics x samples
    cos, sin = np.cos(wt), np.sin(wt)
    th0 = f * (mean + a @ cos + b @ sin)
    th1 = f * ((w * b) @ cos - (w * a) @ sin)
    th2 = -f * ((w**2 * a) @ cos + (w**2 * b) @ sin)
    th3 = -f * ((w**3 * b) @ cos - (w**3 * a) @ sin)
    return th0, th1, th2, th3


def cam(t, series, d):
    """Everything per sample from theta4(t) to the pitch curve, flanks and SVAJ, and the reductions."""
    r1, r3, r4, e, s, rho_f = d["r1"], d["r3"], d["r4"], d["e"], d["s"], d["rho_f"]
    th2_guide, T = d["theta2"], d["stride_period_s"]
    th0, th1, th2, th3 = theta4_jet(t, series)

    # c(t) = r1 sin(theta1 - theta2) + r4 sin(x) - e and p(t) = r1 cos(theta1 - theta2) + r4 cos(x),
    # x = theta4 - theta2, with derivatives in t by the chain rule (Faa di Bruno to third order).
    x = th0 - th2_guide
    sx, cx = np.sin(x), np.cos(x)
    th1_2 = th1 * th1
    c0 = r1 * np.sin(d["theta1"] - th2_guide) + r4 * sx - e
    c1 = r4 * cx * th1
    c2 = r4 * (cx * th2 - sx * th1_2)
    c3 = r4 * (cx * (th3 - th1_2 * th1) - 3.0 * sx * th1 * th2)
    p0 = r1 * np.cos(d["theta1"] - th2_guide) + r4 * cx
    p1 = -r4 * sx * th1
    p2 = -r4 * (sx * th2 + cx * th1_2)
    p3 = r4 * (sx * (th1_2 * th1 - th3) - 3.0 * cx * th1 * th2)
    if np.any(np.abs(c0) >= r3):
        raise ValueError("no assembly: |c| >= r3")
    # g = sqrt(r3^2 - c^2): g g' = -c c', g g'' + g'^2 = -(c'^2 + c c''),
    # g g''' + 3 g' g'' = -(3 c' c'' + c c''').
    g0 = np.sqrt(r3 * r3 - c0 * c0)
    g1 = -c0 * c1 / g0
    g2 = -(c1 * c1 + c0 * c2 + g1 * g1) / g0
    g3 = -(3.0 * c1 * c2 + c0 * c3 + 3.0 * g1 * g2) / g0
    r2 = p0 - s * g0
    r2_t1, r2_t2, r2_t3 = p1 - s * g1, p2 - s * g2, p3 - s * g3
    if np.any(r2 <= 0.0):
        raise ValueError("r2 <= 0")
    theta3 = th2_guide + np.arctan2(c0, s * g0)

    # Derivatives in the cam angle phi = 2 pi t, and in time.
    dr, ddr = r2_t1 / TAU, r2_t2 / TAU**2
    velocity, acceleration, jerk = r2_t1 / T, r2_t2 / T**2, r2_t3 / T**3
    pressure = np.arctan2(dr - e, r2)
    transmission = np.abs((theta3 - th0 + np.pi) % TAU - np.pi)

    # Roller centre q = r2 u + e n (u the guide direction, n = J u) and d/dphi, d2/dphi2 of it turned
    # into the cam frame by R(2 pi t).
    ux, uy = np.cos(th2_guide), np.sin(th2_guide)
    cr, sr = np.cos(TAU * t), np.sin(TAU * t)

    def to_cam(along_u, along_n):
        gx, gy = along_u * ux - along_n * uy, along_u * uy + along_n * ux
        return cr * gx - sr * gy, sr * gx + cr * gy

    px, py = to_cam(r2, e)
    dpx, dpy = to_cam(dr - e, r2)
    ddpx, ddpy = to_cam(ddr - r2, 2.0 * dr - e)
    speed = np.hypot(dpx, dpy)
    kappa = (dpx * ddpy - dpy * ddpx) / speed**3
    rho = 1.0 / kappa
    # Flanks: P +- rho_f J T, T = P' / |P'|, J (x, y) = (-y, x).
    nx, ny = -dpy / speed, dpx / speed
    inner_x, inner_y = px + rho_f * nx, py + rho_f * ny
    outer_x, outer_y = px - rho_f * nx, py - rho_f * ny
    inner_factor, outer_factor = 1.0 - kappa * rho_f, 1.0 + kappa * rho_f

    return {
        "r2_min_m": r2.min(),
        "r2_max_m": r2.max(),
        "pressure_angle_max_deg": np.degrees(np.abs(pressure).max()),
        "pitch_radius_of_curvature_min_m": np.abs(rho).min(),
        "pitch_convex_radius_min_m": np.where(rho > 0.0, rho, np.inf).min(),
        "inner_flank_radius_min_m": np.abs(inner_factor / kappa).min(),
        "outer_flank_radius_min_m": np.abs(outer_factor / kappa).min(),
        "undercut_samples": int(np.count_nonzero(inner_factor <= 0.0))
        + int(np.count_nonzero(outer_factor <= 0.0)),
        "base_circle_radius_m": np.hypot(inner_x, inner_y).min(),
        "groove_outer_radius_m": np.hypot(outer_x, outer_y).max(),
        "transmission_angle_min_deg": np.degrees(transmission.min()),
        "transmission_angle_max_deg": np.degrees(transmission.max()),
        "follower_velocity_max_m_s": np.abs(velocity).max(),
        "follower_acceleration_max_m_s2": np.abs(acceleration).max(),
        "follower_jerk_max_m_s3": np.abs(jerk).max(),
    }


def one_leg(design, series, n, sampling):
    """What one timed call does: the stride fractions and the cam of one leg."""
    return cam(stride_fractions(n, sampling), series, design)


def gaitcam_json(command, design_path, n, sampling):
    """`gaitcam cam DESIGN --format json --samples N` (exit 1 = a check failed, still a report)."""
    args = shlex.split(command) + ["-q", "cam"]
    if design_path is not None:
        args.append(str(design_path))
    args += ["--format", "json", "--samples", str(n), "--set", f"hip-cam.sampling={sampling}"]
    run = subprocess.run(args, cwd=ROOT, capture_output=True, text=True)
    if run.returncode not in (0, 1) or not run.stdout.strip():
        sys.exit(f"{' '.join(args)} failed ({run.returncode}):\n{run.stderr}")
    return json.loads(run.stdout)


def gaitcam_figures(leg):
    """gaitcam's figures under the names `cam` uses."""
    checks = {c["id"]: c["value"] for c in leg["checks"]}
    out = {k: leg[k] for k in (
        "r2_min_m", "r2_max_m", "pressure_angle_max_deg", "pitch_radius_of_curvature_min_m",
        "base_circle_radius_m", "groove_outer_radius_m", "transmission_angle_min_deg",
        "transmission_angle_max_deg", "follower_velocity_max_m_s", "follower_acceleration_max_m_s2",
        "follower_jerk_max_m_s3")}
    out["pitch_convex_radius_min_m"] = checks["pitch_curvature.convex"]
    out["inner_flank_radius_min_m"] = checks["flank_curvature.inner"]
    out["outer_flank_radius_min_m"] = checks["flank_curvature.outer"]
    out["undercut_samples"] = checks["undercut.inner"] + checks["undercut.outer"]  # ranges, 0 = 0
    return out


def compare(command, cases):
    """Checks every case against gaitcam; returns the largest relative difference."""
    worst = 0.0
    for label, design_path, n, sampling in cases:
        design = load_design(design_path or ROOT / "designs" / "thesis_foot_release.toml")
        series = hip_series(design, winter_column(design["column"]))
        report = gaitcam_json(command, design_path, n, sampling)
        for leg in report["legs"]:
            ours = one_leg(design, series[leg["leg"]], n, sampling)
            theirs = gaitcam_figures(leg)
            print(f"\n{label}, N = {n} ({sampling}), {leg['leg']} leg: numpy vs gaitcam")
            for key, ref in theirs.items():
                rel = abs(ours[key] - ref) / max(abs(ref), 1e-300) if ref != 0 else abs(ours[key])
                worst = max(worst, rel)
                flag = "ok" if rel <= RELATIVE_TOLERANCE else "DIFFERS"
                print(f"  {key:34s} {ours[key]:+.15e} {ref:+.15e}  rel {rel:.1e}  {flag}")
    return worst


def best_ns_per_sample(fn, n, repeats):
    """timeit: the best of `repeats` runs of a loop long enough to take ~0.2 s, per call and sample."""
    timer = timeit.Timer(fn)
    number, _ = timer.autorange()
    best = min(timer.repeat(repeat=repeats, number=number)) / number
    return 1e9 * best / n, number


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gaitcam", default="cargo run --release -q --",
                    help="how to run gaitcam (default: %(default)s)")
    ap.add_argument("--no-compare", action="store_true", help="skip the check against gaitcam")
    ap.add_argument("--repeats", type=int, default=7, help="timeit repeats (best is kept)")
    args = ap.parse_args()

    print(f"numpy {np.__version__}, Python {platform.python_version()}, {platform.machine()}, "
          f"OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '(unset)')}")

    if not args.no_compare:
        exact = ROOT / "designs" / "reference_exact.toml"
        cases = [(f"reference_exact", exact, n, "periodic") for n in SAMPLES]
        cases += [("built-in (thesis_foot_release)", None, 101, "closed"),
                  ("built-in (thesis_foot_release)", None, 3600, "periodic")]
        worst = compare(args.gaitcam, cases)
        verdict = "agree" if worst <= RELATIVE_TOLERANCE else "DO NOT agree"
        print(f"\nlargest relative difference {worst:.2e}: numpy and gaitcam {verdict} "
              f"(tolerance {RELATIVE_TOLERANCE:.0e})")
        if worst > RELATIVE_TOLERANCE:
            sys.exit(1)

    # Timing: the same cases as `cargo bench --bench cam`: the built-in design, right leg, 101 samples
    # closed and 3600 periodic.
    design = load_design(ROOT / "designs" / "thesis_foot_release.toml")
    print("\ntiming (best of %d repeats), built-in design, right leg" % args.repeats)
    print(f"  {'what':42s} {'N':>5s} {'ns/sample':>10s} {'us/call':>9s} {'loops':>7s}")
    table = winter_column(design["column"])  # parsed once, as gaitcam's Design holds the table
    for n, sampling in ((101, "closed"), (3600, "periodic")):
        series = hip_series(design, table)["right"]
        ns, number = best_ns_per_sample(lambda: one_leg(design, series, n, sampling), n, args.repeats)
        print(f"  {'cam closed form + reductions (one leg)':42s} {n:5d} {ns:10.1f} {ns * n / 1e3:9.2f} {number:7d}")
        ts = stride_fractions(n, sampling)
        ns, number = best_ns_per_sample(
            lambda: theta4_jet(ts, hip_series(design, table)["right"]), n, args.repeats)
        print(f"  {'fft fit of both legs + theta4 jet (right)':42s} {n:5d} {ns:10.1f} {ns * n / 1e3:9.2f} {number:7d}")


if __name__ == "__main__":
    main()
