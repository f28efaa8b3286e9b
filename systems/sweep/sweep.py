"""Parameter sweeps of CableCut.fmu through FMPy on dask.distributed (issue 13, item 5).

    python3 systems/sweep/sweep.py --grid GRID.toml [--workers N | --scheduler ADDRESS]
                                   --out DIR [--fmu PATH] [--chunk N] [--no-plot]

Every point of the grid (GRID.toml, format in docs/sweep.md) is one run of the FMU over the
grid's experiment (default the paper's: 0 to 10 s, step 0.01 s), with the point's values set
before initialization. Without --scheduler a LocalCluster of N worker processes (default: the
number of cores), one thread each, on 127.0.0.1; with --scheduler ADDRESS
(tcp://host:8786) the workers of a running scheduler.

The FMU's bytes are scattered to the workers once, so they need no shared file system. A
task is a chunk of points: it extracts the FMU (of the binaries, its own platform's) into a
temporary directory, instantiates it once, runs the points one after another with fmi2Reset
between them, and frees it (FMPy's parameter-variation pattern; FMPy is not thread-safe, hence
processes).

Writes DIR/results.csv (one row per point: `point`, the point's variables, then the columns
of METRICS, `end_time_s` and `error`), DIR/sweep.svg and DIR/sweep.json (counts, timing). A
point that fails (a value the FMU refuses, a failed step, a lost worker) is a row with
`error` filled; the others finish. Exit status 0 when the sweep completed, even with failed
points; 2 for a bad command line or grid.
"""

from __future__ import annotations

import argparse
import csv
import io
import itertools
import json
import logging
import math
import os
import sys
import tempfile
import time
import tomllib
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]

WIRES = 4
START_TIME = 0.0
STOP_TIME = 10.0  # s: the FMU's DefaultExperiment (the paper's Section 3)
STEP_SIZE = 0.01  # s

# results.csv columns after the point's variables, with what each is read from.
METRICS = {
    "max_tension_n": "tensions.peak at the end of the run",
    "max_torque_nm": "largest |wire[i].motorTorque| over the communication points",
    "all_feasible": "tensions.feasible at every communication point, and the run reached the stop time",
    "min_margin_n": "smallest tensions.margin over the communication points",
    "recommended_wire": "wire.recommended at the end of the run",
    "recommended_diameter_m": "wire.recommendedDiameter at the end of the run (0: none suffices)",
    "lowest_frequency_hz": "smallest mode[1].frequency over the communication points",
    "peak_wire": "tensions.peakWire at the end of the run",
    "peak_time_s": "tensions.peakTime at the end of the run",
}
TRAILER = ["end_time_s", "error"]

# The FMU variables read at every communication point (Real) and once at the end.
SAMPLED_REALS = (
    [f"wire[{i}].tension" for i in range(1, WIRES + 1)]
    + [f"wire[{i}].motorTorque" for i in range(1, WIRES + 1)]
    + ["tensions.margin", "mode[1].frequency"]
)
SAMPLED_BOOLEANS = ["tensions.feasible"]
FINAL_REALS = ["tensions.peak", "tensions.peakTime", "wire.recommendedDiameter"]
FINAL_INTEGERS = ["tensions.peakWire"]
FINAL_STRINGS = ["wire.recommended"]

# Variables a grid may set: parameters and inputs (held at the value for the whole run).
SETTABLE = {"parameter", "input"}


class GridError(ValueError):
    """A grid file that cannot be run: names the file and what is wrong."""


# ---------------------------------------------------------------------------------------
# The grid
# ---------------------------------------------------------------------------------------


@dataclass
class Axis:
    """One dimension of the Cartesian product: a variable's list of values, or a list of
    tables that set several variables together (a linked axis, e.g. a material with its
    specific energy)."""

    name: str
    values: list[dict[str, object]]  # per entry: variable -> value
    labels: list[str]  # per entry, for the figure


