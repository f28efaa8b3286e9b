"""The partner FMUs of the test bench, WinchDrive.fmu and PlatformVibration.fmu, in the third-
party hosts CableCut.fmu passes: FMPy's validation (CLI and library), fmu-manipulation-
toolbox's checker, FMPy and libcosim simulating each alone, with values checked against
closed forms (a drive holding a torque; a platform settling under a constant wrench)."""

import subprocess

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from test_fmpy_validate import console_script
from test_fmutool import test_fmutool_check as fmutool_check


def test_fmpy_validate_cli(partner_fmu):
    run = subprocess.run([console_script("fmpy"), "validate", partner_fmu], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, f"fmpy validate exited {run.returncode}:\n{run.stdout}\n{run.stderr}"
    assert run.stdout.strip() == "No problems found.", run.stdout + run.stderr


def test_fmpy_validate_library(partner_fmu):
    assert validate_fmu(partner_fmu) == []


def test_fmutool_check(partner_fmu):
    fmutool_check(partner_fmu)


# Ratios without a physical unit, declared without one as CableCut's cut.friction and
# wire.safetyFactor are.
DIMENSIONLESS = {"gear.ratio", "platform.dampingRatio"}


def test_units_everywhere(partner_fmu):
    """Every Real variable but the dimensionless ratios declares a unit, and every unit is
    defined (FMI-CHECKLIST: units)."""
    md = fmpy.read_model_description(partner_fmu, validate=True)
    defined = {u.name for u in md.unitDefinitions}
    for v in md.modelVariables:
        if v.type == "Real" and v.name not in DIMENSIONLESS:
            assert v.unit or v.declaredType is not None, f"{v.name} has no unit"
            if v.unit:
                assert v.unit in defined, f"{v.name}: unit {v.unit} not in UnitDefinitions"
    assert md.defaultExperiment is not None and md.coSimulation.modelIdentifier in partner_fmu


def _start(md, name) -> float:
    return float(next(v for v in md.modelVariables if v.name == name).start)


def test_winch_drive_holds_a_torque(winch_drive_fmu):
    """A constant demand at standstill: the PI loop's integral removes the error, so the
    delivered torque equals the demand and the voltage is R i (no back-EMF at ω = 0)."""
    md = fmpy.read_model_description(winch_drive_fmu)
    kt, r, n = (_start(md, k) for k in ("motor.torqueConstant", "motor.resistance", "gear.ratio"))
    demand = 500.0  # N·m at the spool
    res = fmpy.simulate_fmu(
        winch_drive_fmu, stop_time=0.2, step_size=1e-3, output_interval=1e-3,
        start_values={"drive[2].torqueDemand": demand, "drive[2].speed": 0.0},
        output=["drive[2].torque", "drive[2].current", "drive[2].voltage", "drive[1].torque", "drive[2].saturated"],
    )
    i = demand / (n * kt)
    assert res["drive[2].torque"][-1] == pytest.approx(demand, rel=1e-9)
    assert res["drive[2].current"][-1] == pytest.approx(i, rel=1e-9)
    assert res["drive[2].voltage"][-1] == pytest.approx(r * i, rel=1e-6)
    assert res["drive[1].torque"][-1] == 0.0
    assert not res["drive[2].saturated"][-1]


def test_platform_vibration_settles_to_static_deflection(platform_vibration_fmu):
    """Constant K (the start values) and a constant wrench: δq → K⁻¹ w (numpy's solve)."""
    md = fmpy.read_model_description(platform_vibration_fmu)
    s = {k: _start(md, f"stiffness.{k}") for k in ("xx", "xy", "xphi", "yy", "yphi", "phiphi")}
    k = np.array([[s["xx"], s["xy"], s["xphi"]], [s["xy"], s["yy"], s["yphi"]], [s["xphi"], s["yphi"], s["phiphi"]]])
    w = np.array([300.0, -200.0, 15.0])
    res = fmpy.simulate_fmu(
        platform_vibration_fmu, stop_time=20.0, step_size=1e-3, output_interval=1e-2,
        start_values={"excitation.Fx": w[0], "excitation.Fy": w[1], "excitation.Mz": w[2]},
        output=["deviation.x", "deviation.y", "deviation.phi"],
    )
    got = np.array([res["deviation.x"][-1], res["deviation.y"][-1], res["deviation.phi"][-1]])
    want = np.linalg.solve(k, w)
    assert np.allclose(got, want, rtol=1e-9, atol=1e-9 * np.max(np.abs(want))), (got, want)


def test_libcosim_runs_each_partner(partner_fmu):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave

    ex = CosimExecution.from_step_size(step_size=1_000_000)
    ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=partner_fmu, instance_name="partner"))
    assert ex.simulate_until(target_time=1_000_000_000)
    assert ex.status().current_time == 1_000_000_000
