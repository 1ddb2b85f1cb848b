#!/usr/bin/env python3
"""Independent numpy/scipy peer of `gaitcam simulate` (src/math/dynamics/): the 2-DOF walking model of the
dynamics check, PGO-BRIEF section 7 (/work/shared/brief/PGO-BRIEF.md, "Walking dynamics" and its
modelling notes), written from the equations, not from gaitcam's code.

Body   73.5 kg, 1.755 m, Hanavan table data/hanavan_50th_percentile_male.csv: every segment mass scaled
       by one factor to 73.5 kg, lengths by stature / 1.755 m. Legs, arms, feet: circular frusta with
       the table's proximal / distal radii; torso parts: elliptical cylinders (smaller semi-axis =
       sagittal depth); head: ellipsoid; hands: spheres. Head + trunk + arms (hanging straight from the
       top of the upper torso) are one rigid, upright upper body whose bottom is the hip joint.
       Ankle height above the sole = stature - (head + upper torso + lower torso + thigh + shank).
       Foot CoM: (heel + frustum CoM from its heel end) along the foot axis, (ankle height - heel
       radius) below the ankle. Sole line through the point ankle-height below the ankle, inclined
       beta toe-up to the foot axis, beta = -(mean absolute foot angle over stride fractions
       0.15..0.40, 26 points); 6 contact points evenly along it from 0.045 m behind to 0.155 m ahead
       of that point (both x stature / 1.755 m; distances along the sole line, as the prototype).
Angles Winter's table data/winter_natural_cadence_angles.csv, Fourier fits in the exact convention
       (N = 50, repeated last sample dropped, c_k = (2/N) DFT_k, mean = Re c_0 / 2, a_k = Re c_k,
       b_k = -Im c_k), harmonics hip {1,2,3,5,8,10}, knee {1,2,3,4,5,6,8}, ankle {1,2,3,4,5,7,9};
       right leg as given, left leg half a stride later; T = 1.1 s. Absolute angles (ccw, x forward,
       y up, thigh and shank pointing down at 0): thigh = hip, shank = hip - knee,
       foot = hip - knee + ankle.
Motion torso upright, joints prescribed: the only coordinates are the hip's x, y,
       M x'' = sum Fx - M d_x''(t),  M y'' = sum Fy - M g - M d_y''(t),  d = whole-body CoM - hip.
Ground per point, pen = -y: Fn = max(0, k pen^e + c_max step(pen/d) pen'), step(s) = 3s^2 - 2s^3 on
       [0, 1], zero for pen <= 0; k = 25000 N/m, c_max = 200 N*s/m, e = 1, d = 5 mm.
       Fx = -gamma Fn vx / (|vx| + eps), gamma = 0.3, eps = 1e-5 m/s.
Start  t = 0, hip x = 0, hip y such that the lowest right-foot point penetrates 0.5 M g / (6 k), hip
       velocity such that this point is at rest; 5 strides, the first discarded (steady window
       [T, 5T]). Study window: the same posture at rest, 0..2 s.
Joint moments by Newton-Euler from each foot up (foot, shank, thigh, ground forces at the contact
points), power = conjugate moment x relative joint angle rate, six joints.

Integration: scipy.integrate.solve_ivp(LSODA, rtol 1e-8, atol 1e-9, max_step 1e-3), output every 2 ms;
the same right-hand side is also compiled with numba (@njit, one source) when numba imports.

    python3 benches/dynamics_peer.py                    # figures + timing (numpy / numba RHS, LSODA)
    python3 benches/dynamics_peer.py --json             # figures as JSON only
    python3 benches/dynamics_peer.py --check out.json   # compare with gaitcam's {"figures": {...}}

numpy + scipy (+ numba, optional): `python3 -m pip install scipy numba`.
"""

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

try:
    import numba
except ImportError:  # the numpy right-hand side alone
    numba = None

DATA = Path(__file__).resolve().parents[1] / "data"
IN, LBF, G = 0.0254, 4.4482216152605, 9.80665
M, H, T = 73.5, 1.755, 1.1
KC, CMAX, EXPO, DEPTH, GAMMA, EPS = 25000.0, 200.0, 1.0, 0.005, 0.3, 1e-5
NPTS, STRIDES, DT, STUDY = 6, 5, 0.002, 2.0
DEG = np.pi / 180.0
HARMONICS = {"hip": [1, 2, 3, 5, 8, 10], "knee": [1, 2, 3, 4, 5, 6, 8], "ankle": [1, 2, 3, 4, 5, 7, 9]}


