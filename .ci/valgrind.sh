#!/usr/bin/env bash
# Valgrind memcheck over the in-process host tests: every test binary that calls the
# exported fmi2 functions as a host does, including the ones that pass NULL, freed and
# foreign pointers (rejected by the instance registry before any dereference: the conformance
# suite of fmi2_host, run for CableCut by tests/fmi2_conformance.rs and for the partner FMUs
# by models/*/fmi2/tests/*_conformance.rs), the FMI 3.0 exports in process (the misuse suite
# of the FMI 3.0 state machine, state round trips and the paper run against the FMI 2.0
# exports: fmi3/tests/fmi3_conformance.rs), the random
# call sequences of the fuzz harness (tests/proptest_ffi.rs) and the instance cycles of
# tests/memory_cycles.rs. It fails on any invalid read or write, use of uninitialized
# memory, invalid free, or definite/indirect leak.
#
# Then the FMPy host path ("fmpy"): the packaged FMU loaded by FMPy through ctypes,
# stepped, its state saved and restored, under memcheck. Python reports errors of its own
# (its allocator, numpy, lxml), so only the error and leak records with a frame in the
# FMU's library count. Skipped when there is no tests/hosts/.venv with fmpy or no built
# FMU (.ci/run makes both before this).
#
#   bash .ci/valgrind.sh                   all of them (release build; about 1 min of valgrind)
#   bash .ci/valgrind.sh fmi2_state fmpy   only these
#
# CABLECUT_VALGRIND_PROFILE=debug runs the debug test binaries instead (no extra build if
# `cargo test` just ran, but about 10x slower under valgrind). VALGRIND_JOBS (default 2)
# binaries run at once, each with --test-threads=1. Logs go to target/valgrind/.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

if ! command -v valgrind >/dev/null 2>&1; then
    echo "error: valgrind is not installed (apt-get install valgrind)" >&2
    exit 1
fi

