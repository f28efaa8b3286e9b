"""target/fmu/fmi3/{CableCut,WinchDrive,PlatformVibration}.fmu, the FMI 3.0 Co-Simulation
builds of the same models, under FMPy: they validate, and FMPy's default-experiment run (for
CableCut the paper's Section 3; the partners with start values on their inputs) reproduces the
FMI 2.0 FMU's run bit for bit for every output, each FMI 2.0 scalar against its FMI 3.0
scalar or array element; arrays come back with shape (4,)."""

import re
import zipfile

import fmpy
import fmpy.validation
import numpy as np
import pytest
from fmpy.model_description import read_model_description

from conftest import PARTNERS, REPO, fmu_dir, packaged_fmu

FMI3_XML = REPO / "modelDescription" / "fmi3" / "modelDescription.xml"
ELEMENT = re.compile(r"^(?P<name>[A-Za-z_]\w*)\[(?P<i>\d+)\]\.(?P<field>.+)$")


def fmi3_package(identifier: str, committed) -> str:
    """target/fmu/fmi3/<identifier>.fmu, checked to hold the committed FMI 3.0 XML."""
    path = fmu_dir() / "fmi3" / f"{identifier}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} not found; build it with `cargo run --release -p fmu`", pytrace=False)
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        for needed in ("modelDescription.xml", f"binaries/x86_64-linux/{identifier}.so", "documentation/index.html"):
            assert needed in names, f"{path} lacks {needed}"
        assert z.read("modelDescription.xml") == committed.read_bytes(), f"{path} is stale; rebuild it"
    return str(path)


def partner_fmi3_xml(identifier: str):
    return PARTNERS[identifier].parent / "fmi3" / "modelDescription.xml"


@pytest.fixture(scope="session")
def fmi3_fmu() -> str:
    return fmi3_package("CableCut", FMI3_XML)


# Each partner's inputs as start values: FMI 2.0 scalars, and the FMI 3.0 names (arrays by
# element list) the same values, so that the run is not the trivial one from zero.
DEMAND, SPEED = [800.0, 1078.6, -500.0, 250.0], [0.0, 4.1, -2.0, 1.0]
PARTNER_STARTS = {
    "WinchDrive": (
        {**{f"drive[{i + 1}].torqueDemand": x for i, x in enumerate(DEMAND)},
         **{f"drive[{i + 1}].speed": x for i, x in enumerate(SPEED)}, "drive.startSettled": False},
        {"drive.torqueDemand": DEMAND, "drive.speed": SPEED, "drive.startSettled": False},
    ),
    "PlatformVibration": (
        {"excitation.Fx": 100.0, "excitation.Fy": -200.0, "excitation.Mz": 5.0},
        {"excitation.Fx": 100.0, "excitation.Fy": -200.0, "excitation.Mz": 5.0},
    ),
}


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


def assert_runs_equal_bit_for_bit(fmu2, fmu3, starts2=None, starts3=None):
    """FMPy's default-experiment run of `fmu3` equals `fmu2`'s bit for bit, every output;
    returns the number of FMI 2.0 outputs compared."""
    md2 = read_model_description(fmu2)
    md3 = read_model_description(fmu3)
    # FMPy records no String variables (wire.recommended): every other output.
    outputs2 = [v.name for v in md2.modelVariables if v.causality == "output" and v.type != "String"]
    outputs3 = [v.name for v in md3.modelVariables if v.causality == "output" and v.type != "String"]
    pairs = fmi2_to_fmi3(outputs2, set(outputs3))
    r2 = fmpy.simulate_fmu(fmu2, output=outputs2, start_values=starts2 or {})
    r3 = fmpy.simulate_fmu(fmu3, output=outputs3, start_values=starts3 or {})
    assert len(r2) == len(r3) and len(r2) > 100
    assert np.array_equal(r2["time"], r3["time"])
    for v in md3.modelVariables:
        if v.causality == "output" and v.dimensions:
            assert r3[v.name].shape == (len(r3), int(v.dimensions[0].start)), v.name
    for name2, (name3, k) in pairs.items():
        a, b = r2[name2], r3[name3] if k is None else r3[name3][:, k]
        if a.dtype.kind == "f":
            assert np.array_equal(a.view(np.uint64), np.ascontiguousarray(b).view(np.uint64)), name2
        else:
            assert np.array_equal(a, b), name2
    assert len(pairs) == len(outputs2)
    return r3, len(pairs)


def test_default_experiment_equals_the_fmi2_run_bit_for_bit(fmu_path, fmi3_fmu):
    r3, n = assert_runs_equal_bit_for_bit(fmu_path, fmi3_fmu)
    for name in ("wire.tension", "wire.motorTorque", "wire.spoolAngle"):
        assert r3[name].shape[1:] == (4,), name
    assert n > 50


@pytest.mark.parametrize("identifier", sorted(PARTNERS))
def test_partner_fmi3_validates_and_equals_its_fmi2_run_bit_for_bit(identifier):
    fmu3 = fmi3_package(identifier, partner_fmi3_xml(identifier))
    fmu2 = packaged_fmu(identifier, PARTNERS[identifier])
    problems = fmpy.validation.validate_fmu(fmu3)
    assert problems == [], problems
    md = read_model_description(fmu3, validate=True)
    assert md.fmiVersion == "3.0" and md.coSimulation.modelIdentifier == identifier
    starts2, starts3 = PARTNER_STARTS[identifier]
    r3, n = assert_runs_equal_bit_for_bit(fmu2, fmu3, starts2, starts3)
    if identifier == "WinchDrive":
        assert n == 36 and r3["drive.torque"].shape[1:] == (4,)
        # From de-energized drives the current loops reach the demands well within the run.
        assert np.allclose(r3["drive.torque"][-1], DEMAND, rtol=1e-3)
    else:
        assert n == 10 and abs(r3["deviation.x"][-1]) > 0
