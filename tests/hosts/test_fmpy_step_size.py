"""FMPy with other communication steps (output_interval 0.05 s and 0.002 s).

The tensions depend on the pose and acceleration at a sample only (eq. 2), not on the step,
so at the times both grids share they equal the reference. The peak tension is the largest
*sampled* one: it is reached at the last sample inside the material, just before the cut ends
(t_end ~ 6.926 s), where wire 2 rises at up to S = max |d tau/dt| ~ 1.13e4 N/s (1.25e4 N/s
with a 10 % margin). The last sample in the cut lies within one step h before t_end, so a
run's peak is within S h below the continuous peak, and two runs differ by at most
S max(h, 0.01 s): 624 N for h = 0.05 s, 125 N for h = 0.002 s against the 0.01 s reference
(measured: -226.0 N, peak 21,345.3 N at 6.900 s; +68.6 N, peak 21,639.8 N at 6.926 s)."""

import numpy as np
import pytest
import fmpy

import hostlib

OUTPUTS = hostlib.TENSIONS + ["tensions.peak", "tensions.peakTime", "cut.active"]


def max_tension_rate(reference) -> float:
    """S: largest |d tau_i/dt| over the cut (backward differences of the reference), with
    10 % for the curvature within a step (the rate grows by ~1 % per 0.01 s near t_end)."""
    t = reference["time_s"]
    cut = reference["cut_active"].astype(bool)
    rates = [np.abs(np.diff(reference[c]) / np.diff(t))[cut[1:] & cut[:-1]] for c in hostlib.REF_TENSIONS]
    return 1.1 * max(r.max() for r in rates)


@pytest.mark.parametrize("h", [0.05, 0.002])
def test_other_step_size(fmu_path, reference, reference_peak, h):
    r = fmpy.simulate_fmu(fmu_path, stop_time=10.0, output_interval=h, output=OUTPUTS)
    n = int(round(10.0 / h))
    assert len(r) == n + 1 and abs(r["time"][-1] - 10.0) < 1e-9
    tensions = np.vstack([r[v] for v in hostlib.TENSIONS])
    assert np.all(np.isfinite(tensions))
    # Samples on the reference's grid are the reference's (tensions do not depend on h).
    common = np.flatnonzero(np.abs(r["time"] / 0.01 - np.round(r["time"] / 0.01)) < 1e-6)
    idx = np.round(r["time"][common] / 0.01).astype(int)
    assert len(common) == min(n, 1000) + 1
    for v, c in zip(hostlib.TENSIONS, hostlib.REF_TENSIONS):
        assert np.allclose(r[v][common], reference[c][idx], rtol=1e-9, atol=1e-9 * reference_peak), v
    # The peak moves by less than S max(h, 0.01).
    peak = r["tensions.peak"][-1]
    assert peak == pytest.approx(tensions.max(), rel=1e-12)
    bound = max_tension_rate(reference) * max(h, 0.01)
    print(f"h = {h}: peak {peak:.3f} N at t = {r['tensions.peakTime'][-1]:.3f} s, change {peak - reference_peak:+.3f} N, "
          f"bound {bound:.1f} N")
    assert abs(peak - reference_peak) <= bound
    # Still the paper's: wire 2 near the end of the cut, about 2e4 N.
    assert 1.8e4 <= peak <= 2.3e4
    assert np.argmax(tensions.max(axis=1)) == 1
    t_cut = r["time"][r["cut.active"]]
    # The reference cuts at 3.08 but not 3.07 s, at 6.92 but not 6.93 s: the cut starts in
    # (3.07, 3.08] and ends in [6.92, 6.93); the first and last samples inside lie within h.
    eps = 1e-9
    assert 3.07 < t_cut[0] < 3.08 + h + eps and 6.92 - h - eps < t_cut[-1] < 6.93
    assert t_cut[-1] <= r["tensions.peakTime"][-1] + 1e-9
