"""Shared helpers of the host tests: the reference columns, the paper's tool path and the
error bounds the tolerances are derived from. Imported by the test modules (pytest puts
this directory on sys.path because it has no __init__.py)."""

from __future__ import annotations

import math

import numpy as np

WIRES = 4
STOP_TIME = 10.0
STEP = 0.01

# ---------------------------------------------------------------------------------------
# Reference CSV column (tests/reference/paper.csv, written by `cablecut simulate`) -> FMU
# output variable, and the "family" of the column used to scale the absolute tolerance.
# ---------------------------------------------------------------------------------------
COLUMNS: dict[str, tuple[str, str]] = {
    "tip_x_m": ("tool.x", "m"),
    "tip_y_m": ("tool.y", "m"),
    "platform_x_m": ("platform.x", "m"),
    "platform_y_m": ("platform.y", "m"),
    "platform_phi_rad": ("platform.phi", "rad"),
    "cut_active": ("cut.active", "bool"),
    "cut_force_n": ("cut.force", "N"),
    "thrust_force_n": ("cut.thrust", "N"),
    "cut_power_w": ("cut.power", "W"),
    "feasible": ("tensions.feasible", "bool"),
    "margin_n": ("tensions.margin", "N"),
    "binding_wire": ("tensions.bindingWire", "int"),
    "violation_n": ("tensions.violation", "N"),
}
for _i in range(1, WIRES + 1):
    COLUMNS.update(
        {
            f"length_{_i}_m": (f"wire[{_i}].length", "m"),
            f"length_rate_{_i}_m_per_s": (f"wire[{_i}].lengthRate", "m/s"),
            f"tension_{_i}_n": (f"wire[{_i}].tension", "N"),
            f"torque_{_i}_nm": (f"wire[{_i}].motorTorque", "N.m"),
            f"spool_angle_{_i}_rad": (f"wire[{_i}].spoolAngle", "rad"),
            f"spool_speed_{_i}_rad_per_s": (f"wire[{_i}].spoolSpeed", "rad/s"),
        }
    )

TENSIONS = [f"wire[{i}].tension" for i in range(1, WIRES + 1)]
TORQUES = [f"wire[{i}].motorTorque" for i in range(1, WIRES + 1)]
REF_TENSIONS = [f"tension_{i}_n" for i in range(1, WIRES + 1)]

# Relative tolerance between the FMU and the Rust CLI: both run the same library code, so
# they agree to the last bit on one machine (measured: 0.0 in every column); 1e-9 leaves
# room for a different libm (sin/cos/atan2 differing by an ulp) and for hosts whose time
# arithmetic differs by an ulp (libcosim counts nanoseconds: measured 5e-14 relative).
RTOL_REFERENCE = 1e-9


def column_scales(ref: np.ndarray) -> dict[str, float]:
    """Absolute scale per column family (largest magnitude in the reference), so that a
    relative tolerance has a floor for columns that pass through zero (margin, violation,
    rates). Force-like columns (N) share the tension scale."""
    fam: dict[str, float] = {}
    for col, (_, unit) in COLUMNS.items():
        fam[unit] = max(fam.get(unit, 0.0), float(np.max(np.abs(ref[col]))))
    return fam


def assert_close_to_reference(result: np.ndarray, ref: np.ndarray, columns=None, rtol=RTOL_REFERENCE, rows=None):
    """Every sample of `result` (an FMPy result) equals the reference within `rtol`,
    relative to max(|value|, scale of the column's family)."""
    scales = column_scales(ref)
    n = len(result) if rows is None else rows
    assert np.allclose(result["time"][:n], ref["time_s"][:n], rtol=0, atol=1e-12), "sample times differ"
    worst = []
    for col in columns or COLUMNS:
        var, unit = COLUMNS[col]
        got = np.asarray(result[var][:n], dtype=float)
        want = np.asarray(ref[col][:n], dtype=float)
        if unit in ("bool", "int"):
            bad = np.flatnonzero(got != want)
            assert bad.size == 0, f"{var} differs from {col} at t = {ref['time_s'][bad][:5]}"
            continue
        tol = rtol * np.maximum(np.abs(want), scales[unit])
        err = np.abs(got - want)
        k = int(np.argmax(err - tol))
        worst.append((float(err[k] / max(abs(want[k]), scales[unit])), var))
        assert np.all(err <= tol), (
            f"{var} differs from reference {col}: |{got[k]!r} - {want[k]!r}| = {err[k]:.3e} "
            f"> {tol[k]:.3e} at t = {ref['time_s'][k]} s"
        )
    return max(worst) if worst else (0.0, "")


