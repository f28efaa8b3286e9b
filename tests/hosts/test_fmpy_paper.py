"""FMPy without inputs (path.source = 0, the built-in path) reproduces the paper's
Section 3, and matches the Rust CLI's reference time series sample by sample."""

import subprocess

import numpy as np
from fmpy.util import read_csv

import hostlib
from test_fmpy_validate import console_script


def test_paper_section3(paper_run, reference_peak):
    r = paper_run
    assert len(r) == 1001 and r["time"][0] == 0.0 and abs(r["time"][-1] - 10.0) < 1e-12
    tensions = np.vstack([r[v] for v in hostlib.TENSIONS])
    peak = tensions.max()
    # Figure 7(a): the peak tension is about 2e4 N (the reference gives 21,571 N).
    assert 1.8e4 <= peak <= 2.3e4
    wire, k = np.unravel_index(np.argmax(tensions), tensions.shape)
    assert wire + 1 == 2, "the peak is in wire 2"
    assert abs(r["time"][k] - 6.92) < 1e-9
    assert abs(peak - reference_peak) <= hostlib.RTOL_REFERENCE * reference_peak
    # tensions.peak is the running maximum; at the end it is the run's peak.
    assert np.all(np.diff(r["tensions.peak"]) >= 0)
    assert np.allclose(r["tensions.peak"], np.maximum.accumulate(tensions.max(axis=0)), rtol=1e-12, atol=0)
    assert r["tensions.peakWire"][-1] == 2 and abs(r["tensions.peakTime"][-1] - 6.92) < 1e-9
    # Cutting between 3.08 and 6.92 s (the samples inside the material) with F_c = 1600 N.
    t = r["time"][r["cut.active"]]
    assert abs(t[0] - 3.08) < 1e-9 and abs(t[-1] - 6.92) < 1e-9
    assert np.all(np.diff(np.flatnonzero(r["cut.active"])) == 1), "one cut, no gaps"
    assert np.allclose(r["cut.force"][r["cut.active"]], 1600.0, rtol=1e-9)
    assert np.all(r["cut.force"][~r["cut.active"]] == 0.0)
    assert np.allclose(r["cut.thrust"][r["cut.active"]], 475.9, atol=0.05)
    # Within [tension.min, tension.max] = [2, 70000] N at every sample.
    assert np.all(r["tensions.feasible"])
    assert tensions.min() >= 2.0 - 1e-9 and tensions.max() <= 7e4


def test_every_sample_matches_reference(paper_run, reference):
    """All 37 reference columns, all 1001 samples, within 1e-9 relative (to the larger of
    |value| and the column family's largest magnitude)."""
    worst, var = hostlib.assert_close_to_reference(paper_run, reference)
    print(f"largest relative deviation from the reference: {worst:.3e} ({var})")


def test_fmpy_simulate_cli(fmu_path, reference, tmp_path):
    """The `fmpy simulate` command line, output written as CSV (full precision), read back."""
    out = tmp_path / "result.csv"
    # No Boolean outputs: fmpy.util.read_csv cannot parse the "True"/"False" write_csv writes.
    variables = hostlib.TENSIONS + hostlib.TORQUES + ["cut.force", "tensions.peak"]
    run = subprocess.run(
        [console_script("fmpy"), "simulate", fmu_path, "--output-interval", "0.01", "--output-file", str(out),
         "--output-variables", *variables],
        capture_output=True, text=True, timeout=300,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    r = read_csv(str(out))
    assert len(r) == 1001
    cols = hostlib.REF_TENSIONS + [f"torque_{i}_nm" for i in range(1, 5)] + ["cut_force_n"]
    hostlib.assert_close_to_reference(r, reference, columns=cols)
    ref_peak = max(reference[c].max() for c in hostlib.REF_TENSIONS)
    assert abs(r["tensions.peak"][-1] - ref_peak) <= hostlib.RTOL_REFERENCE * ref_peak
