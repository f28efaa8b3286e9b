"""The test bench of systems/test-bench (CableCut + WinchDrive + PlatformVibration) in every
master: run.py (FMPy, our loop), libcosim (OspSystemStructure.xml), Ecos and FMPy's
simulate_ssp (TestBench.ssp), and the FMU container (TestBench.fmu under plain FMPy). Each
runs the paper's 10 s at 1 ms to the end; they agree as docs/test-bench.md says (libcosim also from the SSP); an ideal
drive leaves almost nothing for the platform to vibrate from."""

import sys

import numpy as np
import pytest

from conftest import REPO, fmu_dir

sys.path.insert(0, str(REPO / "systems" / "test-bench"))
import bench  # noqa: E402
import masters  # noqa: E402
import run  # noqa: E402

# An ideal drive: a current loop far faster than the communication step, no limits.
IDEAL = run.IDEAL

# Masters with the same algorithm (Jacobi from the initial outputs) agree to round-off;
# what is left is libcosim's and Ecos' time arithmetic (integer nanoseconds; accumulated
# double steps), an ulp or so in CableCut's planned path, amplified by nothing (measured in
# docs/test-bench.md).
RTOL_SAME_ALGORITHM = 1e-9
# FMPy's simulate_ssp starts every connection at 0 instead of the initial outputs: its
# first step runs the drives from zero demand and the platform from K = 0, and the start
# transient decays with the platform's damping. After 50 ms it agrees to this fraction of
# each variable's scale (measured: see docs/test-bench.md).
RTOL_FMPY_SSP_AFTER_SETTLE = 0.05


@pytest.fixture(scope="session")
def bench_dir(tmp_path_factory, winch_drive_fmu, platform_vibration_fmu, fmu_path):
    d = tmp_path_factory.mktemp("test-bench")
    bench.build(fmu_dir(), d)
    return d


@pytest.fixture(scope="session")
def reference_run(bench_dir):
    return run.simulate(bench_dir)


def test_committed_files_are_generated_from_bench_py():
    assert bench.check() == 0


def test_bench_runs_the_paper_to_the_end(reference_run):
    r = reference_run
    assert len(r) == 10_001 and r["time_s"][-1] == pytest.approx(10.0, abs=1e-12)
    a = run.answers(r)
    cut = a["cut_window_s"]
    # CableCut's contact at 1 ms samples (the paper: 3.06 s to 6.94 s; 3.08 to 6.92 at 10 ms)
    assert cut is not None and 3.06 <= cut[0] <= 3.08 and 6.92 <= cut[1] <= 6.94, cut
    for k in ("entry_tracking_error_nm", "peak_current_a", "energy_total_j", "peak_depth_deviation_m"):
        assert np.isfinite(a[k]), k
    # the drives deliver the demand to a small fraction once settled, with a real lag
    assert 0 < a["entry_tracking_error_nm"] < 0.1 * 1078.6
    assert a["energy_total_j"] > 0
    # PlatformVibration's deviation stays small: a few µm to a few mm, not a blow-up
    assert 0 < abs(a["peak_depth_deviation_m"]) < 5e-3


def _away_from_the_jumps(r):
    """Communication points away from the cut's entry and exit, where CableCut's demand jumps
    in one sample (the cutting force appears and vanishes at once) and any master's one-step
    delay shows that jump whole, whatever the drive."""
    t, h = r["time_s"], r["time_s"][1] - r["time_s"][0]
    keep = np.ones(len(t), bool)
    for c in run.cut_window(r):
        keep &= ~((t >= c - 1.5 * h) & (t <= c + 3.5 * h))
    return keep


def test_ideal_drive_leaves_nothing_to_vibrate(bench_dir):
    """At 0.1 ms steps (the default drive's 1 kHz loop is then slower than a step) over the
    cut's entry: with an ideal drive the unbalanced force away from the jump is ~0 (< 1 % of
    the default drive's), and the platform's deviation shrinks."""
    runs = {}
    for name, over in (("default", []), ("ideal", IDEAL)):
        r = run.simulate(bench_dir, step=1e-4, stop=3.5, overrides=over)
        force = np.hypot(r["CableCut.wrench.unbalanced.Fx"], r["CableCut.wrench.unbalanced.Fy"])
        runs[name] = (force[_away_from_the_jumps(r)].max(), np.abs(r["PlatformVibration.deviation.depth"]).max())
    (f_default, d_default), (f_ideal, d_ideal) = runs["default"], runs["ideal"]
    assert f_ideal < 0.01 * f_default, runs
    assert d_ideal < 0.75 * d_default, runs


@pytest.mark.parametrize("master", ["libcosim", "libcosim-ssp", "ecos", "container"])
def test_masters_agree(bench_dir, reference_run, master):
    got = masters.MASTERS[master](bench_dir, bench.STOP)
    res = masters.compare(reference_run, got, masters.SKIP.get(master, set()))
    assert res["steps"] == 10_000
    assert res["worst_all"] <= RTOL_SAME_ALGORITHM, res


def test_fmpy_simulate_ssp(bench_dir, reference_run):
    got = masters.fmpy_ssp(bench_dir, bench.STOP)
    res = masters.compare(reference_run, got)
    assert res["steps"] >= 10_000
    assert res["worst_after_settle"] <= RTOL_FMPY_SSP_AFTER_SETTLE, res


def test_depth_loop_is_sound_only_at_short_steps(bench_dir):
    """deviation.depth -> cut.depthDeviation (run.py --depth-loop): at 0.1 ms the loop is
    stable and stiffens the cut (a smaller deviation at entry than with the loop open); at
    1 ms its one-step delay makes it diverge, which is why the bench files leave it open."""
    open_loop = run.answers(run.simulate(bench_dir, step=1e-4, stop=3.5))
    closed = run.answers(run.simulate(bench_dir, step=1e-4, stop=3.5, depth_loop=True))
    assert 0.5 * abs(open_loop["peak_depth_deviation_m"]) < abs(closed["peak_depth_deviation_m"])
    assert abs(closed["peak_depth_deviation_m"]) < abs(open_loop["peak_depth_deviation_m"])
    diverged = run.answers(run.simulate(bench_dir, step=1e-3, stop=4.0, depth_loop=True))
    assert diverged["peak_depth_deviation_any_time_m"] > 1.0, diverged
