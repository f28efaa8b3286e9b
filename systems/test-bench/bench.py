"""The test bench as data: CableCut, WinchDrive and PlatformVibration, their connections and
parameters, written once here and turned into every master's format:

    OspSystemStructure.xml   libcosim (libcosimpy CosimExecution.from_osp_config_file)
    SystemStructure.ssd      the SSD of TestBench.ssp (Ecos, FMPy's simulate_ssp)
    container.json           fmu-manipulation-toolbox's fmucontainer -> TestBench.fmu

    python3 systems/test-bench/bench.py generate        rewrite the three committed files
    python3 systems/test-bench/bench.py check           fail if they differ from this file
    python3 systems/test-bench/bench.py build [--fmus DIR] [--out DIR]
                                                        assemble target/test-bench/: the
                                                        FMUs, the OSP file, TestBench.ssp,
                                                        TestBench.fmu (the container)

run.py (the FMPy master) and masters.py (the other masters) import the same lists.

The chain, one communication step h (every master steps all three FMUs from the outputs
of the last communication point: Jacobi):

    CableCut --wire[i].motorTorque, wire[i].spoolSpeed--> WinchDrive
    WinchDrive --drive[i].torque--> CableCut (wire[i].driveTorque, drive.feedback = true)
    CableCut --stiffness.*, wrench.unbalanced.*, platform.x/y, tool.x/y--> PlatformVibration
    (PlatformVibration --deviation.depth--> CableCut's cut.depthDeviation: only with
     run.py --depth-loop and steps of 0.25 ms or less, see DEPTH_LOOP)

No output of any of the three depends directly on an input that closes a loop (the
ModelStructure of each says so), so there is no algebraic loop: each loop carries a delay of
one communication step, which docs/test-bench.md quantifies.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]

WIRES = 4
START = 0.0
STOP = 10.0
STEP = 1e-3  # s: the bench's communication step

CABLECUT = "CableCut"
DRIVE = "WinchDrive"
VIBRATION = "PlatformVibration"
FMUS = [CABLECUT, DRIVE, VIBRATION]

# (from FMU, output) -> (to FMU, input)
CONNECTIONS: list[tuple[str, str, str, str]] = []
for _i in range(1, WIRES + 1):
    CONNECTIONS += [
        (CABLECUT, f"wire[{_i}].motorTorque", DRIVE, f"drive[{_i}].torqueDemand"),
        (CABLECUT, f"wire[{_i}].spoolSpeed", DRIVE, f"drive[{_i}].speed"),
        (DRIVE, f"drive[{_i}].torque", CABLECUT, f"wire[{_i}].driveTorque"),
    ]
for _k in ("xx", "xy", "xphi", "yy", "yphi", "phiphi"):
    CONNECTIONS.append((CABLECUT, f"stiffness.{_k}", VIBRATION, f"stiffness.{_k}"))
for _c in ("Fx", "Fy", "Mz"):
    CONNECTIONS.append((CABLECUT, f"wrench.unbalanced.{_c}", VIBRATION, f"excitation.{_c}"))
for _v in ("platform.x", "platform.y", "tool.x", "tool.y"):
    CONNECTIONS.append((CABLECUT, _v, VIBRATION, _v))
# The depth loop: the vibration's depth deviation changes the chip CableCut cuts. Not part
# of the bench files: closed through a communication step's delay it is stable only for
# steps up to about 0.25 ms (docs/test-bench.md, "The depth loop"); run.py --depth-loop
# closes it.
DEPTH_LOOP = (VIBRATION, "deviation.depth", CABLECUT, "cut.depthDeviation")

# Parameters the bench sets (FMU, variable, type, value).
PARAMETERS: list[tuple[str, str, str, object]] = [
    (CABLECUT, "drive.feedback", "Boolean", True),
]

# The name of the SSD's parameter set: Ecos applies the set named at init (ecospy
# EcosSimulation.init(parameter_set=...)), FMPy's simulate_ssp the set it is given.
PARAMETER_SET = "initialValues"

# Outputs the masters record beyond the connected ones (for the figures and the answers).
OBSERVED: dict[str, list[str]] = {
    CABLECUT: ["cut.force", "cut.depthError"]
    + [f"wire[{i}].tension" for i in range(1, WIRES + 1)],
    DRIVE: [f"drive[{i}].{q}" for i in range(1, WIRES + 1) for q in ("current", "voltage", "power", "energy")],
    VIBRATION: ["deviation.depth", "deviation.x", "deviation.y", "deviation.phi", "deviation.normal"],
}
OBSERVED_BOOLEAN: dict[str, list[str]] = {
    CABLECUT: ["cut.active"],
    DRIVE: [f"drive[{i}].saturated" for i in range(1, WIRES + 1)],
}


def connections(depth_loop: bool = False) -> list[tuple[str, str, str, str]]:
    return CONNECTIONS + [DEPTH_LOOP] if depth_loop else list(CONNECTIONS)


def outputs_of(fmu: str) -> list[str]:
    """Every output of `fmu` a master reads: the connected ones, then the observed ones."""
    seen: list[str] = []
    for a, o, _, _ in CONNECTIONS:
        if a == fmu and o not in seen:
            seen.append(o)
    for o in OBSERVED.get(fmu, []) + OBSERVED_BOOLEAN.get(fmu, []):
        if o not in seen:
            seen.append(o)
    return seen


def inputs_of(fmu: str) -> list[str]:
    return [i for _, _, b, i in CONNECTIONS if b == fmu]


def is_boolean(fmu: str, name: str) -> bool:
    return name in OBSERVED_BOOLEAN.get(fmu, [])


# ---------------------------------------------------------------------------------------
# Writers
# ---------------------------------------------------------------------------------------

HEADER = "generated by systems/test-bench/bench.py generate; edit bench.py, not this file"


def _fmt(v: float) -> str:
    return repr(float(v))


def _literal(ty: str, value) -> str:
    """A parameter's value as the OSP, SSV and container files write it."""
    return str(value).lower() if ty == "Boolean" else _fmt(value) if ty == "Real" else str(value)


