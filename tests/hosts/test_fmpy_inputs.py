"""Input-driven runs: the paper's tool path fed through the toolPath inputs (path.source 1:
pose with derivatives; path.source 2: positions only) gives the tensions of the built-in
path (path.source 0) within bounds derived from the host's timing.

Timing (src/fmi2/instance.rs, do_step): FMPy sets the inputs at t_k, calls
fmi2DoStep(t_k, h) and reads the outputs at t_{k+1} *before* it sets the inputs of t_{k+1}.
The FMU holds the inputs over the step and, for path.source 1/2, computes the outputs at
t_{k+1} from the pose extrapolated from t_k:  x + v h + a h^2/2,  v + a h,  a  (and the same
for phi). So FMPy's sample at t_{k+1} is the extrapolation, not the path at t_{k+1}; only the
sample at t = 0 (after initialization, inputs of t_0 set) is exact. FMPy interpolates the
input table linearly, but its communication points k h coincide with the table's rows, where
the interpolation weight is exactly 1 (fmpy.simulation.Input.interpolate): the inputs set are
the table's values, bit for bit.

Error of the extrapolation over one step, J = max |jerk| along the path:
  position  <= J h^3 / 6,   velocity <= J h^2 / 2,   acceleration <= J h.
The tip moves on the straight line W5-W6, so these errors lie along the line: the depth of
cut (hence F_c, F_t) is unchanged, and the cut starts/ends at the same samples unless a
sample lies within ~1e-8 m of W1/W2 (allowed below: a mismatch only next to a transition).
The tensions (eq. 2, J^T tau = M xdd - g - W) depend on the pose and the acceleration:
  |d tau| <= GAIN * (m |da| + I_z |d alpha| / r_B) + tau_peak |dx| / l_min,
GAIN bounding |d tau| per newton of force along the path (measured below: 1.79 N/N; the
largest over unit forces in x or y is 3.17 N/N; GAIN = 5 keeps a margin). The motor torques
(eq. 3, T = r_p tau + c_m beta_dot + I_p beta_ddot, eq. 5 backward difference over h) add
c_m dv / r_p + I_p (dv(t_{k+1}) + dv(t_k)) / (h r_p).
"""

import numpy as np
import pytest
import fmpy

import hostlib
from hostlib import (ANGULAR_JERK_MAX, INERTIA, JERK_MAX, MASS, SPOOL_DAMPING, SPOOL_INERTIA, SPOOL_RADIUS, STEP,
                     TENSIONS, TORQUES)

H = STEP
GAIN = 5.0  # N of tension per N of force along the path (measured 1.79; see test_wrench_gain)
R_ATTACH = 0.125  # |r_Bi/P| (m): a moment error d M acts on the tensions as d M / r_B
R_TIP = 0.22  # |r_C2/P| (m), ~0.2175: tip acceleration -> platform acceleration adds r d alpha
TAU_PEAK = 2.2e4  # N, above the reference's 21,571 N
L_MIN = 0.6  # m, below the shortest wire in the reference (0.639 m)


def tension_tolerance(da: float, dalpha: float, dx: float) -> float:
    return GAIN * (MASS * (da + R_TIP * dalpha) + INERTIA * dalpha / R_ATTACH) + TAU_PEAK * dx / L_MIN


def torque_tolerance(tau_tol: float, dv_end: float, dv_start: float) -> float:
    return SPOOL_RADIUS * tau_tol + SPOOL_DAMPING * dv_end / SPOOL_RADIUS + SPOOL_INERTIA * (dv_end + dv_start) / (H * SPOOL_RADIUS)


