"""systems/sweep/sweep.py (issue 13, item 5): parameter sweeps of CableCut.fmu on
dask.distributed. One sweep of a small grid through the command line on a 2-worker
LocalCluster, in tasks of three points (so that points run after fmi2Reset, after a good run
and after a refused one), is compared with the same points run one by one in this process by
FMPy's own simulate_fmu (a fresh instance each, reductions here with numpy): equal bit for
bit. Half of the points carry a cut width the FMU refuses: they are rows with the error, the
others finish. A second sweep goes to a running scheduler through --scheduler; an FMU that
cannot be loaded fails whole tasks, whose points are still rows."""

import subprocess
import sys

import numpy as np
import pytest

import hostlib
from conftest import REPO

sys.path.insert(0, str(REPO / "systems" / "sweep"))
import sweep  # noqa: E402

SCRIPT = REPO / "systems" / "sweep" / "sweep.py"

# 8 points: depth x energy x width, the width varying fastest; -4 mm is refused (range 0 …)
# at fmi2ExitInitializationMode, which names the parameter. 9 J/mm³ makes the cut infeasible: with stopOnInfeasible the step
# is discarded and the row records where the run stopped.
GRID = """
[experiment]
stop_time = 10.0
step_size = 0.01
chunk_size = 3

[parameters]
"cut.depth" = [0.001, 0.0005]
specificEnergy = [0.4e9, 9.0e9]
"cut.width" = [0.004, -0.004]

[fixed]
material = 1
"tensions.stopOnInfeasible" = true
"""

REQUIRED = ["max_tension_n", "max_torque_nm", "all_feasible", "min_margin_n", "recommended_wire",
            "lowest_frequency_hz", "error"]
NUMBERS = ["max_tension_n", "max_torque_nm", "min_margin_n", "lowest_frequency_hz", "peak_time_s",
           "recommended_diameter_m", "end_time_s"]


def run_cli(*args, timeout=120):
    r = subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, f"sweep.py failed ({r.returncode}):\n{r.stdout}\n{r.stderr}"
    return r


@pytest.fixture(scope="module")
def grid_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("sweep-grid") / "grid.toml"
    path.write_text(GRID)
    return path