def osp_system_structure() -> str:
    out = ['<?xml version="1.0" encoding="UTF-8"?>', f"<!-- {HEADER} -->"]
    out.append('<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">')
    out.append(f"    <StartTime>{_fmt(START)}</StartTime>")
    out.append(f"    <BaseStepSize>{_fmt(STEP)}</BaseStepSize>")
    out.append("    <Algorithm>fixedStep</Algorithm>")
    out.append("    <Simulators>")
    for f in FMUS:
        params = [p for p in PARAMETERS if p[0] == f]
        if not params:
            out.append(f'        <Simulator name="{f}" source="{f}.fmu" stepSize="{_fmt(STEP)}"/>')
            continue
        out.append(f'        <Simulator name="{f}" source="{f}.fmu" stepSize="{_fmt(STEP)}">')
        out.append("            <InitialValues>")
        for _, name, ty, value in params:
            out.append(
                f"                <InitialValue variable={quoteattr(name)}><{ty} value=\"{_literal(ty, value)}\"/></InitialValue>"
            )
        out.append("            </InitialValues>")
        out.append("        </Simulator>")
    out.append("    </Simulators>")
    out.append("    <Connections>")
    for a, o, b, i in CONNECTIONS:
        out.append("        <VariableConnection>")
        out.append(f"            <Variable simulator=\"{a}\" name={quoteattr(o)}/>")
        out.append(f"            <Variable simulator=\"{b}\" name={quoteattr(i)}/>")
        out.append("        </VariableConnection>")
    out.append("    </Connections>")
    out.append("</OspSystemStructure>")
    return "\n".join(out) + "\n"


def system_structure_ssd() -> str:
    out = ['<?xml version="1.0" encoding="UTF-8"?>', f"<!-- {HEADER} -->"]
    out.append(
        '<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"'
        ' xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"'
        ' xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"'
        ' version="1.0" name="TestBench">'
    )
    out.append('  <ssd:System name="TestBench" description="CableCut with its winch drives and platform vibration">')
    out.append("    <ssd:Elements>")
    for f in FMUS:
        out.append(f'      <ssd:Component name="{f}" type="application/x-fmu-sharedlibrary" source="resources/{f}.fmu">')
        out.append("        <ssd:Connectors>")
        for name in inputs_of(f):
            out.append(f"          <ssd:Connector name={quoteattr(name)} kind=\"input\"><ssc:Real/></ssd:Connector>")
        for name in outputs_of(f):
            ty = "ssc:Boolean" if is_boolean(f, name) else "ssc:Real"
            out.append(f"          <ssd:Connector name={quoteattr(name)} kind=\"output\"><{ty}/></ssd:Connector>")
        out.append("        </ssd:Connectors>")
        params = [p for p in PARAMETERS if p[0] == f]
        if params:
            out.append("        <ssd:ParameterBindings>")
            out.append("          <ssd:ParameterBinding>")
            out.append("            <ssd:ParameterValues>")
            out.append(f'              <ssv:ParameterSet version="1.0" name="{PARAMETER_SET}">')
            out.append("                <ssv:Parameters>")
            for _, name, ty, value in params:
                out.append(
                    f"                  <ssv:Parameter name={quoteattr(name)}><ssv:{ty} value=\"{_literal(ty, value)}\"/></ssv:Parameter>"
                )
            out.append("                </ssv:Parameters>")
            out.append("              </ssv:ParameterSet>")
            out.append("            </ssd:ParameterValues>")
            out.append("          </ssd:ParameterBinding>")
            out.append("        </ssd:ParameterBindings>")
        out.append("      </ssd:Component>")
    out.append("    </ssd:Elements>")
    out.append("    <ssd:Connections>")
    for a, o, b, i in CONNECTIONS:
        out.append(
            f"      <ssd:Connection startElement=\"{a}\" startConnector={quoteattr(o)}"
            f" endElement=\"{b}\" endConnector={quoteattr(i)}/>"
        )
    out.append("    </ssd:Connections>")
    out.append("  </ssd:System>")
    out.append(f'  <ssd:DefaultExperiment startTime="{_fmt(START)}" stopTime="{_fmt(STOP)}"/>')
    out.append("</ssd:SystemStructureDescription>")
    return "\n".join(out) + "\n"