# path.source 1: second-order extrapolation from the exact pose, velocity and acceleration.
TOL_TENSION_1 = tension_tolerance(da=JERK_MAX * H, dalpha=ANGULAR_JERK_MAX * H, dx=JERK_MAX * H**3 / 6)  # 7.4e-3 N
TOL_TORQUE_1 = torque_tolerance(TOL_TENSION_1, dv_end=JERK_MAX * H**2 / 2, dv_start=0.0)  # 3.8e-4 N m
# path.source 2: derivatives from the quadratic through x(t_{k-2}), x(t_{k-1}), x(t_k),
# extrapolated to t_{k+1}. Its error there is x'''/6 (t-t_k)(t-t_{k-1})(t-t_{k-2}):
# position J h*2h*3h/6 = J h^3; velocity (J/6)(2+3+6) h^2 = 11/6 J h^2 (J h^2/3 at t_k);
# acceleration: the second divided difference is a(t_{k-1}), 2h before t_{k+1}: 2 J h.
TOL_TENSION_2 = tension_tolerance(da=2 * JERK_MAX * H, dalpha=2 * ANGULAR_JERK_MAX * H, dx=JERK_MAX * H**3)  # 1.65e-2 N
TOL_TORQUE_2 = torque_tolerance(TOL_TENSION_2, dv_end=11 / 6 * JERK_MAX * H**2, dv_start=JERK_MAX * H**2 / 3)  # 8.5e-4 N m
# Measured (FMU of this commit): source 1: 2.46e-3 N, 1.26e-4 N m; source 2: 4.91e-3 N,
# 2.57e-4 N m, largest at t = 0.01-0.02 s and 10 s where the jerk is largest; the cut
# starts and ends at the same samples as the built-in path (no cut.active mismatch).

OUTPUTS = TENSIONS + TORQUES + ["cut.active", "cut.force", "tensions.peak", "tool.x", "tool.y"]


def run(fmu_path, **kw):
    return fmpy.simulate_fmu(fmu_path, stop_time=hostlib.STOP_TIME, output_interval=H, output=OUTPUTS, **kw)


@pytest.fixture(scope="module")
def planned(fmu_path):
    return run(fmu_path)


def compare(r, planned, tol_tension, tol_torque):
    """Max deviations of r from the planned run; samples where cut.active differs (allowed
    only right next to a cut transition of the planned run) are excluded."""
    t = planned["time"]
    assert len(r) == len(planned) and np.array_equal(r["time"], t)
    transitions = hostlib.cut_transitions(planned["cut.active"])
    assert len(transitions) == 2, "one cut: a start and an end"
    differ = np.flatnonzero(r["cut.active"] != planned["cut.active"])
    near = {k + d for k in transitions for d in (-1, 0, 1)}
    assert set(differ) <= near, f"cut.active differs away from the cut transitions at t = {t[differ]}"
    keep = r["cut.active"] == planned["cut.active"]
    dev_t = max(np.max(np.abs(r[v] - planned[v])[keep]) for v in TENSIONS)
    dev_q = max(np.max(np.abs(r[v] - planned[v])[keep]) for v in TORQUES)
    print(f"max |d tension| = {dev_t:.3e} N (tol {tol_tension:.2e}), max |d torque| = {dev_q:.3e} N m "
          f"(tol {tol_torque:.2e}), cut.active mismatches: {len(differ)}")
    for v in TENSIONS:
        d = np.abs(r[v] - planned[v])
        d[~keep] = 0
        k = int(np.argmax(d))
        assert d[k] <= tol_tension, f"{v}: {r[v][k]} vs {planned[v][k]} at t = {t[k]} s"
    for v in TORQUES:
        d = np.abs(r[v] - planned[v])
        d[~keep] = 0
        k = int(np.argmax(d))
        assert d[k] <= tol_torque, f"{v}: {r[v][k]} vs {planned[v][k]} at t = {t[k]} s"
    # The first sample is computed from the inputs of t = 0 themselves: exact.
    for v in TENSIONS + TORQUES:
        assert abs(r[v][0] - planned[v][0]) <= 1e-9 * max(1.0, abs(planned[v][0]))
    # The cut force is unaffected (the errors lie along the cutting line).
    assert np.allclose(r["cut.force"][keep], planned["cut.force"][keep], rtol=1e-9, atol=1e-6)
    return dev_t, dev_q


def test_python_path_is_the_reference_path(reference):
    """The path computed here from the paper's formulas is the CLI's tool tip."""
    p = hostlib.paper_path(reference["time_s"])
    assert np.max(np.abs(p["x"] - reference["tip_x_m"])) < 1e-12
    assert np.max(np.abs(p["y"] - reference["tip_y_m"])) < 1e-12
    assert np.max(np.abs(p["phi"] - reference["platform_phi_rad"])) < 1e-14
    # Velocities: central differences of the analytic positions match the analytic v.
    t = reference["time_s"]
    eps = 1e-4
    pp, pm = hostlib.paper_path(t + eps), hostlib.paper_path(t - eps)
    inner = (t > eps) & (t < 10 - eps)
    for c, dc in (("x", "vx"), ("y", "vy"), ("phi", "omega"), ("vx", "ax"), ("vy", "ay"), ("omega", "alpha")):
        fd = (pp[c] - pm[c]) / (2 * eps)
        assert np.max(np.abs(fd - p[dc])[inner]) < 1e-8, c