REQUESTED=("$@")
if [ ${#REQUESTED[@]} -eq 0 ]; then
    REQUESTED=(fmi2_conformance conformance_toy platform_vibration_conformance winch_drive_conformance fmi2_misuse fmi2_state fmi2_behaviour fmi2_abi memory_cycles proptest_ffi fmi3_conformance fmpy)
fi
TESTS=()
FMPY=0
for t in "${REQUESTED[@]}"; do
    if [ "$t" = fmpy ]; then FMPY=1; else TESTS+=("$t"); fi
done
PROFILE="${CABLECUT_VALGRIND_PROFILE:-release}"
JOBS="${VALGRIND_JOBS:-2}"
TARGET_DIR="${CARGO_TARGET_DIR:-$ROOT/target}"
LOGS="$TARGET_DIR/valgrind"
mkdir -p "$LOGS"

# Shorter runs of the tests that loop: valgrind finds a leak on the first cycle, and RSS
# under valgrind measures valgrind (memory_cycles then skips its RSS bounds).
export CABLECUT_UNDER_VALGRIND=1
export CABLECUT_MEMORY_CYCLES="${CABLECUT_MEMORY_CYCLES:-300}"
export CABLECUT_MEMORY_STEPS="${CABLECUT_MEMORY_STEPS:-3000}"
export PROPTEST_CASES="${PROPTEST_CASES:-24}"
export RUST_BACKTRACE=0

VG=(valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect
    --show-leak-kinds=definite,indirect)
echo "valgrind: $(valgrind --version); profile $PROFILE; $JOBS at a time"
failed=0

# --- The test binaries ----------------------------------------------------------------
BINARIES=()
if [ ${#TESTS[@]} -gt 0 ]; then
    args=(--no-run --message-format=json)
    [ "$PROFILE" = release ] && args+=(--release)
    for t in "${TESTS[@]}"; do
        args+=(--test "$t")
    done
    cargo test "${args[@]}" >"$LOGS/build.json"
    # "name executable" for each test binary built.
    mapfile -t BINARIES < <(python3 -c '
import json, sys
for line in open(sys.argv[1]):
    try:
        m = json.loads(line)
    except ValueError:
        continue
    if m.get("reason") == "compiler-artifact" and m.get("executable") and "test" in m["target"]["kind"]:
        print(m["target"]["name"], m["executable"])
' "$LOGS/build.json")
    if [ ${#BINARIES[@]} -ne ${#TESTS[@]} ]; then
        echo "error: expected ${#TESTS[@]} test binaries, cargo built ${#BINARIES[@]}: ${BINARIES[*]}" >&2
        exit 1
    fi
fi

run_one() {
    local name=$1 exe=$2 t0=$SECONDS rc=0
    "${VG[@]}" --log-file="$LOGS/$name.valgrind" "$exe" --test-threads=1 >"$LOGS/$name.out" 2>&1 || rc=$?
    echo "$rc $((SECONDS - t0))" >"$LOGS/$name.rc"
}

pids=()
for entry in "${BINARIES[@]}"; do
    read -r name exe <<<"$entry"
    rm -f "$LOGS/$name.rc"
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do
        wait -n || true
    done
    run_one "$name" "$exe" &
    pids+=($!)
done
if [ ${#pids[@]} -gt 0 ]; then
    wait "${pids[@]}" || true
fi

for entry in "${BINARIES[@]}"; do
    read -r name _ <<<"$entry"
    read -r rc secs <"$LOGS/$name.rc"
    summary=$(grep -h "ERROR SUMMARY" "$LOGS/$name.valgrind" | tail -n 1 | sed 's/^==[0-9]*== //')
    result=$(grep -h "^test result" "$LOGS/$name.out" | tail -n 1)
    printf '%-16s %4ss  exit %s  %s  [%s]\n' "$name" "$secs" "$rc" "$result" "$summary"
    if [ "$rc" -ne 0 ]; then
        failed=1
        echo "---- $name: test output (tail)"
        tail -n 40 "$LOGS/$name.out"
        echo "---- $name: valgrind"
        grep -v "^==[0-9]*== *$" "$LOGS/$name.valgrind" | tail -n 80
    fi
done

# --- The FMPy host path ---------------------------------------------------------------
PY="${CABLECUT_VALGRIND_PYTHON:-$ROOT/tests/hosts/.venv/bin/python}"
FMU="${CABLECUT_FMU:-$TARGET_DIR/fmu/CableCut.fmu}"
FMPY_RAN=0
if [ "$FMPY" -eq 1 ]; then
    if [ -x "$PY" ] && [ -f "$FMU" ] && "$PY" -c 'import fmpy' 2>/dev/null; then
        FMPY_RAN=1
        t0=$SECONDS
        cat >"$LOGS/fmpy_host.py" <<'PY'
import sys
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

fmu = sys.argv[1]
md = read_model_description(fmu)
vr = {v.name: v.valueReference for v in md.modelVariables}
s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="valgrind")
s.instantiate(loggingOn=True)
s.setupExperiment(startTime=0.0)
s.enterInitializationMode()
s.exitInitializationMode()
t = 0.0
for k in range(400):
    s.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
    t += 0.01
    s.getReal([vr["wire[1].tension"], vr["wire[2].tension"], vr["tensions.peak"]])
    s.getBoolean([vr["tensions.feasible"]])
state = s.getFMUstate()
data = s.serializeFMUstate(state)
restored = s.deSerializeFMUstate(data)
s.setFMUstate(restored)
s.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
s.freeFMUstate(state)
s.freeFMUstate(restored)
s.terminate()
s.freeInstance()
print("fmpy host: 401 steps and a state round trip of", len(data), "bytes")
PY
        rc=0
        PYTHONMALLOC=malloc valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect \
            --show-leak-kinds=definite,indirect --num-callers=50 --log-file="$LOGS/fmpy.valgrind" \
            "$PY" "$LOGS/fmpy_host.py" "$FMU" >"$LOGS/fmpy.out" 2>&1 || rc=$?
        # Error and leak records (blank-line separated) with a frame in the FMU's library.
        ours=$(python3 -c '
import re, sys
records = re.split(r"\n==\d+== ?\n", open(sys.argv[1]).read())
kinds = r"Invalid|uninitialised|lost in loss|Mismatched|overlap|free\(\)"
ours = r"CableCut|cablecut|\bfmi2[A-Z]\w* \("  # the library, its crate, or an export
bad = [r for r in records if re.search(ours, r) and re.search(kinds, r)]
print(len(bad))
for r in bad[:5]:
    print(r, file=sys.stderr)
' "$LOGS/fmpy.valgrind")
        total=$(grep -h "ERROR SUMMARY" "$LOGS/fmpy.valgrind" | tail -n 1 | sed 's/^==[0-9]*== //')
        printf '%-16s %4ss  exit %s  %s  [%s, %s of them in the FMU]\n' fmpy $((SECONDS - t0)) "$rc" \
            "$(tail -n 1 "$LOGS/fmpy.out")" "$total" "$ours"
        if [ "$rc" -ne 0 ] || [ "$ours" != 0 ]; then
            failed=1
            echo "---- fmpy: output (tail)"
            tail -n 20 "$LOGS/fmpy.out"
        fi
    else
        echo "fmpy: skipped (no $PY with fmpy, or no $FMU)"
    fi
fi

if [ "$failed" -ne 0 ]; then
    echo "error: valgrind found errors or a test failed (logs in $LOGS)" >&2
    exit 1
fi
what="${#BINARIES[@]} test binaries"
[ "$FMPY_RAN" -eq 1 ] && what="$what and the FMPy host"
echo "valgrind: $what: no invalid access, no definite or indirect leak"
