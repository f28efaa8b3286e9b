#!/usr/bin/env bash
# The test bench in one command, from the repository root:
#
#   bash systems/test-bench/run.sh            build the FMUs, run the bench in FMPy (figures,
#                                              answers), the bandwidth sweep, and the other
#                                              masters against it
#   bash systems/test-bench/run.sh --quick    the FMPy run and its figures only
#
# Needs the Rust toolchain and python3 with venv; the Python hosts (FMPy, libcosimpy, ecospy,
# fmu-manipulation-toolbox, matplotlib) go into tests/hosts/.venv, pinned by
# tests/hosts/requirements.txt, as .ci/run does. Everything is written to target/test-bench/.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$ROOT"
QUICK=0
[ "${1:-}" = "--quick" ] && QUICK=1

cargo run --release -p fmu
VENV="$ROOT/tests/hosts/.venv"
if [ ! -x "$VENV/bin/python" ]; then
    python3 -m venv "$VENV"
fi
PIP_DISABLE_PIP_VERSION_CHECK=1 "$VENV/bin/python" -m pip install --no-input -q -r tests/hosts/requirements.txt
PY="$VENV/bin/python"

"$PY" systems/test-bench/bench.py check
"$PY" systems/test-bench/bench.py build
OUT="${CARGO_TARGET_DIR:-$ROOT/target}/test-bench"
"$PY" systems/test-bench/run.py                     # the paper at 1 ms: CSV, answers, figures
if [ "$QUICK" -eq 0 ]; then
    BW=WinchDrive.drive.bandwidth=20,50,100,200,500,1000,2000
    "$PY" systems/test-bench/run.py --sweep "$BW"     # the bandwidth sweep at 1 ms
    "$PY" systems/test-bench/run.py --sweep "$BW" --step 1e-4 --stop 4 --out "$OUT/fine"
    "$PY" systems/test-bench/run.py --convergence    # the cut's entry, 1 ms down to 50 µs
    "$PY" systems/test-bench/masters.py              # libcosim, Ecos, FMPy SSP, container
fi
