"""The FMI 3.0 CableCut (target/fmu/fmi3/CableCut.fmu) under two more hosts, reproducing the
FMI 2.0 FMU's paper run (Section 3, 0 … 10 s, h = 0.01 s):

- Ecos (ecospy), one model in an EcosSimulationStructure: every scalar output equals the FMI 2.0
  FMU's under Ecos bit for bit at every step, and FMPy's FMI 2.0 run to RTOL (Ecos accumulates
  its time in steps of h, FMPy computes k·h: an ulp of t in the planned path).
- a container built with fmu-manipulation-toolbox's `fmucontainer -fmi 3`, run by FMPy: its
  outputs equal those of the same container built with `-fmi 2` around the FMI 2.0 FMU bit for
  bit, and FMPy's direct FMI 2.0 run to RTOL.

Arrays: Ecos 0.7.2 has no array properties (`wire.tension` reads as one value, not its
elements), and fmucontainer 2.0 declares the container's array output with its dimension but
transfers element 1 only; both are checked for what they do (see docs/fmi3.md).
"""

import json
import shutil
import subprocess

import fmpy
import numpy as np
import pytest
from fmpy.model_description import read_model_description

from test_fmi3 import fmi2_to_fmi3, fmi3_fmu  # noqa: F401 (fixture)
from test_fmpy_validate import console_script

RTOL = 1e-9
H, STEPS = 0.01, 1000


def scalar_outputs(fmu3):
    """The FMI 3.0 outputs that are not arrays: (name, type)."""
    md = read_model_description(fmu3)
    return [(v.name, v.type) for v in md.modelVariables
            if v.causality == "output" and not v.dimensions and v.type != "String"]


def ecos_run(fmu, names):
    from ecospy import EcosSimulation, EcosSimulationStructure

    s = EcosSimulationStructure()
    s.add_model("cc", fmu)
    sim = EcosSimulation(structure=s, step_size=H)
    assert sim.init()
    get = {"Float64": sim.get_real, "Real": sim.get_real, "Int32": sim.get_integer,
           "Integer": sim.get_integer, "Boolean": sim.get_bool}
    out = {n: np.empty(STEPS) for n, _ in names}
    for k in range(STEPS):
        sim.step()
        for n, ty in names:
            out[n][k] = get[ty](f"cc::{n}")
    t = sim.get_time()
    sim.terminate()
    sim.free()
    return t, out


def test_ecos_runs_the_fmi3_fmu_and_reproduces_the_fmi2_run(fmu_path, fmi3_fmu):
    names = scalar_outputs(fmi3_fmu)
    assert len(names) > 30
    t3, r3 = ecos_run(fmi3_fmu, names)
    t2, r2 = ecos_run(fmu_path, names)
    assert t3 == t2 and abs(t3 - 10.0) < 1e-9
    for n, _ in names:
        assert np.array_equal(r3[n].view(np.uint64), r2[n].view(np.uint64)), n
    # Against FMPy's FMI 2.0 run (the paper outputs).
    ref = fmpy.simulate_fmu(fmu_path, output=[n for n, _ in names])
    for n, _ in names:
        a, b = r3[n], np.asarray(ref[n], dtype=float)[1:]
        scale = max(np.max(np.abs(b)), 1.0)
        assert np.max(np.abs(a - b)) <= RTOL * scale, n
    assert 1.8e4 < r3["tensions.peak"][-1] < 2.3e4


def build_container(tmp, fmu, version, outputs):
    d = tmp / f"fmi{version}"
    d.mkdir()
    shutil.copyfile(fmu, d / "CableCut.fmu")
    spec = {"name": "CableCutContainer.fmu", "step_size": H, "mt": False, "sequential": False,
            "auto_link": False, "auto_input": False, "auto_output": False, "auto_parameter": False,
            "fmu": ["CableCut.fmu"], "output": [["CableCut.fmu", o, o] for o in outputs]}
    (d / "container.json").write_text(json.dumps(spec))
    proc = subprocess.run([console_script("fmucontainer"), "-container", "container.json", "-fmi", str(version),
                           "-fmu-directory", str(d)], cwd=d, capture_output=True, text=True, timeout=300)
    out = d / "CableCutContainer.fmu"
    assert proc.returncode == 0 and out.is_file(), proc.stdout + proc.stderr
    return str(out)


def test_fmucontainer_fmi3_container_reproduces_the_paper_run(tmp_path, fmu_path, fmi3_fmu):
    names = [n for n, _ in scalar_outputs(fmi3_fmu)]
    c3 = build_container(tmp_path, fmi3_fmu, 3, names + ["wire.tension"])
    c2 = build_container(tmp_path, fmu_path, 2, names + [f"wire[{i}].tension" for i in range(1, 5)])
    md = read_model_description(c3)
    assert md.fmiVersion == "3.0"
    assert [int(d.start) for v in md.modelVariables if v.name == "wire.tension" for d in v.dimensions] == [4]
    r3 = fmpy.simulate_fmu(c3, output=names + ["wire.tension"])
    r2 = fmpy.simulate_fmu(c2, output=names + ["wire[1].tension"])
    ref = fmpy.simulate_fmu(fmu_path, output=names + ["wire[1].tension"])
    assert len(r3) == len(r2) == len(ref) == STEPS + 1
    assert r3["wire.tension"].shape == (STEPS + 1, 4)
    pairs = [(n, r3[n]) for n in names] + [("wire[1].tension", r3["wire.tension"][:, 0])]
    for n, a in pairs:
        b = r2[n]
        if a.dtype.kind == "f":
            assert np.array_equal(a.view(np.uint64), np.ascontiguousarray(b).view(np.uint64)), n
            c = np.asarray(ref[n], dtype=float)
            assert np.max(np.abs(a - c)) <= RTOL * max(np.max(np.abs(c)), 1.0), n
        else:
            assert np.array_equal(a, b) and np.array_equal(a, ref[n]), n
    assert 1.8e4 < r3["tensions.peak"][-1] < 2.3e4