# ---------------------------------------------------------------------------------------
# The paper's tool path (Section 3), computed here independently of the Rust code:
# eqs. (13)-(16) with the rest-to-rest quintic s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5.
# ---------------------------------------------------------------------------------------
W1 = np.array([-0.25, -0.4])
W2 = np.array([0.5, -0.3])
CUT_DEPTH = 0.001
APPROACH = 0.2
RETRACT = 0.2
DURATION = 10.0
PHI_END = math.radians(2.0)
MASS = 2.0  # platform.mass (kg)
INERTIA = 0.0144  # platform.inertia (kg m^2)
SPOOL_RADIUS = 0.05
SPOOL_INERTIA = 0.0008
SPOOL_DAMPING = 0.01


def cut_points():
    phi_w = math.atan2(W2[1] - W1[1], W2[0] - W1[0])  # slope of the surface (SPEC-NOTES 1)
    s, c = math.sin(phi_w), math.cos(phi_w)
    down = CUT_DEPTH * np.array([s, -c])  # eq. (13)
    w3, w4 = W1 + down, W2 + down
    w5 = w3 - APPROACH * np.array([c, s])  # eq. (14)
    w6 = w4 + RETRACT * np.array([c, s])  # eq. (15)
    return w5, w6


W5, W6 = cut_points()
PATH_LENGTH = float(np.linalg.norm(W6 - W5))
# |d^3 s/dt^3| = |60 - 360 tau + 360 tau^2| / T^3 is largest (60/T^3) at both ends.
JERK_MAX = PATH_LENGTH * 60.0 / DURATION**3  # m/s^3 along the path
ANGULAR_JERK_MAX = PHI_END * 60.0 / DURATION**3  # rad/s^3


def paper_path(t: np.ndarray) -> dict[str, np.ndarray]:
    """Tip position, velocity, acceleration and phi, omega, alpha at times t (eq. 16)."""
    tau = np.clip(np.asarray(t, dtype=float) / DURATION, 0.0, 1.0)
    s = 10 * tau**3 - 15 * tau**4 + 6 * tau**5
    sd = (30 * tau**2 - 60 * tau**3 + 30 * tau**4) / DURATION
    sdd = (60 * tau - 180 * tau**2 + 120 * tau**3) / DURATION**2
    d = W6 - W5
    return {
        "x": W5[0] + d[0] * s,
        "y": W5[1] + d[1] * s,
        "phi": PHI_END * s,
        "vx": d[0] * sd,
        "vy": d[1] * sd,
        "omega": PHI_END * sd,
        "ax": d[0] * sdd,
        "ay": d[1] * sdd,
        "alpha": PHI_END * sdd,
    }


PATH_COMPONENTS = ["x", "y", "phi", "vx", "vy", "omega", "ax", "ay", "alpha"]


def input_signals(t: np.ndarray, components=PATH_COMPONENTS, zero=()) -> np.ndarray:
    """A structured array for fmpy.simulate_fmu(input=...): toolPath.* from the paper's
    path (components in `zero` are set to 0), specificEnergy at the paper's 0.4 J/mm^3 and
    no external wrench (given, so that FMPy does not warn about missing inputs)."""
    p = paper_path(t)
    names = [f"toolPath.{c}" for c in components] + ["specificEnergy", "externalWrench.Fx", "externalWrench.Fy", "externalWrench.Mz"]
    sig = np.zeros(len(t), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    sig["time"] = t
    for c in components:
        sig[f"toolPath.{c}"] = 0.0 if c in zero else p[c]
    sig["specificEnergy"] = 4e8
    return sig


def sample_times(h: float = STEP, stop: float = STOP_TIME) -> np.ndarray:
    """k h for k = 0..n, computed as FMPy computes its communication points (start + k h)."""
    n = int(round(stop / h))
    return 0.0 + np.arange(n + 1) * h


def cut_transitions(active: np.ndarray) -> np.ndarray:
    """Indices k where active[k] != active[k - 1]."""
    a = np.asarray(active, dtype=int)
    return np.flatnonzero(np.diff(a)) + 1