def read_csv(name):
    rows = [l.strip().split(",") for l in open(DATA / name) if l.strip() and not l.startswith("#")]
    return rows[0], rows[1:]


# ---------------------------------------------------------------- body
def frustum(R, r, L, m):
    """Circular frustum, radius R at z = 0 and r at z = L: CoM z and inertia about a transverse CoM axis."""
    rho = np.polynomial.Polynomial([R, (r - R) / L])
    lam = rho ** 2                                  # mass per length up to the density
    z = np.polynomial.Polynomial([0.0, 1.0])
    integ = lambda p: p.integ()(L) - p.integ()(0.0)
    zc = integ(lam * z) / integ(lam)
    dz = z - zc
    return zc, m * integ(lam * (rho ** 2 / 4 + dz ** 2)) / integ(lam)


def body():
    head, rows = read_csv("hanavan_50th_percentile_male.csv")
    tab = {r[0]: [float(x) for x in r[1:]] for r in rows}
    both = ["hand", "upper_arm", "forearm", "upper_leg", "lower_leg", "foot"]
    wsum = sum(tab[s][3] for s in ["head", "upper_torso", "lower_torso"]) + 2 * sum(tab[s][3] for s in both)
    ls = H / 1.755
    mass = {s: M * tab[s][3] / wsum for s in tab}
    length = {s: tab[s][2] * IN * ls for s in tab}
    fr = {s: frustum(tab[s][0] * IN * ls, tab[s][1] * IN * ls, length[s], mass[s])
          for s in ["upper_leg", "lower_leg", "foot", "upper_arm", "forearm"]}
    # upper body, y up from the hip: (mass, CoM height)
    ylt = length["lower_torso"]; yut = ylt + length["upper_torso"]
    ye = yut - length["upper_arm"]; yw = ye - length["forearm"]
    parts = [(mass["lower_torso"], ylt / 2), (mass["upper_torso"], ylt + length["upper_torso"] / 2),
             (mass["head"], yut + length["head"] / 2), (2 * mass["upper_arm"], yut - fr["upper_arm"][0]),
             (2 * mass["forearm"], ye - fr["forearm"][0]), (2 * mass["hand"], yw - tab["hand"][0] * IN * ls)]
    m_up = sum(p[0] for p in parts); y_up = sum(p[0] * p[1] for p in parts) / m_up
    h_ankle = H - sum(length[s] for s in ["head", "upper_torso", "lower_torso", "upper_leg", "lower_leg"])
    heel, meta = 0.045 * ls, 0.155 * ls
    r_heel = tab["foot"][0] * IN * ls
    foot_com = (-heel + fr["foot"][0], -(h_ankle - r_heel))
    return dict(m_up=m_up, y_up=y_up, h_ankle=h_ankle, heel=heel, meta=meta, foot_com=foot_com,
                Lt=length["upper_leg"], Ls=length["lower_leg"],
                zt=fr["upper_leg"][0], zs=fr["lower_leg"][0],
                m=np.array([mass["upper_leg"], mass["lower_leg"], mass["foot"]]),
                I=np.array([fr["upper_leg"][1], fr["lower_leg"][1], fr["foot"][1]]))


def fourier():
    """Per joint (hip, knee, ankle): harmonic numbers, a_k, b_k (degrees), padded to 7; means."""
    head, rows = read_csv("winter_natural_cadence_angles.csv")
    A = np.array([[float(x) for x in r] for r in rows])
    N = 50
    KS, AC, BC, MEAN = np.zeros((3, 7)), np.zeros((3, 7)), np.zeros((3, 7)), np.zeros(3)
    for j, name in enumerate(["hip", "knee", "ankle"]):
        c = 2.0 / N * np.fft.fft(A[:N, j + 1])
        MEAN[j] = c[0].real / 2
        for i, k in enumerate(HARMONICS[name]):
            KS[j, i], AC[j, i], BC[j, i] = k, c[k].real, -c[k].imag
    return KS, AC, BC, MEAN