def test_wrench_gain(fmu_path, planned):
    """The assumption behind GAIN: a 1 N force on the platform along the path (the
    direction of the acceleration error) changes no tension by more than GAIN newtons."""
    t = hostlib.sample_times()
    u = (hostlib.W6 - hostlib.W5) / hostlib.PATH_LENGTH
    sig = np.zeros(len(t), dtype=[("time", float), ("externalWrench.Fx", float), ("externalWrench.Fy", float),
                                  ("externalWrench.Mz", float), ("specificEnergy", float)])
    sig["time"], sig["externalWrench.Fx"], sig["externalWrench.Fy"], sig["specificEnergy"] = t, u[0], u[1], 4e8
    r = run(fmu_path, input=sig)
    gain = max(np.max(np.abs(r[v] - planned[v])) for v in TENSIONS)
    print(f"tension change per newton along the path: {gain:.3f} N/N (GAIN = {GAIN})")
    assert 0.1 < gain <= GAIN


def test_path_source_1_matches_planned(fmu_path, planned):
    sig = hostlib.input_signals(hostlib.sample_times())
    r = run(fmu_path, input=sig, start_values={"path.source": 1})
    dev_t, _ = compare(r, planned, TOL_TENSION_1, TOL_TORQUE_1)
    # Not trivially equal: the extrapolation is visible (else the test would not test timing).
    assert dev_t > 1e-6
    # The tip at t_{k+1} is the extrapolation from the inputs of t_k, x + v h + a h^2/2
    # (the timing described above), within J h^3/6 of the path.
    for c in ("x", "y"):
        x, v, a = (sig[f"toolPath.{n}"] for n in (c, "v" + c, "a" + c))
        assert np.max(np.abs(r[f"tool.{c}"][1:] - (x[:-1] + v[:-1] * H + 0.5 * a[:-1] * H**2))) < 1e-13
        assert r[f"tool.{c}"][0] == x[0]
    assert np.max(np.abs(r["tool.x"] - planned["tool.x"])) <= JERK_MAX * H**3 / 6 * 1.01
    assert abs(r["tensions.peak"][-1] - planned["tensions.peak"][-1]) <= TOL_TENSION_1


def test_path_source_2_matches_planned(fmu_path, planned):
    # Positions only; the derivative inputs are given as 0, which path.source 2 must ignore
    # (were they used, the tip would be at rest and no cut would happen).
    sig = hostlib.input_signals(hostlib.sample_times(), zero=("vx", "vy", "omega", "ax", "ay", "alpha"))
    r = run(fmu_path, input=sig, start_values={"path.source": 2})
    compare(r, planned, TOL_TENSION_2, TOL_TORQUE_2)
    # The tip at t_{k+1}: the quadratic through x_{k-2}, x_{k-1}, x_k extrapolated by h,
    # 3 x_k - 3 x_{k-1} + x_{k-2}; with fewer samples: x_0 (at rest) and 2 x_1 - x_0.
    for c in ("x", "y"):
        x, got = sig[f"toolPath.{c}"], r[f"tool.{c}"]
        assert got[0] == x[0] and abs(got[1] - x[0]) < 1e-15 and abs(got[2] - (2 * x[1] - x[0])) < 1e-13
        assert np.max(np.abs(got[3:] - (3 * x[2:-1] - 3 * x[1:-2] + x[:-3]))) < 1e-13
    assert np.max(np.abs(r["tool.x"] - planned["tool.x"])) <= JERK_MAX * H**3 * 1.01
    assert abs(r["tensions.peak"][-1] - planned["tensions.peak"][-1]) <= TOL_TENSION_2


def test_tolerances_are_what_the_docstring_says():
    assert TOL_TENSION_1 == pytest.approx(7.4e-3, rel=0.05)
    assert TOL_TORQUE_1 == pytest.approx(3.8e-4, rel=0.05)
    assert TOL_TENSION_2 == pytest.approx(1.65e-2, rel=0.05)
    assert TOL_TORQUE_2 == pytest.approx(8.5e-4, rel=0.05)
