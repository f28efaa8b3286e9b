"""The test bench's own master, on FMPy: CableCut, WinchDrive and PlatformVibration stepped
together (bench.py holds the connections), a CSV of every connected and observed output,
the figures, and the answers of docs/test-bench.md.

    python3 systems/test-bench/run.py [--out DIR] [--step H] [--stop T] [--depth-loop]
                                      [--set FMU.variable=VALUE ...]
                                      [--sweep FMU.variable=V1,V2,...] [--convergence]
                                      [--no-plots]

Algorithm (the one libcosim, Ecos and the container use, so that they can agree):
initialization propagates CableCut's outputs to the partners' inputs and theirs back while
all three are in Initialization Mode; then at every communication point t_n = t0 + n h each
FMU steps from t_n to t_n+1 with the inputs it was given at t_n (Jacobi), all outputs are
read, and every connection is applied. Times are t0 + n h, never accumulated.

Writes DIR/test-bench.csv (time_s, then FMU.variable columns), DIR/summary.json (the
answers), DIR/*.svg (the figures); with --sweep, DIR/sweep.csv, DIR/sweep.json and
DIR/sweep.svg. DIR defaults to target/test-bench.
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench  # noqa: E402

from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402


class Unit:
    """One FMU instance with its variables by name."""

    def __init__(self, name: str, path: Path, workdir: Path):
        self.name = name
        self.md = read_model_description(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.dir = extract(str(path), unzipdir=str(workdir / name))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )

    def vr(self, name: str) -> int:
        try:
            return self.vars[name].valueReference
        except KeyError:
            raise SystemExit(f"error: {self.name} has no variable {name!r}") from None

    def set(self, name: str, value) -> None:
        v = self.vars.get(name)
        if v is None:
            raise SystemExit(f"error: {self.name} has no variable {name!r}")
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            if isinstance(value, str):
                value = value.lower() in ("1", "true", "yes", "on")
            self.fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            self.fmu.setString([v.valueReference], [str(value).encode()])


def parse_assignment(text: str) -> tuple[str, str, str]:
    """FMU.variable=VALUE -> (FMU, variable, VALUE)."""
    lhs, sep, value = text.partition("=")
    fmu, dot, var = lhs.partition(".")
    if not sep or not dot or fmu not in bench.FMUS:
        raise SystemExit(f"error: expected FMU.variable=VALUE with FMU one of {bench.FMUS}, got {text!r}")
    return fmu, var, value


def simulate(
    fmu_dir: Path,
    step: float = bench.STEP,
    stop: float = bench.STOP,
    overrides: list[tuple[str, str, object]] = (),
    depth_loop: bool = False,
) -> np.ndarray:
    """Runs the bench; a structured array: time_s, then FMU.variable for every output read."""
    links = bench.connections(depth_loop)
    with tempfile.TemporaryDirectory(prefix="test-bench-") as tmp:
        units = {f: Unit(f, fmu_dir / f"{f}.fmu", Path(tmp)) for f in bench.FMUS}
        reals = {f: [o for o in bench.outputs_of(f) if not bench.is_boolean(f, o)] for f in bench.FMUS}
        bools = {f: [o for o in bench.outputs_of(f) if bench.is_boolean(f, o)] for f in bench.FMUS}
        rvr = {f: [units[f].vr(o) for o in reals[f]] for f in bench.FMUS}
        bvr = {f: [units[f].vr(o) for o in bools[f]] for f in bench.FMUS}
        # For each input: where its value comes from, as (source FMU, index in its reals).
        wiring = {f: ([], []) for f in bench.FMUS}
        for a, o, b, i in links:
            wiring[b][0].append(units[b].vr(i))
            wiring[b][1].append((a, reals[a].index(o)))

        columns = ["time_s"] + [f"{f}.{o}" for f in bench.FMUS for o in reals[f] + bools[f]]
        n_steps = int(round((stop - bench.START) / step))
        data = np.empty((n_steps + 1, len(columns)))

        values = {}

        def read(row: int, t: float) -> None:
            data[row, 0] = t
            col = 1
            for f in bench.FMUS:
                r = units[f].fmu.getReal(rvr[f]) if rvr[f] else []
                values[f] = r
                data[row, col : col + len(r)] = r
                col += len(r)
                if bvr[f]:
                    b = units[f].fmu.getBoolean(bvr[f])
                    data[row, col : col + len(b)] = b
                    col += len(b)

        def propagate(only: list[str] = bench.FMUS) -> None:
            for f in only:
                vrs, src = wiring[f]
                if vrs:
                    units[f].fmu.setReal(vrs, [values[a][k] for a, k in src])

        try:
            for f, u in units.items():
                u.fmu.instantiate()
                u.fmu.setupExperiment(startTime=bench.START, stopTime=stop)
            for f, name, _, value in bench.PARAMETERS:
                units[f].set(name, value)
            for f, name, value in overrides:
                units[f].set(name, value)
            for u in units.values():
                u.fmu.enterInitializationMode()
            # Initialization: CableCut's outputs to the partners, then theirs back.
            read(0, bench.START)
            propagate([bench.DRIVE, bench.VIBRATION])
            read(0, bench.START)
            propagate([bench.CABLECUT])
            for u in units.values():
                u.fmu.exitInitializationMode()
            read(0, bench.START)
            propagate()
            for n in range(n_steps):
                t = bench.START + n * step
                for u in units.values():
                    status = u.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
                    if status not in (0, None):
                        raise SystemExit(f"error: {u.name} fmi2DoStep returned {status} at t = {t}")
                read(n + 1, bench.START + (n + 1) * step)
                propagate()
            for u in units.values():
                u.fmu.terminate()
        finally:
            for u in units.values():
                try:
                    u.fmu.freeInstance()
                except Exception:
                    pass
    dtype = [(c, np.float64) for c in columns]
    return np.rec.fromarrays(data.T, dtype=dtype)


# ---------------------------------------------------------------------------------------
# The answers
# ---------------------------------------------------------------------------------------


def cut_window(r: np.ndarray) -> tuple[float, float] | None:
    active = np.flatnonzero(r["CableCut.cut.active"] > 0.5)
    if active.size == 0:
        return None
    t = r["time_s"]
    return float(t[active[0]]), float(t[active[-1]])


def answers(r: np.ndarray, entry_window: float = 0.05) -> dict:
    """The numbers docs/test-bench.md reports, from one run."""
    t = r["time_s"]
    cut = cut_window(r)
    out: dict = {"step_s": float(t[1] - t[0]), "stop_s": float(t[-1]), "cut_window_s": cut}
    demand = np.stack([r[f"CableCut.wire[{i}].motorTorque"] for i in range(1, bench.WIRES + 1)])
    delivered = np.stack([r[f"WinchDrive.drive[{i}].torque"] for i in range(1, bench.WIRES + 1)])
    # What CableCut sees at t_n: the demand of t_n against the torque the drive delivered
    # having been given the demand of t_n-1 (the communication step's delay included) ...
    seen = demand - delivered
    # ... and the drive's own lag: what it delivered at t_n+1 against what it was given at t_n.
    own = np.zeros_like(seen)
    own[:, 1:] = delivered[:, 1:] - demand[:, :-1]
    if cut is not None:
        w = (t >= cut[0]) & (t <= cut[0] + entry_window)
        k0 = int(np.flatnonzero(w)[0])
        jump = np.abs(demand[:, k0] - demand[:, k0 - 1])
        out["entry_demand_step_nm"] = float(jump.max())
        out["entry_demand_step_wire"] = int(jump.argmax()) + 1
        for name, e in (("entry_tracking_error", own), ("entry_error_seen", seen)):
            ew = np.abs(e[:, w])
            wire, k = np.unravel_index(int(np.argmax(ew)), ew.shape)
            out[f"{name}_nm"] = float(ew[wire, k])
            out[f"{name}_wire"] = int(wire) + 1
            out[f"{name}_time_s"] = float(t[w][k])
        during = (t >= cut[0]) & (t <= cut[1])
        dev = r["PlatformVibration.deviation.depth"]
        j = int(np.argmax(np.abs(dev[during])))
        out["peak_depth_deviation_m"] = float(dev[during][j])
        out["peak_depth_deviation_time_s"] = float(t[during][j])
        steady = (t >= cut[0] + entry_window) & (t <= cut[1] - entry_window)
        out["steady_cut_depth_deviation_m"] = float(np.max(np.abs(dev[steady])))
    out["max_tracking_error_nm"] = float(np.max(np.abs(own)))
    out["max_error_seen_nm"] = float(np.max(np.abs(seen)))
    cur = np.stack([r[f"WinchDrive.drive[{i}].current"] for i in range(1, bench.WIRES + 1)])
    i_max = np.unravel_index(int(np.argmax(np.abs(cur))), cur.shape)
    out["peak_current_a"] = float(np.abs(cur[i_max]))
    out["peak_current_wire"] = int(i_max[0]) + 1
    out["peak_current_time_s"] = float(t[i_max[1]])
    volt = np.stack([r[f"WinchDrive.drive[{i}].voltage"] for i in range(1, bench.WIRES + 1)])
    out["peak_voltage_v"] = float(np.max(np.abs(volt)))
    energy = [float(r[f"WinchDrive.drive[{i}].energy"][-1]) for i in range(1, bench.WIRES + 1)]
    out["energy_j"] = energy
    out["energy_total_j"] = float(sum(energy))
    sat = np.stack([r[f"WinchDrive.drive[{i}].saturated"] for i in range(1, bench.WIRES + 1)])
    out["saturated_steps"] = int(np.count_nonzero(np.any(sat > 0.5, axis=0)))
    unb = np.hypot(r["CableCut.wrench.unbalanced.Fx"], r["CableCut.wrench.unbalanced.Fy"])
    out["peak_unbalanced_force_n"] = float(np.max(unb))
    out["peak_unbalanced_moment_nm"] = float(np.max(np.abs(r["CableCut.wrench.unbalanced.Mz"])))
    out["peak_depth_deviation_any_time_m"] = float(np.max(np.abs(r["PlatformVibration.deviation.depth"])))
    return out


# ---------------------------------------------------------------------------------------
# Figures
# ---------------------------------------------------------------------------------------


def _shade(ax, cut):
    if cut is not None:
        ax.axvspan(cut[0], cut[1], color="0.9", zorder=0, label="cut")


def figures(r: np.ndarray, out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams["svg.hashsalt"] = "cablecut"  # reproducible SVG ids
    t = r["time_s"]
    cut = cut_window(r)
    written = []

    fig, axes = plt.subplots(bench.WIRES, 1, figsize=(9, 9), sharex=True)
    for i, ax in enumerate(axes, start=1):
        _shade(ax, cut)
        ax.plot(t, r[f"CableCut.wire[{i}].motorTorque"], label="demanded (CableCut)", lw=1.2)
        ax.plot(t, r[f"WinchDrive.drive[{i}].torque"], "--", label="delivered (WinchDrive)", lw=1.0)
        ax.set_ylabel(f"wire {i} (N·m)")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper left", fontsize=8)
    axes[0].set_title("Spool torque: demanded vs delivered")
    axes[-1].set_xlabel("time (s)")
    written.append(_save(fig, out / "torque.svg"))

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for i in range(1, bench.WIRES + 1):
        a1.plot(t, r[f"WinchDrive.drive[{i}].current"], label=f"drive {i}", lw=1)
        a2.plot(t, r[f"WinchDrive.drive[{i}].voltage"], label=f"drive {i}", lw=1)
    for a in (a1, a2):
        _shade(a, cut)
        a.grid(alpha=0.3)
    a1.set_ylabel("current (A)")
    a2.set_ylabel("terminal voltage (V)")
    a1.legend(loc="upper left", fontsize=8, ncol=4)
    a1.set_title("Drive currents and voltages")
    a2.set_xlabel("time (s)")
    written.append(_save(fig, out / "drive.svg"))

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    a1.plot(t, r["CableCut.wrench.unbalanced.Fx"], label="Fx", lw=1)
    a1.plot(t, r["CableCut.wrench.unbalanced.Fy"], label="Fy", lw=1)
    a2.plot(t, r["CableCut.wrench.unbalanced.Mz"], label="Mz", lw=1, color="C2")
    for a in (a1, a2):
        _shade(a, cut)
        a.grid(alpha=0.3)
        a.legend(loc="upper left", fontsize=8)
    a1.set_ylabel("force (N)")
    a2.set_ylabel("moment (N·m)")
    a1.set_title("Unbalanced wrench on the platform (delivered minus planned)")
    a2.set_xlabel("time (s)")
    written.append(_save(fig, out / "unbalanced.svg"))

    fig, ax = plt.subplots(figsize=(9, 4))
    _shade(ax, cut)
    ax.plot(t, 1e6 * r["PlatformVibration.deviation.depth"], lw=1, label="deviation.depth (PlatformVibration)")
    ax.set_ylabel("depth deviation (µm, + deeper)")
    ax.set_xlabel("time (s)")
    ax.set_title("Depth deviation from the platform's vibration")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    written.append(_save(fig, out / "depth.svg"))
    return written


def _save(fig, path: Path) -> Path:
    import matplotlib.pyplot as plt

    fig.tight_layout()
    fig.savefig(path, metadata={"Date": None})
    plt.close(fig)
    return path


def write_csv(r: np.ndarray, path: Path) -> None:
    with open(path, "w") as f:
        f.write(",".join(r.dtype.names) + "\n")
        for row in r:
            f.write(",".join(repr(float(x)) for x in row) + "\n")


def sweep(fmu_dir: Path, out: Path, spec: str, a) -> None:
    fmu, var, values = parse_assignment(spec)
    results = []
    for v in values.split(","):
        r = simulate(fmu_dir, a.step, a.stop, a.overrides + [(fmu, var, v)], depth_loop=a.depth_loop)
        ans = answers(r)
        ans["value"] = float(v)
        results.append(ans)
        print(
            f"{fmu}.{var} = {v}: entry tracking error {ans.get('entry_tracking_error_nm', float('nan')):.3f} N·m, "
            f"peak current {ans['peak_current_a']:.2f} A, energy {ans['energy_total_j']:.1f} J, "
            f"peak depth deviation {1e6 * ans.get('peak_depth_deviation_m', float('nan')):.3f} µm"
        )
    (out / "sweep.json").write_text(json.dumps({"variable": f"{fmu}.{var}", "runs": results}, indent=2) + "\n")
    keys = ["value", "entry_tracking_error_nm", "peak_current_a", "energy_total_j", "peak_depth_deviation_m",
            "peak_unbalanced_force_n"]
    with open(out / "sweep.csv", "w") as f:
        f.write(",".join(keys) + "\n")
        for s in results:
            f.write(",".join(repr(float(s.get(k, math.nan))) for k in keys) + "\n")
    if not a.no_plots:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        plt.rcParams["svg.hashsalt"] = "cablecut"
        x = [s["value"] for s in results]
        fig, axes = plt.subplots(2, 2, figsize=(9, 6), sharex=True)
        for ax, (k, label, scale) in zip(
            axes.flat,
            [
                ("entry_tracking_error_nm", "torque error at cut entry (N·m)", 1),
                ("peak_depth_deviation_m", "peak depth deviation (µm)", 1e6),
                ("peak_current_a", "peak current (A)", 1),
                ("energy_total_j", "energy drawn, 4 drives (J)", 1),
            ],
        ):
            ax.plot(x, [scale * abs(s.get(k, math.nan)) for s in results], "o-")
            ax.set_xscale("log")
            ax.set_ylabel(label)
            ax.grid(alpha=0.3, which="both")
        unit = next((v.unit for v in read_model_description(str(fmu_dir / f"{fmu}.fmu")).modelVariables
                     if v.name == var), None)
        for ax in axes[-1]:
            ax.set_xlabel(f"{fmu}.{var}" + (f" ({unit})" if unit else ""))
        fig.suptitle(f"Test bench vs {fmu}.{var} (step {a.step} s)")
        _save(fig, out / "sweep.svg")
    print(f"wrote {out / 'sweep.csv'}, {out / 'sweep.json'}")


# An ideal drive: a current loop far faster than any communication step, no limits.
IDEAL = [
    (bench.DRIVE, "drive.bandwidth", 2e4),
    (bench.DRIVE, "drive.controlPeriod", 1e-6),
    (bench.DRIVE, "drive.currentLimit", 1e6),
    (bench.DRIVE, "drive.busVoltage", 1e7),
]


def convergence(fmu_dir: Path, out: Path, steps=(1e-3, 5e-4, 2.5e-4, 1e-4, 5e-5), stop: float = 3.5) -> list[dict]:
    """The cut's entry (0 … stop) at each communication step, with the default and an ideal
    drive: how much of the answers is the step's delay."""
    rows = []
    for h in steps:
        for name, over in (("default", []), ("ideal", IDEAL)):
            a = answers(simulate(fmu_dir, step=h, stop=stop, overrides=over))
            rows.append({
                "step_s": h,
                "drive": name,
                "peak_depth_deviation_m": a["peak_depth_deviation_m"],
                "entry_tracking_error_nm": a["entry_tracking_error_nm"],
                "entry_error_seen_nm": a["entry_error_seen_nm"],
                "peak_unbalanced_force_n": a["peak_unbalanced_force_n"],
            })
            r = rows[-1]
            print(f"h = {h:g} s, {name:7s} drive: peak depth deviation {1e6 * r['peak_depth_deviation_m']:8.1f} µm, "
                  f"drive's own error at entry {r['entry_tracking_error_nm']:7.2f} N·m", flush=True)
    (out / "convergence.json").write_text(json.dumps(rows, indent=2) + "\n")
    print(f"wrote {out / 'convergence.json'}")
    return rows


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmus", type=Path, default=None, help="folder with the three FMUs (default target/fmu)")
    p.add_argument("--out", type=Path, default=None, help="output folder (default target/test-bench)")
    p.add_argument("--step", type=float, default=bench.STEP)
    p.add_argument("--stop", type=float, default=bench.STOP)
    p.add_argument("--set", action="append", default=[], metavar="FMU.variable=VALUE")
    p.add_argument("--depth-loop", action="store_true",
                   help="feed deviation.depth back into CableCut's cut.depthDeviation (stable for --step <= 2.5e-4)")
    p.add_argument("--sweep", metavar="FMU.variable=V1,V2,...", help="one run per value; answers and a figure")
    p.add_argument("--convergence", action="store_true",
                   help="the cut's entry at steps of 1 ms down to 50 µs, default and ideal drive")
    p.add_argument("--no-plots", action="store_true")
    a = p.parse_args()
    a.overrides = [parse_assignment(s) for s in a.set]
    fmu_dir = a.fmus or bench.default_fmu_dir()
    out = a.out or bench.default_out_dir()
    out.mkdir(parents=True, exist_ok=True)
    if a.sweep:
        sweep(fmu_dir, out, a.sweep, a)
        return 0
    if a.convergence:
        convergence(fmu_dir, out)
        return 0
    r = simulate(fmu_dir, a.step, a.stop, a.overrides, depth_loop=a.depth_loop)
    write_csv(r, out / "test-bench.csv")
    ans = answers(r)
    (out / "summary.json").write_text(json.dumps(ans, indent=2) + "\n")
    print(json.dumps(ans, indent=2))
    print(f"wrote {out / 'test-bench.csv'} ({len(r)} rows), {out / 'summary.json'}")
    if not a.no_plots:
        for f in figures(r, out):
            print(f"wrote {f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