@dataclass
class Grid:
    axes: list[Axis]
    fixed: dict[str, object] = field(default_factory=dict)
    stop_time: float = STOP_TIME
    step_size: float = STEP_SIZE
    chunk_size: int | None = None
    plot_x: str | None = None
    units: dict[str, str] = field(default_factory=dict)  # variable -> unit, filled by check_grid

    def points(self) -> list[dict[str, object]]:
        """The Cartesian product of the axes in the order written, the last varying
        fastest; each point is the fixed values updated by its entries."""
        out = []
        for combo in itertools.product(*(a.values for a in self.axes)):
            p = dict(self.fixed)
            for entry in combo:
                p.update(entry)
            out.append(p)
        return out

    def variables(self) -> list[str]:
        """Every variable the grid sets, fixed first, in the order written."""
        seen = dict.fromkeys(self.fixed)
        for a in self.axes:
            for entry in a.values:
                seen.update(dict.fromkeys(entry))
        return list(seen)


def _flatten(table: dict, prefix: str = "") -> dict[str, object]:
    """{"cut": {"depth": x}} (TOML's dotted bare key cut.depth) -> {"cut.depth": x}."""
    out = {}
    for k, v in table.items():
        if isinstance(v, dict):
            out.update(_flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def _label(entry: dict[str, object]) -> str:
    return ", ".join(f"{k} = {v:g}" if isinstance(v, float) else f"{k} = {v}" for k, v in entry.items())


def load_grid(path: Path) -> Grid:
    """Reads GRID.toml (docs/sweep.md): [parameters] axes, optional [fixed], [experiment]
    and [plot]. Does not look at the FMU; check_grid does."""
    try:
        doc = tomllib.loads(Path(path).read_text())
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise GridError(f"{path}: {e}") from None
    unknown = set(doc) - {"parameters", "fixed", "experiment", "plot"}
    if unknown:
        raise GridError(f"{path}: unknown tables {sorted(unknown)} (expected parameters, fixed, experiment, plot)")
    if not isinstance(doc.get("parameters"), dict) or not doc["parameters"]:
        raise GridError(f"{path}: [parameters] is missing or empty")
    axes = []
    for name, values in doc["parameters"].items():
        if isinstance(values, dict):  # a dotted bare key: cut.depth = [...]
            for sub, v in _flatten(values, f"{name}.").items():
                axes.append(_axis(path, sub, v))
        else:
            axes.append(_axis(path, name, values))
    fixed = _flatten(doc.get("fixed", {}))
    for k, v in fixed.items():
        if isinstance(v, list):
            raise GridError(f"{path}: [fixed] {k} is a list; lists belong in [parameters]")
    exp = doc.get("experiment", {})
    unknown = set(exp) - {"stop_time", "step_size", "chunk_size"}
    if unknown:
        raise GridError(f"{path}: unknown [experiment] keys {sorted(unknown)}")
    grid = Grid(
        axes=axes,
        fixed=fixed,
        stop_time=float(exp.get("stop_time", STOP_TIME)),
        step_size=float(exp.get("step_size", STEP_SIZE)),
        chunk_size=exp.get("chunk_size"),
        plot_x=doc.get("plot", {}).get("x"),
    )
    if not (grid.step_size > 0 and grid.stop_time > 0 and math.isfinite(grid.stop_time / grid.step_size)):
        raise GridError(f"{path}: [experiment] needs stop_time > 0 and step_size > 0")
    n = grid.stop_time / grid.step_size
    if abs(n - round(n)) > 1e-9 * n:
        raise GridError(f"{path}: stop_time {grid.stop_time} is not a whole number of steps of {grid.step_size}")
    if grid.chunk_size is not None and (not isinstance(grid.chunk_size, int) or grid.chunk_size < 1):
        raise GridError(f"{path}: [experiment] chunk_size must be a positive integer")
    if grid.plot_x is not None and grid.plot_x not in [a.name for a in axes]:
        raise GridError(f"{path}: [plot] x = {grid.plot_x!r} is not an axis of [parameters]")
    return grid


def _axis(path: Path, name: str, values) -> Axis:
    if not isinstance(values, list) or not values:
        raise GridError(f"{path}: [parameters] {name} must be a non-empty list")
    if all(isinstance(v, dict) for v in values):
        entries, labels = [], []
        for v in values:
            v = _flatten(v)
            label = v.pop("label", None)
            if not v:
                raise GridError(f"{path}: [parameters] {name} has an entry that sets nothing")
            entries.append(v)
            labels.append(str(label) if label is not None else _label(v))
        return Axis(name, entries, labels)
    if any(isinstance(v, (dict, list)) for v in values):
        raise GridError(f"{path}: [parameters] {name} mixes values and tables")
    return Axis(name, [{name: v} for v in values], [_label({name: v}) for v in values])


def coerce(var, value, where: str):
    """The value as the variable's type takes it; a GridError for a value of the wrong
    kind (a range the FMU checks itself: those fail the point, not the grid)."""
    t = var.type
    if t == "Real" and isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    if t in ("Integer", "Enumeration") and isinstance(value, int) and not isinstance(value, bool):
        return value
    if t == "Boolean" and isinstance(value, bool):
        return value
    if t == "String" and isinstance(value, str):
        return value
    raise GridError(f"{where}: {var.name} is {t}, not {type(value).__name__} ({value!r})")


def check_grid(grid: Grid, model_description, where: str = "grid") -> None:
    """Every variable exists in the FMU and may be set (a parameter or an input), and every
    value has its type. Values are replaced by their coerced form."""
    by_name = {v.name: v for v in model_description.modelVariables}
    for name in grid.variables():
        v = by_name.get(name)
        if v is None:
            close = [n for n in by_name if n.lower().startswith(name.split(".")[0].split("[")[0].lower())][:6]
            hint = f"; similar: {', '.join(close)}" if close else ""
            raise GridError(f"{where}: the FMU has no variable {name!r} (docs/variables.md lists them){hint}")
        if v.causality not in SETTABLE:
            raise GridError(f"{where}: {name} is {v.causality}, not a parameter or input")
    grid.units = {n: by_name[n].unit or "" for n in grid.variables()}
    grid.fixed = {k: coerce(by_name[k], v, where) for k, v in grid.fixed.items()}
    for a in grid.axes:
        a.values = [{k: coerce(by_name[k], v, where) for k, v in e.items()} for e in a.values]


# ---------------------------------------------------------------------------------------
# The worker side: one task = one chunk of points on one FMU instance
# ---------------------------------------------------------------------------------------


class Runner:
    """One FMU instance, reset between runs. The FMU's log messages of status Discard and
    above are kept for the error of the point they come from."""

    def __init__(self, unzipdir: str, instance_name: str = "sweep"):
        from fmpy import read_model_description
        from fmpy.fmi2 import (
            FMU2Slave,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
            fmi2Boolean,
            fmi2Real,
            fmi2ValueReference,
        )
        from fmpy import calloc, free

        self.md = read_model_description(unzipdir)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.log: list[str] = []

        def logger(env, instance, status, category, message):
            if status >= 2:  # fmi2Discard, fmi2Error, fmi2Fatal
                self.log.append(message.decode("utf-8", "replace"))

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:  # FMPy's native proxy formats the logger's variadic arguments ("%s", text)
            from ctypes import byref

            from fmpy.logging import addLoggerProxy

            addLoggerProxy(byref(cb))
        except Exception:
            pass
        self._callbacks = cb
        cwd = os.getcwd()
        try:
            self.fmu = FMU2Slave(
                guid=self.md.guid,
                unzipDirectory=unzipdir,
                modelIdentifier=self.md.coSimulation.modelIdentifier,
                instanceName=instance_name,
            )
            self.fmu.instantiate(callbacks=cb)
        except Exception:
            _restore_fmpy_logger()  # nothing will call close()
            raise
        finally:  # FMPy changes to the library's folder and stays there when loading fails
            os.chdir(cwd)
        self.fresh = True
        vr = lambda names: [self.vars[n].valueReference for n in names]  # noqa: E731
        self.vr_sampled = vr(SAMPLED_REALS)
        self.vr_feasible = vr(SAMPLED_BOOLEANS)
        self.vr_final_r, self.vr_final_i, self.vr_final_s = vr(FINAL_REALS), vr(FINAL_INTEGERS), vr(FINAL_STRINGS)
        self._vr_s = (fmi2ValueReference * len(self.vr_sampled))(*self.vr_sampled)
        self._val_s = (fmi2Real * len(self.vr_sampled))()
        self._vr_f = (fmi2ValueReference * 1)(*self.vr_feasible)
        self._val_f = (fmi2Boolean * 1)()

    def set(self, name: str, value) -> None:
        v = self.vars[name]
        r = [v.valueReference]
        if v.type == "Real":
            self.fmu.setReal(r, [value])
        elif v.type in ("Integer", "Enumeration"):
            self.fmu.setInteger(r, [value])
        elif v.type == "Boolean":
            self.fmu.setBoolean(r, [value])
        else:
            self.fmu.setString(r, [value])

    def _fail(self, what: str, e: Exception) -> str:
        text = f"{what}: {e}"
        if self.log:
            text += " [FMU: " + " | ".join(self.log) + "]"
        return text

    def run(self, values: dict[str, object], stop_time: float, step_size: float) -> dict[str, object]:
        """One point: reset (unless fresh), set the values, initialize, step to the end and
        reduce the sampled outputs. Never raises for what the FMU refuses."""
        from fmpy.fmi1 import FMICallException

        row: dict[str, object] = {k: None for k in list(METRICS) + TRAILER}
        self.log.clear()
        if not self.fresh:
            self.fmu.reset()
        self.fresh = False
        fmu = self.fmu
        fmu.setupExperiment(startTime=START_TIME, stopTime=stop_time)
        for name, value in values.items():
            try:
                self.set(name, value)
            except FMICallException as e:
                row["error"] = self._fail(f"{name} = {value!r}", e)
                return row
        try:
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
        except FMICallException as e:
            row["error"] = self._fail("initialization", e)
            return row

        max_torque, min_margin, min_freq, feasible = 0.0, math.inf, math.inf, True
        # fmi2GetReal/GetBoolean into arrays allocated once (FMPy's getReal builds two
        # ctypes arrays per call, which costs more than the FMU's step)
        c, do_step = fmu.component, fmu.fmi2DoStep
        get_real, get_bool = fmu.fmi2GetReal, fmu.fmi2GetBoolean
        vr_s, val_s, n_s = self._vr_s, self._val_s, len(self._val_s)
        vr_f, val_f = self._vr_f, self._val_f
        w = WIRES

        def sample():
            nonlocal max_torque, min_margin, min_freq, feasible
            get_real(c, vr_s, n_s, val_s)
            r = val_s[:]
            max_torque = max(max_torque, max(abs(x) for x in r[w : 2 * w]))
            min_margin = min(min_margin, r[2 * w])
            min_freq = min(min_freq, r[2 * w + 1])
            get_bool(c, vr_f, 1, val_f)
            feasible = feasible and bool(val_f[0])

        sample()
        n_steps = int(round((stop_time - START_TIME) / step_size))
        end = START_TIME
        for n in range(n_steps):
            # FMPy's communication points, t_n = t0 + n h, and steps t_n+1 - t_n, so that a
            # point's numbers equal `fmpy simulate` of it bit for bit.
            t = START_TIME + n * step_size
            t_next = START_TIME + (n + 1) * step_size
            try:
                do_step(c, t, t_next - t, 1)  # noSetFMUStatePriorToCurrentPoint = fmi2True, as FMPy
            except FMICallException as e:
                row["error"] = self._fail(f"fmi2DoStep at t = {t!r} s", e)
                if e.status != 2:  # fmi2Error or worse; after fmi2Discard the last good outputs are read
                    return row
                break
            end = t_next
            sample()
        peak, peak_time, diameter = fmu.getReal(self.vr_final_r)
        row.update(
            max_tension_n=peak,
            max_torque_nm=max_torque,
            all_feasible=feasible and row["error"] is None,
            min_margin_n=min_margin,
            recommended_wire=fmu.getString(self.vr_final_s)[0].decode("utf-8"),
            recommended_diameter_m=diameter,
            lowest_frequency_hz=min_freq,
            peak_wire=fmu.getInteger(self.vr_final_i)[0],
            peak_time_s=peak_time,
            end_time_s=end,
        )
        if row["error"] is None:
            fmu.terminate()
        return row

    def close(self) -> None:
        try:
            self.fmu.freeInstance()
        except Exception:
            pass
        _restore_fmpy_logger()


def _restore_fmpy_logger() -> None:
    """FMPy's native addLoggerProxy keeps the logger it was last given in one global of its
    logging library, for every FMU of the process: once this runner's logger is freed, any
    later FMU logging through FMPy's default callbacks would call freed memory. Point that
    global back at FMPy's printer, kept alive on the fmpy.fmi2 module (this file's globals do
    not outlive a task on a worker)."""
    try:
        from ctypes import byref

        import fmpy.fmi2 as f2
        from fmpy.logging import addLoggerProxy
    except Exception:
        return
    printer = getattr(f2, "_cablecut_sweep_printer", None)
    if printer is None:
        printer = f2._cablecut_sweep_printer = f2.fmi2CallbackLoggerTYPE(f2.printLogMessage)
    cb = f2.fmi2CallbackFunctions()  # a fresh struct each time: the proxy replaces its logger
    cb.logger = printer
    addLoggerProxy(byref(cb))


def run_chunk(fmu_bytes: bytes, chunk: list[tuple[int, dict]], stop_time: float, step_size: float) -> dict:
    """A dask task: the points of `chunk` ((index, values) pairs) on one instance of the
    FMU given by its bytes. Returns {"rows": [(index, row)], "setup_s", "run_s"}; a point
    that fails is a row with "error", and a runner that cannot go on is replaced."""
    from fmpy import platform

    t0 = time.perf_counter()
    rows = []
    with tempfile.TemporaryDirectory(prefix="cablecut-sweep-") as tmp:
        unzipdir = Path(tmp) / "model"
        # Straight from memory, and of the binaries only this platform's: the other
        # platforms' libraries are most of a three-platform FMU.
        with zipfile.ZipFile(io.BytesIO(fmu_bytes)) as z:
            own = f"binaries/{platform}/"
            z.extractall(unzipdir, [n for n in z.namelist() if not n.startswith("binaries/") or n.startswith(own)])
        runner = Runner(str(unzipdir))
        setup = time.perf_counter() - t0
        try:
            for index, values in chunk:
                try:
                    row = runner.run(values, stop_time, step_size)
                except Exception as e:  # a reset or a call that failed outside the FMU's refusals
                    row = {k: None for k in list(METRICS) + TRAILER}
                    row["error"] = runner._fail(type(e).__name__, e)
                    runner.close()
                    runner = Runner(str(unzipdir))
                rows.append((index, row))
        finally:
            runner.close()
    return {"rows": rows, "setup_s": setup, "run_s": time.perf_counter() - t0 - setup}


def run_serial(fmu_path: Path, grid: Grid) -> list[dict]:
    """The grid's points one by one in this process, each on a fresh instance (no dask):
    what a sweep must equal."""
    data = Path(fmu_path).read_bytes()
    out = []
    for i, p in enumerate(grid.points()):
        (row,) = run_chunk(data, [(i, p)], grid.stop_time, grid.step_size)["rows"]
        out.append(_result_row(i, p, row[1]))
    return out


# ---------------------------------------------------------------------------------------
# The client side
# ---------------------------------------------------------------------------------------


def _result_row(index: int, values: dict, row: dict) -> dict:
    return {"point": index, **values, **row}


def chunks(points: list[dict], size: int) -> list[list[tuple[int, dict]]]:
    indexed = list(enumerate(points))
    return [indexed[k : k + size] for k in range(0, len(indexed), size)]


class Progress:
    """A one-line progress bar on stderr (a line every 10 % when it is not a terminal)."""

    def __init__(self, total: int, enabled: bool = True):
        self.total, self.done, self.failed = total, 0, 0
        self.t0 = time.perf_counter()
        self.enabled = enabled
        self.tty = sys.stderr.isatty()
        self.last_decile = -1

    def update(self, n: int, failed: int) -> None:
        self.done += n
        self.failed += failed
        if not self.enabled:
            return
        frac = self.done / self.total if self.total else 1.0
        dt = time.perf_counter() - self.t0
        bar = "#" * int(30 * frac) + "." * (30 - int(30 * frac))
        line = f"[{bar}] {self.done}/{self.total} points, {self.failed} failed, {dt:.1f} s"
        if self.tty:
            print("\r" + line, end="" if self.done < self.total else "\n", file=sys.stderr, flush=True)
        elif int(10 * frac) > self.last_decile:
            self.last_decile = int(10 * frac)
            print(line, file=sys.stderr, flush=True)


def sweep(
    grid: Grid,
    fmu_path: Path,
    workers: int | None = None,
    scheduler: str | None = None,
    chunk_size: int | None = None,
    progress: bool = True,
) -> tuple[list[dict], dict]:
    """Runs every point of the grid on dask; returns the rows (in point order) and a
    summary (counts, timing)."""
    import cloudpickle
    from distributed import Client, LocalCluster, as_completed

    if __name__ != "__main__":
        # The tasks' code travels with them, so workers need FMPy but not this file.
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
    points = grid.points()
    fmu_bytes = Path(fmu_path).read_bytes()
    t0 = time.perf_counter()
    cluster = None
    if scheduler:
        try:
            client = Client(scheduler, timeout=30)
            client.wait_for_workers(1, timeout=120)
        except (OSError, TimeoutError) as e:
            raise SystemExit(f"error: no scheduler with workers at {scheduler}: {e}") from None
    else:
        cluster = LocalCluster(
            n_workers=workers or os.cpu_count() or 1,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
            silence_logs=logging.CRITICAL,  # its shutdown chatter; a task's failure comes back with it
        )
        client = Client(cluster)
    try:
        nthreads = client.nthreads()
        if any(n > 1 for n in nthreads.values()):
            print("warning: some workers run more than one thread; FMPy is not thread-safe "
                  "(start them with --nthreads 1)", file=sys.stderr)
        slots = sum(nthreads.values())
        size = chunk_size or grid.chunk_size or max(1, math.ceil(len(points) / (4 * slots)))
        parts = chunks(points, size)
        setup_s = time.perf_counter() - t0
        t1 = time.perf_counter()
        data = client.scatter(fmu_bytes, broadcast=True, direct=False)  # through the scheduler: workers need not be reachable from here
        futures = {
            client.submit(run_chunk, data, part, grid.stop_time, grid.step_size, pure=False): part for part in parts
        }
        rows: dict[int, dict] = {}
        bar = Progress(len(points), progress)
        task_setup, task_run = [], []
        for fut in as_completed(futures):
            part = futures[fut]
            if fut.status == "finished":
                res = fut.result()
                got = dict(res["rows"])
                task_setup.append(res["setup_s"])
                task_run.append(res["run_s"])
            else:  # the task itself was lost (a crashed worker, ...): its points say so
                try:
                    err = f"task failed: {fut.exception()!r}"
                except Exception as e:  # cancelled: there is no exception to fetch
                    err = f"task failed: {fut.status} ({e!r})"
                got = {i: {**{k: None for k in list(METRICS) + TRAILER}, "error": err} for i, _ in part}
            for i, values in part:
                rows[i] = _result_row(i, values, got[i])
            bar.update(len(part), sum(1 for i, _ in part if rows[i]["error"]))
            fut.release()
        wall = time.perf_counter() - t1
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    ordered = [rows[i] for i in range(len(points))]
    summary = {
        "points": len(points),
        "failed": sum(1 for r in ordered if r["error"]),
        "workers": len(nthreads),
        "threads": slots,
        "scheduler": scheduler or "LocalCluster (processes, 127.0.0.1)",
        "chunk_size": size,
        "tasks": len(parts),
        "cluster_start_s": setup_s,
        "wall_s": wall,
        "runs_per_s": len(points) / wall if wall > 0 else None,
        "task_setup_s_mean": sum(task_setup) / len(task_setup) if task_setup else None,
        "task_run_s_total": sum(task_run),
        "stop_time": grid.stop_time,
        "step_size": grid.step_size,
    }
    return ordered, summary


def columns(grid: Grid) -> list[str]:
    return ["point"] + grid.variables() + list(METRICS) + TRAILER


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)  # round-trips exactly
    return str(v)