# ---------------------------------------------------------------- model (one source: numpy or numba)
def build(jit):
    @jit
    def rot(phi, lx, ly):
        """Local vectors (lx, ly) on a segment at angle phi = (value, rate, acceleration):
        (position, velocity, acceleration) x (x, y) x points."""
        out = np.empty((3, 2, lx.shape[0]))
        c, s = np.cos(phi[0]), np.sin(phi[0])
        wx = c * lx - s * ly; wy = s * lx + c * ly
        out[0, 0] = wx; out[0, 1] = wy
        out[1, 0] = -phi[1] * wy; out[1, 1] = phi[1] * wx
        out[2, 0] = -phi[2] * wy - phi[1] ** 2 * wx; out[2, 1] = phi[2] * wx - phi[1] ** 2 * wy
        return out

    @jit
    def leg(t, phase, KS, AC, BC, MEAN, LOC):
        """Points relative to the hip, P[order, xy, point]; points 0 knee, 1 thigh CoM, 2 ankle,
        3 shank CoM, 4 foot CoM, 5.. sole (heel first). Also joint angles q and absolute angles phi,
        rows (hip | thigh, knee | shank, ankle | foot), columns (value, rate, acceleration), rad."""
        u = t / T + phase
        w = 2.0 * np.pi * KS
        c, s = np.cos(w * u), np.sin(w * u)
        q = np.empty((3, 3))
        q[:, 0] = (MEAN + np.sum(AC * c + BC * s, axis=1)) * DEG
        q[:, 1] = np.sum(w * (BC * c - AC * s), axis=1) * (DEG / T)
        q[:, 2] = -np.sum(w * w * (AC * c + BC * s), axis=1) * (DEG / (T * T))
        phi = np.empty((3, 3))
        phi[0] = q[0]; phi[1] = q[0] - q[1]; phi[2] = q[0] - q[1] + q[2]
        n = LOC.shape[1]
        P = np.empty((3, 2, n))
        P[:, :, 0:2] = rot(phi[0], LOC[0, 0:2], LOC[1, 0:2])
        S = rot(phi[1], LOC[0, 2:4], LOC[1, 2:4])
        F = rot(phi[2], LOC[0, 4:n], LOC[1, 4:n])
        for j in range(2):
            P[:, :, 2 + j] = S[:, :, j] + P[:, :, 0]
        for j in range(n - 4):
            P[:, :, 4 + j] = F[:, :, j] + P[:, :, 2]
        return P, q, phi

    @jit
    def contact(z, P):
        """Per sole point: Fx, Fn, penetration, sliding speed."""
        pen = -(z[1] + P[0, 1, 5:])
        vx = z[2] + P[1, 0, 5:]
        dpen = -(z[3] + P[1, 1, 5:])
        s = np.minimum(np.maximum(pen / DEPTH, 0.0), 1.0)
        fn = np.where(pen > 0.0,
                      np.maximum(KC * np.maximum(pen, 0.0) ** EXPO + CMAX * s * s * (3.0 - 2.0 * s) * dpen, 0.0),
                      0.0)
        return -GAMMA * fn * vx / (np.abs(vx) + EPS), fn, pen, vx

    @jit
    def rhs(t, z, KS, AC, BC, MEAN, LOC, MS):
        fx = 0.0; fy = 0.0; max_ = 0.0; may = 0.0  # ground force, sum of m a of the leg CoMs
        for i in range(2):
            P, q, phi = leg(t, 0.5 * i, KS, AC, BC, MEAN, LOC)
            cx, cn, pen, vx = contact(z, P)
            fx += np.sum(cx); fy += np.sum(cn)
            max_ += MS[0] * P[2, 0, 1] + MS[1] * P[2, 0, 3] + MS[2] * P[2, 0, 4]
            may += MS[0] * P[2, 1, 1] + MS[1] * P[2, 1, 3] + MS[2] * P[2, 1, 4]
        out = np.empty(4)
        out[0] = z[2]; out[1] = z[3]
        out[2] = (fx - max_) / M
        out[3] = (fy - may) / M - G
        return out

    return leg, contact, rhs