@pytest.fixture(scope="module")
def swept(grid_file, fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep-out")
    run_cli("--grid", grid_file, "--workers", 2, "--out", out, "--fmu", fmu_path, "--quiet")
    return out, sweep.read_csv(out / "results.csv")


def one_by_one(fmu_path, values, stop=hostlib.STOP_TIME, step=hostlib.STEP):
    """The point through fmpy.simulate_fmu on a fresh instance; the sweep's reductions
    written again here: {column: value}, or {"error": text} when FMPy raises."""
    import fmpy

    outputs = hostlib.TENSIONS + hostlib.TORQUES + [
        "tensions.margin", "mode[1].frequency", "tensions.feasible", "tensions.peak", "tensions.peakTime",
        "tensions.peakWire", "wire.recommendedDiameter"]
    try:
        r = fmpy.simulate_fmu(fmu_path, stop_time=stop, output_interval=step, start_values=values, output=outputs)
    except Exception as e:  # what the sweep must report as the row's error
        return {"error": str(e)}
    reached = bool(np.isclose(r["time"][-1], stop))
    return {
        "max_tension_n": float(r["tensions.peak"][-1]),
        "max_torque_nm": float(np.max(np.abs([r[v] for v in hostlib.TORQUES]))),
        "all_feasible": bool(np.all(r["tensions.feasible"])) and reached,
        "min_margin_n": float(np.min(r["tensions.margin"])),
        "lowest_frequency_hz": float(np.min(r["mode[1].frequency"])),
        "peak_time_s": float(r["tensions.peakTime"][-1]),
        "peak_wire": int(r["tensions.peakWire"][-1]),
        "recommended_diameter_m": float(r["wire.recommendedDiameter"][-1]),
        "end_time_s": float(r["time"][-1]),
        "max_sampled_tension_n": float(np.max([r[v] for v in hostlib.TENSIONS])),
        "error": None if reached else "stopped",
    }


def test_results_csv_has_the_columns(swept, grid_file):
    out, rows = swept
    header = (out / "results.csv").read_text().splitlines()[0].split(",")
    assert header[0] == "point"
    assert header[1:5] == ["material", "tensions.stopOnInfeasible", "cut.depth", "specificEnergy"]
    assert header[5] == "cut.width"
    for c in REQUIRED:
        assert c in header, c
    assert header[-1] == "error"
    assert [int(r["point"]) for r in rows] == list(range(8))
    assert (out / "sweep.svg").stat().st_size > 1000
    assert (out / "sweep.json").is_file()


def test_two_workers_equal_the_points_run_one_by_one(swept, grid_file, fmu_path):
    _, rows = swept
    grid = sweep.load_grid(grid_file)
    points = grid.points()
    assert len(rows) == len(points) == 8
    compared = 0
    for row, values in zip(rows, points):
        want = one_by_one(fmu_path, values)
        if values["cut.width"] < 0:  # FMPy raises too; the row: test_invalid_points_are_rows_with_their_error
            assert set(want) == {"error"} and "fmi2ExitInitializationMode" in want["error"], want
            continue
        assert want.get("max_tension_n") is not None, want
        for c in NUMBERS:
            got = float(row[c])
            assert got == want[c], f"point {row['point']} {c}: sweep {got!r}, one by one {want[c]!r}"
        assert int(row["peak_wire"]) == want["peak_wire"]
        assert row["all_feasible"] == ("true" if want["all_feasible"] else "false")
        assert (row["error"] == "") == (want["error"] is None), (row["error"], want["error"])
        # tensions.peak is the largest tension sampled
        assert float(row["max_tension_n"]) == want["max_sampled_tension_n"]
        compared += 1
    assert compared == 4


def test_sweep_equals_serial_runner_in_every_column(swept, grid_file, fmu_path):
    """The same points through sweep.run_serial (a fresh instance each, no dask): every
    column, the rope's name included, is the same text."""
    out, rows = swept
    grid = sweep.load_grid(grid_file)
    from fmpy import read_model_description

    sweep.check_grid(grid, read_model_description(fmu_path))
    serial = sweep.run_serial(fmu_path, grid)
    path = out.parent / "serial.csv"
    sweep.write_csv(serial, grid, path)
    assert sweep.read_csv(path) == rows


def test_invalid_points_are_rows_with_their_error(swept):
    _, rows = swept
    bad = [r for r in rows if float(r["cut.width"]) < 0]
    good = [r for r in rows if float(r["cut.width"]) > 0]
    assert len(bad) == len(good) == 4
    for r in bad:
        assert "fmi2ExitInitializationMode" in r["error"], r["error"]
        assert "invalid parameter cut.width" in r["error"], r["error"]  # the FMU's log message
        assert r["max_tension_n"] == "" and r["all_feasible"] == ""
    for r in good:
        assert float(r["max_tension_n"]) > 0 and r["recommended_wire"]
    # 9 J/mm³ with stopOnInfeasible: discarded at the cut's entry, reported with where
    stopped = [r for r in good if float(r["specificEnergy"]) > 1e9]
    assert len(stopped) == 2
    for r in stopped:
        assert "fmi2DoStep" in r["error"] and r["all_feasible"] == "false"
        assert 2.5 < float(r["end_time_s"]) < 4.0, r["end_time_s"]


def test_default_point_gives_the_papers_peak(swept, reference_peak):
    _, rows = swept
    (row,) = [r for r in rows if r["cut.depth"] == "0.001" and r["specificEnergy"] == "400000000.0"
              and r["cut.width"] == "0.004"]
    peak = float(row["max_tension_n"])
    assert peak == pytest.approx(reference_peak, rel=hostlib.RTOL_REFERENCE)
    assert peak == pytest.approx(21_571.3, abs=0.05)
    assert row["all_feasible"] == "true" and row["error"] == ""
    assert float(row["peak_time_s"]) == pytest.approx(6.92)


def test_scheduler_address(tmp_path, fmu_path):
    """--scheduler: a running scheduler (here a 1-worker LocalCluster started by the test)
    takes the same sweep."""
    from distributed import LocalCluster

    grid = tmp_path / "grid.toml"
    grid.write_text('[parameters]\n"cut.depth" = [0.001]\n"wire.axialRigidity" = [4.0e6, 8.0e6]\n')
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        run_cli("--grid", grid, "--scheduler", cluster.scheduler_address, "--out", tmp_path / "out",
                "--fmu", fmu_path, "--quiet", "--no-plot")
    rows = sweep.read_csv(tmp_path / "out" / "results.csv")
    assert [r["error"] for r in rows] == ["", ""]
    f = [float(r["lowest_frequency_hz"]) for r in rows]
    assert f[1] > f[0] > 0  # stiffer ropes, higher modes
    want = one_by_one(fmu_path, {"cut.depth": 0.001, "wire.axialRigidity": 8.0e6})
    assert float(rows[1]["lowest_frequency_hz"]) == want["lowest_frequency_hz"]


def test_bad_grids_are_refused_before_running(tmp_path, fmu_path):
    cases = {
        '[parameters]\n"cut.dept" = [0.001]\n': "no variable 'cut.dept'",
        '[parameters]\n"wire[1].tension" = [1.0]\n': "output",
        '[parameters]\nmaterial = [1.5]\n': "Integer",
        '[parameters]\n"cut.depth" = 0.001\n': "non-empty list",
        '[fixed]\nmaterial = 1\n': "[parameters]",
    }
    for text, expect in cases.items():
        grid = tmp_path / "bad.toml"
        grid.write_text(text)
        r = subprocess.run([sys.executable, str(SCRIPT), "--grid", str(grid), "--out", str(tmp_path / "o"),
                            "--fmu", fmu_path], capture_output=True, text=True, timeout=60)
        assert r.returncode == 2 and expect in r.stderr, (text, r.stderr)


def test_a_failed_task_is_rows_with_its_error(tmp_path, fmu_path):
    """An FMU whose library cannot be loaded fails every task as a whole: each point is still
    a row, with the task's error."""
    import zipfile

    bad = tmp_path / "Broken.fmu"
    with zipfile.ZipFile(fmu_path) as src, zipfile.ZipFile(bad, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            dst.writestr(item, b"not a library" if item.filename.endswith(".so") else data)
    grid = tmp_path / "grid.toml"
    grid.write_text('[parameters]\n"cut.depth" = [0.0005, 0.001, 0.0015]\n')
    run_cli("--grid", grid, "--workers", 1, "--chunk", 2, "--out", tmp_path / "out", "--fmu", bad, "--quiet",
            "--no-plot")
    rows = sweep.read_csv(tmp_path / "out" / "results.csv")
    assert [r["point"] for r in rows] == ["0", "1", "2"]
    for r in rows:
        assert r["error"].startswith("task failed:") and "Failed to load shared library" in r["error"], r["error"]
        assert r["max_tension_n"] == ""
