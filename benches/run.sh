#!/usr/bin/env bash
# Runs every benchmark of issue 4 and prints the figures of BENCHMARKS.md.
#
#   benches/run.sh              # checks, then the three criterion benches, then the table
#   benches/run.sh --profile    # also callgrind profiles of one model step and one fmi2DoStep
#   benches/run.sh --profile-only  # only the callgrind profiles
#   benches/run.sh --report     # only re-print the table from target/criterion
#
# Benches run one after another (2-core machine), with modest measurement times; override with
# MEASURE=seconds WARMUP=seconds. Logs go to target/bench-logs/.
set -euo pipefail
cd "$(dirname "$0")/.."

MEASURE=${MEASURE:-3}
WARMUP=${WARMUP:-1}
LOGS=target/bench-logs
mkdir -p "$LOGS"
PROFILE=0
BENCH=1
case "${1:-}" in
  --profile) PROFILE=1 ;;
  --profile-only) PROFILE=1; BENCH=0 ;;
  --report) python3 benches/report.py; exit 0 ;;
  "") ;;
  *) echo "usage: $0 [--profile|--profile-only|--report]" >&2; exit 2 ;;
esac

echo "== machine"
lscpu | grep -E '^(Model name|CPU\(s\)|Thread|Core|Socket)' || true
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)   rustc: $(rustc --version)"
# The tree being measured: HEAD, and whether src/ differs from it (others may edit src/ while
# this runs, so it is printed again before every bench).
tree() {
  echo "tree: $(git rev-parse --short HEAD 2>/dev/null || echo '?')$(git diff --quiet HEAD -- src 2>/dev/null || echo " + uncommitted src/ changes (diff sha1 $(git diff HEAD -- src | sha1sum | cut -c1-10))")"
}
tree

if [ "$BENCH" = 1 ]; then
echo
echo "== agreement, allocations, memory (release tests)"
cargo test --release --test bench_agreement --test alloc --test memory -- --nocapture 2>&1 \
  | tee "$LOGS/tests.log" | grep -E '^(n = |test |test result)|steps: VmHWM' || { echo "tests failed, see $LOGS/tests.log"; exit 1; }

for b in tensions step scenario; do
  echo
  echo "== cargo bench --bench $b -- --measurement-time $MEASURE --warm-up-time $WARMUP"
  echo "$(tree)   load: $(cut -d' ' -f1-3 /proc/loadavg)"
  cargo bench --bench "$b" -- --measurement-time "$MEASURE" --warm-up-time "$WARMUP" 2>&1 \
    | tee "$LOGS/$b.log" | grep -E '^(agreement|memory|windows|paired)|time:|^[a-z_0-9/]+$' || true
  grep -q 'panicked' "$LOGS/$b.log" && { echo "bench $b panicked, see $LOGS/$b.log"; exit 1; }
done
fi

if [ "$PROFILE" = 1 ]; then
  command -v valgrind >/dev/null || { echo "valgrind not found"; exit 1; }
  BIN=$(cargo bench --bench step --no-run --message-format=json 2>/dev/null \
    | python3 -c 'import json,sys
for l in sys.stdin:
    m = json.loads(l)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "step" and m.get("executable"): print(m["executable"])' | tail -1)
  for spec in "model_cut|step/model/cut|step::ModelRun::run|model_step@ModelRun::run" \
              "fmi_src0_get|step/fmi_src0_dostep_get/cut|step::FmuRun::run|fmi2DoStep@FmuRun::run" \
              "fmi_src1|step/fmi_src1_set_dostep_get/cut|step::FmuRun::run|fmi2DoStep@FmuRun::run"; do
    IFS="|" read -r name filter toggle stepfn <<<"$spec"
    out="$LOGS/callgrind.$name.out"
    echo
    echo "== callgrind: $filter (collecting inside $toggle; steps = calls $stepfn)"
    tree
    CABLECUT_PAIRED_ROUNDS=0 valgrind --tool=callgrind --callgrind-out-file="$out" --toggle-collect="$toggle" \
      "$BIN" --bench --profile-time 3 "$filter" >"$LOGS/callgrind.$name.log" 2>&1
    python3 benches/callgrind_summary.py "$out" "$stepfn" 12 | tee "$LOGS/callgrind.$name.txt"
  done
fi

if [ "$BENCH" = 1 ]; then
  echo
  python3 benches/report.py | tee "$LOGS/report.md"
fi