class Model:
    def __init__(self, jit=None):
        self.B = body()
        B = self.B
        self.KS, self.AC, self.BC, self.MEAN = fourier()
        self.MS = B["m"]
        self.leg, self.contact, self.rhs_ = build(jit or (lambda f: f))
        # local coordinates: knee, thigh CoM (thigh); ankle, shank CoM (shank, from the knee);
        # foot CoM, sole points (foot, from the ankle)
        base = np.array([[0.0, 0.0, 0.0, 0.0, B["foot_com"][0]], [-B["Lt"], -B["zt"], -B["Ls"], -B["zs"], B["foot_com"][1]]])
        self.LOC = np.hstack([base, np.zeros((2, NPTS))])
        P, q, phi = self.leg_at(np.linspace(0.15, 0.40, 26) * T, 0)
        self.beta = -np.mean(phi[:, 2, 0])
        s = np.linspace(-B["heel"], B["meta"], NPTS)
        self.LOC[:, 5:] = [s * np.cos(self.beta), -B["h_ankle"] + s * np.sin(self.beta)]
        self.args = (self.KS, self.AC, self.BC, self.MEAN, self.LOC, self.MS)

    def leg_at(self, ts, i):
        out = [self.leg(t, 0.5 * i, self.KS, self.AC, self.BC, self.MEAN, self.LOC) for t in ts]
        return tuple(np.array(x) for x in zip(*out))

    def rhs(self, t, z):
        return self.rhs_(t, z, *self.args)

    def start(self, moving=True):
        P, q, phi = self.leg(0.0, 0.0, *self.args[:5])
        j = 5 + np.argmin(P[0, 1, 5:])
        pen0 = 0.5 * M * G / (NPTS * KC)
        v = -P[1, :, j] if moving else np.zeros(2)
        return np.array([0.0, -pen0 - P[0, 1, j], v[0], v[1]])

    def solve(self, t_end, moving=True):
        n = int(round(t_end / DT))
        sol = solve_ivp(self.rhs, (0.0, t_end), self.start(moving), method="LSODA", rtol=1e-8, atol=1e-9,
                        max_step=1e-3, t_eval=np.linspace(0.0, t_end, n + 1))
        if not sol.success:
            raise RuntimeError(sol.message)
        return sol


# ---------------------------------------------------------------- outputs at the samples
def cross(a, b):
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def samples(model, sol):
    """Per sample and leg: ground forces, penetration, slip speed, heel x, CoM height, joint moments
    and powers (Newton-Euler from the foot up)."""
    t, Z = sol.t, sol.y.T
    n = len(t)
    acc = np.array([model.rhs(ti, zi)[2:] for ti, zi in zip(t, Z)])          # hip acceleration
    m, I = model.B["m"], model.B["I"]
    gvec = np.array([0.0, -G])
    out = dict(t=t, x=Z[:, 0], fx=np.zeros((n, 2, NPTS)), fn=np.zeros((n, 2, NPTS)),
               pen=np.zeros((n, 2, NPTS)), vx=np.zeros((n, 2, NPTS)), heel_x=np.zeros((n, 2)),
               moment=np.zeros((n, 2, 3)), power=np.zeros((n, 2, 3)))
    com_y = Z[:, 1] + model.B["m_up"] * model.B["y_up"] / M
    hip_force = np.zeros((n, 2))
    for i in range(2):
        P, q, phi = model.leg_at(t, i)                                         # P: (n, 3, 2, 11)
        for k in range(n):
            c = model.contact(Z[k], P[k])
            out["fx"][k, i], out["fn"][k, i], out["pen"][k, i], out["vx"][k, i] = c
        out["heel_x"][:, i] = Z[:, 0] + P[:, 0, 0, 5]
        com_y += (m[0] * P[:, 0, 1, 1] + m[1] * P[:, 0, 1, 3] + m[2] * P[:, 0, 1, 4]) / M
        pos = P[:, 0].transpose(0, 2, 1)                                       # (n, 11, 2)
        a = P[:, 2].transpose(0, 2, 1) + acc[:, None, :]
        knee, ct, ankle, cs, cf, sole = pos[:, 0], pos[:, 1], pos[:, 2], pos[:, 3], pos[:, 4], pos[:, 5:]
        Fg = np.stack([out["fx"][:, i], out["fn"][:, i]], axis=-1)              # (n, 6, 2)
        # foot: m a = sum Fg + Fa + m g,  I alpha = Ma + (ankle - cf) x Fa + sum (p - cf) x Fg
        Fa = m[2] * (a[:, 4] - gvec) - Fg.sum(axis=1)
        Ma = I[2] * phi[:, 2, 2] - cross(ankle - cf, Fa) - cross(sole - cf[:, None], Fg).sum(axis=1)
        # shank: forces Fk at the knee, -Fa at the ankle; moments Mk, -Ma
        Fk = m[1] * (a[:, 3] - gvec) + Fa
        Mk = I[1] * phi[:, 1, 2] + Ma - cross(knee - cs, Fk) + cross(ankle - cs, Fa)
        # thigh: Fh at the hip (origin), -Fk at the knee
        Fh = m[0] * (a[:, 1] - gvec) + Fk
        Mh = I[0] * phi[:, 0, 2] + Mk - cross(-ct, Fh) + cross(knee - ct, Fk)
        hip_force += Fh
        # conjugate moments: hip flexion (thigh - torso), knee flexion (thigh - shank), dorsiflexion
        out["moment"][:, i] = np.stack([Mh, -Mk, Ma], axis=-1)
        out["power"][:, i] = out["moment"][:, i] * q[:, :, 1]
    # check: the upright upper body's own equation of motion closes the Newton-Euler chain
    resid = model.B["m_up"] * (acc - gvec) + hip_force
    assert np.abs(resid).max() < 1e-6 * M * G, np.abs(resid).max()
    out["com_y"] = com_y
    out["fx_leg"], out["fy_leg"] = out["fx"].sum(axis=2), out["fn"].sum(axis=2)
    return out


