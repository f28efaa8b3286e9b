#!/usr/bin/env python3
"""Summarize a callgrind profile of one bench: instructions per step and where they go.

    callgrind_summary.py CALLGRIND_OUT CALLEE@CALLER [TOP]

CALLEE@CALLER names (by substrings) the function called once per step and the function that
calls it inside the profiled region (e.g. "model_step@ModelRun::run",
"fmi2DoStep@FmuRun::run"); the number of those calls is the number of steps. (Callgrind counts
calls even while collection is toggled off, so the caller is needed to leave out the steps of
the bench's setup.) Prints Ir per step, then the top functions by self cost (inlined code counted
in the function it was inlined into), then the top source lines of src/ by self cost (this is
where inlined model code shows up: dynamics.rs, kinematics.rs, ... inside evaluate).
"""
import collections
import re
import sys


def parse(path):
    names = {}  # (kind, id) -> name
    self_fn = collections.Counter()  # function -> Ir
    self_line = collections.Counter()  # (file, line) -> Ir
    calls = collections.Counter()  # callee -> calls
    edges = collections.Counter()  # (caller, callee) -> calls
    total = 0
    fn = None
    file = None  # file of the current cost lines (fl/fi/fe)
    pending_call = None
    skip_next_cost = False
    subpos_line = 0

    def resolve(kind, text):
        m = re.match(r"\((\d+)\)(?: (.*))?", text)
        if not m:
            return text
        key = (kind, m.group(1))
        if m.group(2) is not None:
            names[key] = m.group(2)
        return names.get(key, "?")

    with open(path, errors="replace") as f:
        for raw in f:
            line = raw.rstrip("\n")
            if not line:
                continue
            if line.startswith("fl="):
                file = resolve("fl", line[3:])
                continue
            if line.startswith(("fi=", "fe=")):
                file = resolve("fl", line[3:])
                continue
            if line.startswith("fn="):
                fn = resolve("fn", line[3:])
                continue
            if line.startswith("cfn="):
                pending_call = resolve("fn", line[4:])
                continue
            if line.startswith(("cfl=", "cfi=", "cob=", "ob=")):
                if line.startswith(("cfl=", "cfi=")):
                    resolve("fl", line[4:])
                elif line.startswith("cob="):
                    resolve("ob", line[4:])
                else:
                    resolve("ob", line[3:])
                continue
            if line.startswith("calls="):
                n = int(line[6:].split()[0])
                calls[pending_call] += n
                edges[(fn, pending_call)] += n
                skip_next_cost = True  # the next cost line is the inclusive cost of the call
                continue
            if line[0].isdigit() or line[0] in "+-*":
                parts = line.split()
                pos = parts[0]
                if pos.startswith("+"):
                    subpos_line += int(pos[1:])
                elif pos.startswith("-"):
                    subpos_line -= int(pos[1:])
                elif pos == "*":
                    pass
                else:
                    subpos_line = int(pos)
                if skip_next_cost:
                    skip_next_cost = False
                    continue
                ir = int(parts[1]) if len(parts) > 1 else 0
                total += ir
                self_fn[fn] += ir
                self_line[(file, subpos_line)] += ir
    return total, self_fn, self_line, calls, edges


def short(name, width=90):
    name = re.sub(r"\[.*\]$", "", name).strip()
    return name if len(name) <= width else name[: width - 1] + "…"


def main():
    path, step_fn = sys.argv[1], sys.argv[2]
    top = int(sys.argv[3]) if len(sys.argv) > 3 else 15
    total, self_fn, self_line, calls, edges = parse(path)
    callee, _, caller = step_fn.partition("@")
    steps = sum(c for (a, b), c in edges.items() if b and callee in b and a and caller in a)
    print(f"profile {path}: {total:,} Ir collected, {steps:,} calls of *{callee}* from *{caller}*", end="")
    if steps:
        print(f" -> {total / steps:,.0f} Ir per step")
    else:
        print()
    print(f"\ntop {top} functions by self Ir (inlined code counted in its caller; calls/step counts all calls made to it, setup included):")
    for name, ir in self_fn.most_common(top):
        per = f"{ir / steps:8.1f} Ir/step {calls.get(name, 0) / steps:6.2f} calls/step" if steps else ""
        print(f"  {100 * ir / total:5.1f}%  {per}  {short(name or '?')}")
    print(f"\ntop {top} source lines in src/ by self Ir:")
    src = [(k, v) for k, v in self_line.items() if k[0] and "/src/" not in k[0].split("main/")[0] and k[0].startswith(("src/", "./src/", "/work/main/src/"))]
    src.sort(key=lambda kv: -kv[1])
    for (file, ln), ir in src[:top]:
        per = f"{ir / steps:8.1f} Ir/step" if steps else ""
        print(f"  {100 * ir / total:5.1f}%  {per}  {file}:{ln}")
    by_file = collections.Counter()
    for (file, _), ir in self_line.items():
        by_file[file] += ir
    print("\nself Ir by source file (inlined code counted where it is written):")
    for file, ir in by_file.most_common(top):
        per = f"{ir / steps:8.1f} Ir/step" if steps else ""
        print(f"  {100 * ir / total:5.1f}%  {per}  {short(file or '?', 100)}")


if __name__ == "__main__":
    main()
