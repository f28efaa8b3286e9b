"""The test bench in every master, compared with run.py (FMPy, our own loop):

    libcosim    OspSystemStructure.xml      (libcosimpy, fixed-step algorithm)
    libcosim-ssp TestBench.ssp              (libcosimpy CosimExecution.from_ssp_file)
    ecos        TestBench.ssp               (ecospy, fixed-step algorithm)
    fmpy-ssp    TestBench.ssp               (fmpy.ssp.simulation.simulate_ssp)
    container   TestBench.fmu               (fmucontainer's FMU, run by plain fmpy.simulate_fmu)

    python3 systems/test-bench/masters.py [--bench DIR] [--stop T] [--only NAME,...]

DIR is what `bench.py build` assembled (default target/test-bench). Writes
DIR/masters.json: per master, per compared variable, the largest difference from run.py
relative to the variable's scale (its largest magnitude in run.py's run), first over the
whole run and then after the first 50 ms (FMPy's simulate_ssp starts every connection at 0
instead of propagating the initial outputs, see docs/test-bench.md).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench  # noqa: E402
import run  # noqa: E402

# What the masters are compared on: one or two variables of every kind, not all 80 (reading
# every output every step through ctypes costs more than the simulation).
COMPARED = [
    "CableCut.wire[2].motorTorque",
    "CableCut.wire[2].spoolSpeed",
    "WinchDrive.drive[2].torque",
    "WinchDrive.drive[2].current",
    "WinchDrive.drive[2].voltage",
    "WinchDrive.drive[2].energy",
    "CableCut.wrench.unbalanced.Fx",
    "CableCut.wrench.unbalanced.Mz",
    "CableCut.stiffness.xx",
    "PlatformVibration.deviation.x",
    "PlatformVibration.deviation.phi",
    "PlatformVibration.deviation.depth",
]
SETTLE = 0.05  # s

# Outputs with direct feedthrough (ModelStructure): CableCut's unbalanced wrench depends on
# wire[i].driveTorque, PlatformVibration's depth on platform.x/y and tool.x/y. Every master
# transfers them as read before the connections are applied (Jacobi); ecospy's get_real
# reads after, so Ecos shows them for the next step's inputs. For Ecos they are left out of
# the comparison: what the downstream FMU received is checked through its state
# (deviation.x, deviation.phi), which agrees.
FEEDTHROUGH = {"CableCut.wrench.unbalanced.Fx", "CableCut.wrench.unbalanced.Mz", "PlatformVibration.deviation.depth"}


def split(column: str) -> tuple[str, str]:
    fmu, _, var = column.partition(".")
    return fmu, var


def _n_steps(stop: float) -> int:
    return int(round((stop - bench.START) / bench.STEP))


def libcosim(d: Path, stop: float, ssp: bool = False) -> dict[str, np.ndarray]:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    if ssp:
        # from_ssp_file takes the step in integer nanoseconds
        ex = CosimExecution.from_ssp_file(ssp_path=str(d / "TestBench.ssp"), step_size=round(bench.STEP * 1e9))
    else:
        ex = CosimExecution.from_osp_config_file(osp_path=str(d / "OspSystemStructure.xml"))
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    idx = {}
    refs = {}
    for c in COMPARED:
        f, v = split(c)
        i = ex.slave_index_from_instance_name(f)
        vr = {x.name.decode(): x.reference for x in ex.slave_variables(i)}
        idx[c], refs[c] = i, vr[v]
    n = _n_steps(stop)
    out = {c: np.empty(n) for c in COMPARED}
    t = np.empty(n)
    for k in range(n):
        assert ex.step(step_count=1), f"libcosim step {k} failed"
        t[k] = ex.status().current_time * 1e-9
        for c in COMPARED:
            out[c][k] = obs.last_real_values(slave_index=idx[c], variable_references=[refs[c]])[0]
    out["time_s"] = t
    return out


def ecos(d: Path, stop: float) -> dict[str, np.ndarray]:
    from ecospy import EcosSimulation

    sim = EcosSimulation(ssp_path=str(d / "TestBench.ssp"), step_size=bench.STEP)
    sim.init(parameter_set=bench.PARAMETER_SET)
    n = _n_steps(stop)
    out = {c: np.empty(n) for c in COMPARED}
    t = np.empty(n)
    ids = {c: c.replace(".", "::", 1) for c in COMPARED}
    for k in range(n):
        sim.step()
        t[k] = sim.get_time()
        for c in COMPARED:
            out[c][k] = sim.get_real(ids[c])
    sim.terminate()
    sim.free()
    out["time_s"] = t
    return out


def fmpy_ssp(d: Path, stop: float) -> dict[str, np.ndarray]:
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(d / "TestBench.ssp"))

    # simulate_ssp applies only the parameter set it is given, named by element path.
    class Parameter:
        def __init__(self, name, value):
            self.name, self.value = name, value

    class Parameters:
        parameters = []

    for e in ssd.system.elements:
        for b in e.parameterBindings:
            for ps in b.parameterValues:
                for p in ps.parameters:
                    value = p.value
                    if p.type == "Boolean":
                        value = 1.0 if str(value).lower() in ("true", "1") else 0.0
                    Parameters.parameters.append(Parameter(f"{e.name}.{p.name}", value))
    r = simulate_ssp(str(d / "TestBench.ssp"), stop_time=stop, step_size=bench.STEP, parameter_set=Parameters)
    # simulate_ssp records the time at the start of each step with the values at its end.
    out = {c: np.asarray(r[c], dtype=float) for c in COMPARED}
    out["time_s"] = np.asarray(r["time"], dtype=float) + bench.STEP
    return out


def container(d: Path, stop: float) -> dict[str, np.ndarray]:
    import fmpy

    r = fmpy.simulate_fmu(
        str(d / "TestBench.fmu"),
        stop_time=stop,
        step_size=bench.STEP,
        output_interval=bench.STEP,
        output=COMPARED,
    )
    out = {c: np.asarray(r[c], dtype=float)[1:] for c in COMPARED}
    out["time_s"] = np.asarray(r["time"], dtype=float)[1:]
    return out


MASTERS = {
    "libcosim": libcosim,
    "libcosim-ssp": lambda d, stop: libcosim(d, stop, ssp=True),
    "ecos": ecos,
    "fmpy-ssp": fmpy_ssp,
    "container": container,
}
SKIP = {"ecos": FEEDTHROUGH}


def compare(ref: np.ndarray, got: dict[str, np.ndarray], skip: set[str] = frozenset()) -> dict:
    """Largest difference per compared column, relative to the column's scale in `ref`, on
    the communication points both have."""
    tr = ref["time_s"][1:]
    tg = got["time_s"]
    n = min(len(tr), len(tg))
    assert np.allclose(tg[:n], tr[:n], rtol=0, atol=1e-9), "the masters' communication points differ"
    late = tr[:n] > bench.START + SETTLE
    res = {"steps": int(n), "columns": {}}
    for c in COMPARED:
        if c in skip:
            continue
        want = np.asarray(ref[c][1 : n + 1], dtype=float)
        scale = max(float(np.max(np.abs(want))), 1e-300)
        diff = np.abs(np.asarray(got[c][:n], dtype=float) - want) / scale
        res["columns"][c] = {"all": float(diff.max()), "after_settle": float(diff[late].max()) if late.any() else 0.0}
    res["worst_all"] = max(v["all"] for v in res["columns"].values())
    res["worst_after_settle"] = max(v["after_settle"] for v in res["columns"].values())
    return res


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--bench", type=Path, default=None, help="the assembled bench (default target/test-bench)")
    p.add_argument("--stop", type=float, default=bench.STOP)
    p.add_argument("--only", default=",".join(MASTERS))
    a = p.parse_args()
    d = a.bench or bench.default_out_dir()
    ref = run.simulate(d, stop=a.stop)
    report = {}
    for name in a.only.split(","):
        got = MASTERS[name](d, a.stop)
        report[name] = compare(ref, got, SKIP.get(name, set()))
        r = report[name]
        print(f"{name:10s} {r['steps']} steps: largest difference from run.py {r['worst_all']:.3e} "
              f"(after {SETTLE * 1e3:.0f} ms: {r['worst_after_settle']:.3e}) of the variable's scale")
    (d / "masters.json").write_text(json.dumps(report, indent=2) + "\n")
    print(f"wrote {d / 'masters.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
