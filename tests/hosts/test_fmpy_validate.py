"""FMPy's validation: the CLI and the library both find no problems."""

import shutil
import subprocess
import sys
from pathlib import Path

import fmpy
from fmpy.validation import validate_fmu


def console_script(name: str) -> str:
    """The console script `name` of the Python running the tests (its venv's bin/)."""
    here = Path(sys.executable).parent / name
    found = str(here) if here.is_file() else shutil.which(name)
    assert found, f"console script {name!r} not found next to {sys.executable} or on PATH"
    return found


def test_fmpy_version():
    assert fmpy.__version__ == "0.3.32", "tests/hosts/requirements.txt pins fmpy 0.3.32"


def test_fmpy_validate_cli(fmu_path):
    run = subprocess.run([console_script("fmpy"), "validate", fmu_path], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, f"fmpy validate exited {run.returncode}:\n{run.stdout}\n{run.stderr}"
    assert run.stdout.strip() == "No problems found.", run.stdout + run.stderr


def test_fmpy_validate_library(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_model_description(fmu_path):
    md = fmpy.read_model_description(fmu_path, validate=True)
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None and md.coSimulation.modelIdentifier == "CableCut"
    assert md.modelExchange is None
    names = {v.name: v for v in md.modelVariables}
    for name in ["path.source", "tensions.stopOnInfeasible", "tension.max", "tensions.peak", "tensions.feasible",
                 "cut.active", "toolPath.x", "toolPath.alpha", *[f"wire[{i}].tension" for i in range(1, 5)],
                 *[f"wire[{i}].motorTorque" for i in range(1, 5)]]:
        assert name in names, f"{name} missing from modelDescription.xml"
    assert names["path.source"].type == "Integer" and names["path.source"].causality == "parameter"
    assert names["toolPath.x"].causality == "input"
    assert names["wire[2].tension"].causality == "output"
    assert md.defaultExperiment.stopTime == "10" and md.defaultExperiment.stepSize == "0.01"