def write_csv(rows: list[dict], grid: Grid, path: Path) -> None:
    cols = columns(grid)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for r in rows:
            w.writerow([_cell(r.get(c)) for c in cols])


def read_csv(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# ---------------------------------------------------------------------------------------
# The figure
# ---------------------------------------------------------------------------------------

PANELS = [
    ("max_tension_n", "largest wire tension (kN)", 1e-3),
    ("max_torque_nm", "largest motor torque (N·m)", 1.0),
    ("recommended_diameter_m", "recommended rope diameter (mm; 0: none)", 1e3),
    ("lowest_frequency_hz", "lowest natural frequency (Hz)", 1.0),
]


def figure(rows: list[dict], grid: Grid, path: Path) -> None:
    """Four panels against the x axis ([plot] x, else the first axis with numbers), one
    line per combination of the other axes; hollow markers where some point of the run
    was infeasible; failed points left out."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams["svg.hashsalt"] = "cablecut"  # reproducible SVG ids
    shape = [len(a.values) for a in grid.axes]
    xi = next((k for k, a in enumerate(grid.axes) if a.name == grid.plot_x), None)
    if xi is None:
        xi = next((k for k, a in enumerate(grid.axes) if len(a.values[0]) == 1
                   and isinstance(next(iter(a.values[0].values())), (int, float))), 0)
    xa = grid.axes[xi]
    scalar_x = len(xa.values[0]) == 1 and all(isinstance(next(iter(e.values())), (int, float)) for e in xa.values)
    xs = [next(iter(e.values())) for e in xa.values] if scalar_x else list(range(len(xa.values)))
    others = [k for k in range(len(grid.axes)) if k != xi]
    strides = [math.prod(shape[k + 1 :]) for k in range(len(shape))]

    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    lines = list(itertools.product(*(range(shape[k]) for k in others)))
    for n, combo in enumerate(lines):
        base = sum(strides[k] * j for k, j in zip(others, combo))
        idx = [base + strides[xi] * j for j in range(shape[xi])]
        label = "; ".join(grid.axes[k].labels[j] for k, j in zip(others, combo)) or None
        color = plt.cm.tab10(n % 10) if len(lines) <= 10 else plt.cm.viridis(n / max(1, len(lines) - 1))
        for ax, (key, _, scale) in zip(axes.flat, PANELS):
            ys = [scale * rows[i][key] if rows[i][key] is not None else math.nan for i in idx]
            ax.plot(xs, ys, "-", color=color, lw=1, label=label)
            ok = [rows[i]["all_feasible"] is True for i in idx]
            ax.plot([x for x, o in zip(xs, ok) if o], [y for y, o in zip(ys, ok) if o], "o", color=color, ms=4)
            ax.plot([x for x, o in zip(xs, ok) if not o], [y for y, o in zip(ys, ok) if not o], "o",
                    mfc="none", color=color, ms=4)
    for ax, (_, ylabel, _) in zip(axes.flat, PANELS):
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    unit = grid.units.get(xa.name, "") if scalar_x else ""
    for ax in axes[-1]:
        ax.set_xlabel(xa.name + (f" ({unit})" if unit else ""))
        if not scalar_x:
            ax.set_xticks(xs, xa.labels, rotation=45, ha="right", fontsize=8)
        elif len(xs) <= 12:
            ax.set_xticks(xs, [f"{x:g}" for x in xs], rotation=45 if len(xs) > 6 else 0, fontsize=8)
    legend = bool(lines and lines[0]) and len(lines) <= 20
    if legend:
        fig.legend(*axes[0][0].get_legend_handles_labels(), loc="center right", fontsize=8, frameon=False)
    failed = sum(1 for r in rows if r["error"])
    fig.suptitle(f"CableCut.fmu sweep: {len(rows)} points ({failed} failed), 0 to {grid.stop_time:g} s at "
                 f"{grid.step_size:g} s; hollow markers: infeasible somewhere on the path", fontsize=10)
    fig.tight_layout(rect=(0, 0, 0.8 if legend else 1, 1))
    fig.savefig(path, metadata={"Date": None})
    plt.close(fig)


# ---------------------------------------------------------------------------------------


def default_fmu() -> Path:
    env = os.environ.get("CABLECUT_FMU")
    return Path(env) if env else REPO / "target" / "fmu" / "CableCut.fmu"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--grid", type=Path, required=True, help="the grid (TOML, see docs/sweep.md)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, help="LocalCluster worker processes (default: the cores)")
    where.add_argument("--scheduler", metavar="ADDRESS", help="a running dask scheduler, e.g. tcp://10.0.0.1:8786")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--fmu", type=Path, default=None, help="the FMU (default $CABLECUT_FMU or target/fmu/CableCut.fmu)")
    p.add_argument("--chunk", type=int, default=None, help="points per task (default: [experiment] chunk_size, "
                   "else enough for four tasks per worker)")
    p.add_argument("--no-plot", action="store_true", help="skip DIR/sweep.svg")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    a = p.parse_args(argv)
    if a.workers is not None and a.workers < 1:
        p.error("--workers must be at least 1")
    if a.chunk is not None and a.chunk < 1:
        p.error("--chunk must be at least 1")
    fmu = a.fmu or default_fmu()
    if not fmu.is_file():
        print(f"error: FMU not found at {fmu}; build it with `cargo run --release -p fmu` or pass --fmu",
              file=sys.stderr)
        return 2
    from fmpy import read_model_description

    try:
        grid = load_grid(a.grid)
        check_grid(grid, read_model_description(str(fmu)), str(a.grid))
    except GridError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    a.out.mkdir(parents=True, exist_ok=True)
    n = len(grid.points())
    print(f"{n} points of {' x '.join(f'{len(ax.values)} {ax.name}' for ax in grid.axes)}, "
          f"0 to {grid.stop_time:g} s at {grid.step_size:g} s", file=sys.stderr)
    rows, summary = sweep(grid, fmu, a.workers, a.scheduler, a.chunk, progress=not a.quiet)
    write_csv(rows, grid, a.out / "results.csv")
    (a.out / "sweep.json").write_text(json.dumps(summary, indent=2) + "\n")
    written = [a.out / "results.csv", a.out / "sweep.json"]
    if not a.no_plot:
        figure(rows, grid, a.out / "sweep.svg")
        written.append(a.out / "sweep.svg")
    print(f"{summary['points']} points, {summary['failed']} failed, {summary['wall_s']:.2f} s on "
          f"{summary['threads']} workers ({summary['runs_per_s']:.1f} runs/s, {summary['tasks']} tasks of "
          f"{summary['chunk_size']})", file=sys.stderr)
    for path in written:
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