def intervals(on):
    d = np.diff(np.concatenate([[0], on.astype(int), [0]]))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)))   # [a, b) in samples


def figures(S, R):
    """S: the normal run's samples, R: the study run's (from rest, 0..2 s)."""
    n = len(S["t"])
    i0, i1 = int(round(T / DT)), int(round(STRIDES * T / DT))   # steady window [T, 5T]
    nmin = 0.25 * T / DT - 1e-9
    main, inside, in_main = [], [], np.zeros((n, 2), bool)
    for leg in range(2):
        for a, b in intervals(S["fy_leg"][:, leg] > 0.0):
            if b - a >= nmin:
                in_main[a:b, leg] = True
                if a >= i0 and b < n and b - 1 <= i1:
                    inside.append((leg, a, b))
    f = {}
    fy, fx = S["fy_leg"], S["fx_leg"]
    f["peak_vertical_force_n"] = np.mean([fy[a:b, l].max() for l, a, b in inside])
    f["peak_propulsive_force_n"] = np.mean([fx[a:b, l].max() for l, a, b in inside])
    f["peak_braking_force_n"] = np.mean([-fx[a:b, l].min() for l, a, b in inside])
    f["stance_percent"] = np.mean([(b - a) * DT for l, a, b in inside]) / T * 100
    # both double-support phases of a stride fall inside each stance: the share of a stance during which
    # the other foot is in a main contact too, per stride
    f["double_support_percent"] = np.mean([in_main[a:b, 1 - l].sum() * DT / T for l, a, b in inside]) * 100
    f["step_length_m"] = np.mean([S["heel_x"][a, l] - S["heel_x"][a, 1 - l] for l, a, b in inside])
    strides = [S["heel_x"][c[1], l] - S["heel_x"][p[1], l] for l in range(2)
               for p, c in zip([x for x in inside if x[0] == l], [x for x in inside if x[0] == l][1:])]
    f["stride_length_m"] = np.mean(strides)
    f["walking_speed_m_per_s"] = (S["x"][i1] - S["x"][i0]) / (S["t"][i1] - S["t"][i0])
    slip = []
    for l, a, b in inside:
        fn = S["fn"][a:b, l]
        slip.append(np.sum((fn * np.abs(S["vx"][a:b, l])).sum(axis=1) / fn.sum(axis=1)) * DT)
    f["slip_per_stance_m"] = np.mean(slip)
    f["max_penetration_m"] = S["pen"][i0:i1 + 1].max()
    ns = i0
    f["com_rise_and_fall_m"] = np.mean([np.ptp(S["com_y"][s * ns:(s + 1) * ns + 1]) for s in range(1, STRIDES)])
    head, rows = read_csv("winter_normal_grf.csv")
    W = np.array([[float(x) for x in r] for r in rows])
    frac, wy = W[:, 0] / 100, W[:, head.index("grf_y_bw")]
    rms = []
    for leg, shift in ((0, 0.0), (1, 0.5)):
        curves = []
        for s in range(1, STRIDES):
            idx = np.rint((s + frac + shift) * T / DT).astype(int)
            if idx.max() <= i1:                     # the left leg's last stride runs past the run
                curves.append(fy[idx, leg] / (M * G))
        rms.append(np.sqrt(np.mean((np.mean(curves, axis=0) - wy) ** 2)))
    f["vertical_force_rms_vs_winter_bw"] = np.mean(rms)
    absP = np.abs(S["power"]).sum(axis=(1, 2))
    f["mean_mechanical_power_w"] = absP[i0:i1].mean()
    f["power_ratio_w_per_m"] = np.abs(R["power"]).sum(axis=(1, 2)).mean() / (R["x"][-1] - R["x"][0])
    mom = np.abs(S["moment"][i0:i1 + 1])
    f["hip_moment_peak_n_m"], f["knee_moment_peak_n_m"], f["ankle_moment_peak_n_m"] = mom.max(axis=(0, 1))
    inside_only = np.zeros((n, 2), bool)
    for l, a, b in inside:
        inside_only[a:b, l] = True
    info = dict(main_contacts=[(int(l), round(float(a * DT), 3), round(float(b * DT), 3)) for l, a, b in inside],
                scuffs=sum(1 for l in range(2) for a, b in intervals(fy[:, l] > 0) if b - a < nmin
                           and a >= i0 and b - 1 <= i1),
                double_support_inside_only=inside_only[i0:i1].all(axis=1).mean() * 100,
                study_distance_m=R["x"][-1] - R["x"][0])
    return {k: float(v) for k, v in f.items()}, info


