"""The figures of BENCHMARKS.md's "Sweeps" section: runs per second of sweep.py on the 40
points of bench40.toml with 1 and 2 LocalCluster workers, and the overhead per task.

    python3 systems/sweep/bench.py [--grid systems/sweep/bench40.toml] [--repeat 5] [--fmu PATH]

For each worker count: the default chunking (about four tasks per worker), one point per
task (40 tasks) and one task per worker. Each configuration runs `--repeat` times through
sweep.sweep() (the cluster's start is not timed: `wall` is from the first submit to the last
row); medians are printed, with the load average before and after. Also one task of all 40
points in this process, without dask: the runs' own cost.

Overhead per task = (wall with one point per task - wall with one task) / (40 - tasks),
with the same worker count: what a task costs beyond its runs (dask's scheduling and
transfer, plus extracting, loading and instantiating the FMU in the task).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import sweep  # noqa: E402


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--grid", type=Path, default=HERE / "bench40.toml")
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--fmu", type=Path, default=None)
    a = p.parse_args()
    from fmpy import read_model_description

    fmu = a.fmu or sweep.default_fmu()
    grid = sweep.load_grid(a.grid)
    sweep.check_grid(grid, read_model_description(str(fmu)), str(a.grid))
    n = len(grid.points())
    print(f"{n} points, 0 to {grid.stop_time:g} s at {grid.step_size:g} s; load average {os.getloadavg()[0]:.2f}")

    data = fmu.read_bytes()
    walls = []
    for _ in range(a.repeat):
        t = time.perf_counter()
        r = sweep.run_chunk(data, list(enumerate(grid.points())), grid.stop_time, grid.step_size)
        walls.append(time.perf_counter() - t)
    w = statistics.median(walls)
    print(f"in process, one task, no dask: {w:.3f} s, {n / w:.1f} runs/s, {1e3 * r['run_s'] / n:.2f} ms per run, "
          f"task setup {1e3 * r['setup_s']:.1f} ms")

    for workers in (1, 2):
        med = {}
        for label, chunk in (("default", None), ("1 point per task", 1), ("1 task per worker", -(-n // workers))):
            runs = []
            for _ in range(a.repeat):
                _, s = sweep.sweep(grid, fmu, workers=workers, chunk_size=chunk, progress=False)
                assert s["failed"] == 0
                runs.append(s)
            wall = statistics.median(s["wall_s"] for s in runs)
            setup = statistics.median(s["task_setup_s_mean"] for s in runs)
            med[label] = (wall, runs[0]["tasks"])
            print(f"{workers} worker(s), {label:18s} ({runs[0]['tasks']:2d} tasks of {runs[0]['chunk_size']:2d}): "
                  f"{wall:.3f} s, {n / wall:6.1f} runs/s; in-task setup {1e3 * setup:.1f} ms; "
                  f"cluster start {statistics.median(s['cluster_start_s'] for s in runs):.2f} s")
        (w1, t1), (wn, tn) = med["1 point per task"], med["1 task per worker"]
        print(f"{workers} worker(s): overhead per task {1e3 * (w1 - wn) * workers / (t1 - tn):.1f} ms "
              f"(worker time: wall x workers)")
    print(f"load average {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
