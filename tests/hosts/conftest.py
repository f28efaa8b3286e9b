"""Host tests of target/fmu/CableCut.fmu with third-party FMI tools: FMPy (validate,
simulate), fmu-manipulation-toolbox (fmutool -check) and libcosimpy (libcosim).

The FMU is found through the environment variable CABLECUT_FMU, else at
<repo>/target/fmu/CableCut.fmu (`cargo run --release -p fmu` writes it). Nothing is
skipped: without the FMU, or without tests/reference/paper.csv, every test fails.

tests/reference/paper.csv is the committed output of the Rust CLI, independent of the
FMU: `cargo run --release -- simulate --out DIR` then DIR/timeseries.csv (the paper's
Section 3, Δt = 0.01 s). Columns: time_s, tip_x_m, tip_y_m, platform_*, length_i_m,
length_rate_i_m_per_s, tension_i_n, torque_i_nm, spool_angle_i_rad, spool_speed_i_rad_per_s,
cut_active, cut_force_n, thrust_force_n, cut_power_w, feasible, margin_n, binding_wire,
violation_n.
"""

from __future__ import annotations

import os
import zipfile
from pathlib import Path

import numpy as np
import pytest

import hostlib

REPO = Path(__file__).resolve().parents[2]
DEFAULT_FMU = REPO / "target" / "fmu" / "CableCut.fmu"
REFERENCE = REPO / "tests" / "reference" / "paper.csv"


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO


@pytest.fixture(scope="session")
def fmu_path() -> str:
    """The FMU under test; fails (never skips) when it is missing or not an FMU."""
    env = os.environ.get("CABLECUT_FMU")
    path = Path(env) if env else DEFAULT_FMU
    if not path.is_file():
        pytest.fail(
            f"FMU not found at {path} ({'from CABLECUT_FMU' if env else 'default path'}); "
            "build it with `cargo run --release -p fmu` or set CABLECUT_FMU",
            pytrace=False,
        )
    return checked_package(path, "CableCut", REPO / "modelDescription" / "modelDescription.xml")


def checked_package(path: Path, identifier: str, committed: Path) -> str:
    """`path` as a string, once it holds the XML and the linux64 library and its XML is the
    committed one (packaged from this tree)."""
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        for needed in ("modelDescription.xml", f"binaries/linux64/{identifier}.so"):
            assert needed in names, f"{path} lacks {needed}"
        packaged = z.read("modelDescription.xml")
    assert packaged == committed.read_bytes(), (
        f"{path} is stale: its modelDescription.xml differs from {committed}; rebuild the FMU"
    )
    return str(path)


@pytest.fixture(scope="session")
def reference() -> np.ndarray:
    """The Rust CLI's Section 3 time series (tests/reference/paper.csv)."""
    if not REFERENCE.is_file():
        pytest.fail(f"reference {REFERENCE} is missing (see the docstring of {__file__})", pytrace=False)
    ref = np.genfromtxt(REFERENCE, delimiter=",", names=True)
    missing = (set(hostlib.COLUMNS) | {"time_s"}) - set(ref.dtype.names)
    assert not missing, f"{REFERENCE} lacks columns {sorted(missing)}"
    assert len(ref) == 1001 and ref["time_s"][-1] == 10.0, "reference is not 0..10 s at 0.01 s"
    return ref


@pytest.fixture(scope="session")
def reference_peak(reference) -> float:
    return float(max(np.max(reference[c]) for c in hostlib.REF_TENSIONS))


@pytest.fixture(scope="session")
def paper_run(fmu_path):
    """FMPy, no inputs, path.source = 0 (built-in path), output_interval 0.01 s, every
    output of the reference plus the peak variables."""
    import fmpy

    outputs = [v for v, _ in hostlib.COLUMNS.values()] + ["tensions.peak", "tensions.peakWire", "tensions.peakTime"]
    return fmpy.simulate_fmu(fmu_path, stop_time=hostlib.STOP_TIME, output_interval=hostlib.STEP, output=outputs)


# ---------------------------------------------------------------------------------------
# The partner FMUs of the test bench (issue 11): WinchDrive.fmu and PlatformVibration.fmu,
# written by the same `cargo run --release -p fmu` next to CableCut.fmu.
# ---------------------------------------------------------------------------------------
PARTNERS = {
    "WinchDrive": REPO / "models" / "winch-drive" / "modelDescription" / "modelDescription.xml",
    "PlatformVibration": REPO / "models" / "platform-vibration" / "modelDescription" / "modelDescription.xml",
}


def fmu_dir() -> Path:
    env = os.environ.get("CABLECUT_FMU")
    return Path(env).parent if env else DEFAULT_FMU.parent


def packaged_fmu(identifier: str, committed: Path) -> str:
    """target/fmu/<identifier>.fmu, checked to be packaged from this tree; fails when missing."""
    path = fmu_dir() / f"{identifier}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} not found; build it with `cargo run --release -p fmu`", pytrace=False)
    return checked_package(path, identifier, committed)


@pytest.fixture(scope="session", params=sorted(PARTNERS))
def partner_fmu(request) -> str:
    """Each partner FMU in turn."""
    return packaged_fmu(request.param, PARTNERS[request.param])


@pytest.fixture(scope="session")
def winch_drive_fmu() -> str:
    return packaged_fmu("WinchDrive", PARTNERS["WinchDrive"])


@pytest.fixture(scope="session")
def platform_vibration_fmu() -> str:
    return packaged_fmu("PlatformVibration", PARTNERS["PlatformVibration"])