# ---------------------------------------------------------------- check, timing, main
def check(fig, path):
    other = json.load(open(path))["figures"]
    miss = 0
    print(f"{'figure':34s} {'peer':>14s} {'gaitcam':>14s} {'diff':>10s}  tolerance")
    for k, v in fig.items():
        if k not in other:
            print(f"{k:34s} {v:14.6g} {'-':>14s}")
            continue
        o = float(other[k])
        if k.endswith("_m") and max(abs(v), abs(o)) < 0.01:
            ok, d, tol = abs(o - v) <= 1e-3, f"{o - v:+.2e}", "1e-3 m"
        else:
            ok, d, tol = abs(o - v) <= 0.01 * abs(v), f"{(o - v) / v * 100:+.3f}%", "1 %"
        miss += not ok
        print(f"{k:34s} {v:14.6g} {o:14.6g} {d:>10s}  {tol:8s} {'ok' if ok else 'MISS'}")
    print(f"{miss} outside tolerance")
    return miss == 0


def timing(model, label):
    best, nfev = np.inf, 0
    for _ in range(3):
        t0 = time.perf_counter()
        sol = model.solve(3.0)
        best = min(best, time.perf_counter() - t0)
        nfev = sol.nfev
    print(f"  {label:6s} RHS, LSODA over 3 s of walking: {best:.3f} s best of 3 ({nfev} RHS evaluations, "
          f"{best / nfev * 1e6:.1f} us each)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", metavar="FILE.json", help="compare with gaitcam's JSON (top-level key figures)")
    ap.add_argument("--json", action="store_true", help="print the figures as JSON only")
    args = ap.parse_args()
    t0 = time.perf_counter()
    model = Model(numba.njit if numba else None)
    model.rhs(0.0, model.start())
    t_jit = time.perf_counter() - t0                  # numba: compiling (the first calls)
    t0 = time.perf_counter()
    sol = model.solve(STRIDES * T)
    t_run = time.perf_counter() - t0
    S = samples(model, sol)
    R = samples(model, model.solve(STUDY, moving=False))
    fig, info = figures(S, R)
    if args.json:
        print(json.dumps(fig, indent=2))
        return 0
    print(f"beta {np.degrees(model.beta):.4f} deg, ankle height {model.B['h_ankle']:.5f} m, "
          f"upper body {model.B['m_up']:.3f} kg, thigh / shank / foot {np.round(model.B['m'], 4)} kg")
    print(f"main contacts wholly inside [T, 5T] (leg 0 right / 1 left, on s, off s): {info['main_contacts']}; "
          f"scuffs: {info['scuffs']}")
    print(f"double support from the wholly-inside main contacts only: {info['double_support_inside_only']:.2f} %; "
          f"study window distance {info['study_distance_m']:.4f} m")
    for k, v in fig.items():
        print(f"  {k:34s} {v:.6g}")
    ok = True
    if args.check:
        ok = check(fig, args.check)
    else:
        print(f"timing ({'numba ' + numba.__version__ if numba else 'no numba'}):")
        print(f"  LSODA, 5 strides + figures' run ({'numba' if numba else 'numpy'} RHS): {t_run:.3f} s, "
              f"{sol.nfev} RHS evaluations, {sol.njev} Jacobians" + (f"; numba compile {t_jit:.1f} s" if numba else ""))
        timing(Model(None), "numpy")
        if numba:
            timing(model, "numba")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