def container_json() -> str:
    """fmucontainer's JSON: the three FMUs, explicit links, the parameters as start values,
    and the observed outputs exposed as the container's outputs (named FMU.variable)."""
    data = {
        "name": "TestBench.fmu",
        "step_size": STEP,
        "mt": False,
        "sequential": False,
        "auto_link": False,
        "auto_input": False,
        "auto_output": False,
        "auto_parameter": False,
        "fmu": [f"{f}.fmu" for f in FMUS],
        "link": [[f"{a}.fmu", o, f"{b}.fmu", i] for a, o, b, i in CONNECTIONS],
        "start": [[f"{f}.fmu", name, _literal(ty, value)] for f, name, ty, value in PARAMETERS],
        "output": [[f"{f}.fmu", name, f"{f}.{name}"] for f in FMUS for name in outputs_of(f)],
    }
    return json.dumps(data, indent=2) + "\n"


GENERATED = {
    "OspSystemStructure.xml": osp_system_structure,
    "SystemStructure.ssd": system_structure_ssd,
    "container.json": container_json,
}


def generate() -> None:
    for name, make in GENERATED.items():
        (HERE / name).write_text(make())
        print(f"wrote systems/test-bench/{name}")


def check() -> int:
    stale = [name for name, make in GENERATED.items() if not (HERE / name).exists() or (HERE / name).read_text() != make()]
    for name in stale:
        print(f"error: systems/test-bench/{name} is out of date with bench.py; run `python3 systems/test-bench/bench.py generate`", file=sys.stderr)
    return 1 if stale else 0


def default_fmu_dir() -> Path:
    import os

    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    return target / "fmu"


def default_out_dir() -> Path:
    return default_fmu_dir().parent / "test-bench"


def build(fmus: Path, out: Path, container: bool = True) -> None:
    """Copies the FMUs and the OSP file into `out`, zips TestBench.ssp, builds TestBench.fmu."""
    out.mkdir(parents=True, exist_ok=True)
    for f in FMUS:
        src = fmus / f"{f}.fmu"
        if not src.exists():
            sys.exit(f"error: {src} is missing; run `cargo run --release -p fmu` first")
        shutil.copyfile(src, out / f"{f}.fmu")
    shutil.copyfile(HERE / "OspSystemStructure.xml", out / "OspSystemStructure.xml")
    with zipfile.ZipFile(out / "TestBench.ssp", "w", zipfile.ZIP_DEFLATED) as z:
        z.write(HERE / "SystemStructure.ssd", "SystemStructure.ssd")
        for f in FMUS:
            z.write(out / f"{f}.fmu", f"resources/{f}.fmu")
    print(f"wrote {out / 'TestBench.ssp'}")
    if container:
        shutil.copyfile(HERE / "container.json", out / "container.json")
        exe = Path(sys.executable).parent / "fmucontainer"
        cmd = [str(exe) if exe.exists() else "fmucontainer", "-container", "container.json", "-fmu-directory", str(out)]
        r = subprocess.run(cmd, cwd=out, capture_output=True, text=True)
        if r.returncode != 0 or not (out / "TestBench.fmu").exists():
            sys.exit(f"error: fmucontainer failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
        print(f"wrote {out / 'TestBench.fmu'}")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    sub.add_parser("generate")
    sub.add_parser("check")
    b = sub.add_parser("build")
    b.add_argument("--fmus", type=Path, default=None, help="where the FMUs are (default target/fmu)")
    b.add_argument("--out", type=Path, default=None, help="where to assemble the bench (default target/test-bench)")
    b.add_argument("--no-container", action="store_true")
    a = p.parse_args()
    if a.cmd == "generate":
        generate()
        return 0
    if a.cmd == "check":
        return check()
    build(a.fmus or default_fmu_dir(), a.out or default_out_dir(), container=not a.no_container)
    return 0


if __name__ == "__main__":
    sys.exit(main())
