"""target/fmu/fmi3/CableCut.fmu, the FMI 3.0 Co-Simulation build of the same model, under
FMPy: it validates, and FMPy's default-experiment run (the paper's Section 3) reproduces the
FMI 2.0 FMU's run bit for bit for every output, each FMI 2.0 scalar against its FMI 3.0
scalar or array element; arrays come back with shape (4,)."""

import re
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy.model_description import read_model_description

from conftest import REPO, fmu_dir

FMI3_XML = REPO / "modelDescription" / "fmi3" / "modelDescription.xml"
ELEMENT = re.compile(r"^(?P<name>[A-Za-z_]\w*)\[(?P<i>\d+)\]\.(?P<field>.+)$")


@pytest.fixture(scope="session")
def fmi3_fmu() -> str:
    path = fmu_dir() / "fmi3" / "CableCut.fmu"
    if not path.is_file():
        pytest.fail(f"{path} not found; build it with `cargo run --release -p fmu`", pytrace=False)
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        for needed in ("modelDescription.xml", "binaries/x86_64-linux/CableCut.so", "documentation/index.html"):
            assert needed in names, f"{path} lacks {needed}"
        assert z.read("modelDescription.xml") == FMI3_XML.read_bytes(), f"{path} is stale; rebuild it"
    return str(path)


def test_fmpy_validates_the_fmi3_fmu(fmi3_fmu):
    problems = fmpy.validation.validate_fmu(fmi3_fmu)
    assert problems == [], problems
    md = read_model_description(fmi3_fmu, validate=True)
    assert md.fmiVersion == "3.0" and md.coSimulation.modelIdentifier == "CableCut"
    dims = {v.name: [d.start for d in v.dimensions] for v in md.modelVariables if v.dimensions}
    for name in ("wire.tension", "wire.motorTorque", "wire.driveTorque", "spool.radius", "anchor.x"):
        assert [int(d) for d in dims[name]] == [4], (name, dims.get(name))


def fmi2_to_fmi3(fmi2_names, fmi3_names):
    """Each FMI 2.0 output name -> (FMI 3.0 name, element index or None)."""
    out = {}
    for n in fmi2_names:
        m = ELEMENT.match(n)
        if n in fmi3_names:
            out[n] = (n, None)
        elif m and f"{m['name']}.{m['field']}" in fmi3_names:
            out[n] = (f"{m['name']}.{m['field']}", int(m["i"]) - 1)
        else:
            raise AssertionError(f"{n} has no FMI 3.0 counterpart")
    return out


def test_default_experiment_equals_the_fmi2_run_bit_for_bit(fmu_path, fmi3_fmu):
    md2 = read_model_description(fmu_path)
    md3 = read_model_description(fmi3_fmu)
    # FMPy records no String variables (wire.recommended): every other output.
    outputs2 = [v.name for v in md2.modelVariables if v.causality == "output" and v.type != "String"]
    outputs3 = [v.name for v in md3.modelVariables if v.causality == "output" and v.type != "String"]
    pairs = fmi2_to_fmi3(outputs2, set(outputs3))
    r2 = fmpy.simulate_fmu(fmu_path, output=outputs2)
    r3 = fmpy.simulate_fmu(fmi3_fmu, output=outputs3)
    assert len(r2) == len(r3) and len(r2) > 100
    assert np.array_equal(r2["time"], r3["time"])
    for v in md3.modelVariables:
        if v.causality == "output" and v.dimensions:
            assert r3[v.name].shape == (len(r3), int(v.dimensions[0].start)), v.name
    for name in ("wire.tension", "wire.motorTorque", "wire.spoolAngle"):
        assert r3[name].shape[1:] == (4,), name
    for name2, (name3, k) in pairs.items():
        a, b = r2[name2], r3[name3] if k is None else r3[name3][:, k]
        if a.dtype.kind == "f":
            assert np.array_equal(a.view(np.uint64), np.ascontiguousarray(b).view(np.uint64)), name2
        else:
            assert np.array_equal(a, b), name2
    assert len(pairs) == len(outputs2)
