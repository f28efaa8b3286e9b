#!/usr/bin/env python3
"""Compare two simulation results column by column, sample by sample.

    compare_results.py A B TOLERANCE [--subset] [--column-scale]

A and B are CSV (fmi-sim's `-o` output, comma-separated) or TSV (fmu_trace's output) files
with a header line of column names and one line per sample. Without --subset both must have
the same columns in the same order; with --subset every column of B must be a column of A
(fmu_trace writes only the Real outputs, fmi-sim every output). Both must have the same
number of samples.

A value that parses as a float in both files agrees when |a - b| <= TOLERANCE * max(|a|,
|b|, 1e-300) (pointwise relative, as `fmu_trace compare`); with --column-scale, when
|a - b| <= TOLERANCE * max(|a|, |b|, peak), peak the column's largest magnitude in either
file (relative to the column's scale: a last-bit difference carried through an integration
is not magnified where the signal crosses zero). Equal values (both zero, both the same
infinity, both NaN) always agree. Any other value (a String output, a Boolean's true/false)
must be the same text. Prints the number of values compared, how many are identical, and
the largest difference by both measures with where it occurred; exits 1 on any disagreement
or on different shapes.
"""

import csv
import math
import sys


def read(path):
    with open(path, newline="") as f:
        first = f.readline()
        f.seek(0)
        delimiter = "\t" if "\t" in first else ","
        rows = list(csv.reader(f, delimiter=delimiter))
    if not rows:
        sys.exit(f"error: {path} is empty")
    header, samples = rows[0], rows[1:]
    for i, r in enumerate(samples):
        if len(r) != len(header):
            sys.exit(f"error: {path} line {i + 2} has {len(r)} fields, the header {len(header)}")
    return header, samples


def as_float(s):
    try:
        return float(s)
    except ValueError:
        return None


def main(argv):
    subset, column_scale = "--subset" in argv, "--column-scale" in argv
    args = [a for a in argv if a not in ("--subset", "--column-scale")]
    if len(args) != 3:
        sys.exit(__doc__)
    a_path, b_path, tol = args[0], args[1], float(args[2])
    ha, ra = read(a_path)
    hb, rb = read(b_path)
    if subset:
        missing = [c for c in hb if c not in ha]
        if missing:
            sys.exit(f"error: columns of {b_path} missing from {a_path}: {missing}")
    elif ha != hb:
        diff = sorted(set(ha) ^ set(hb))
        sys.exit(f"error: {a_path} and {b_path} have different columns (differing: {diff or 'the order'})")
    if len(ra) != len(rb):
        sys.exit(f"error: {a_path} has {len(ra)} samples, {b_path} {len(rb)}")
    ia = {c: i for i, c in enumerate(ha)}
    cols = [(c, ia[c], j) for j, c in enumerate(hb)]
    peak = {}  # a column's largest finite magnitude in either file
    for name, i, j in cols:
        for xa, xb in zip(ra, rb):
            for f in (as_float(xa[i]), as_float(xb[j])):
                if f is not None and math.isfinite(f):
                    peak[name] = max(peak.get(name, 0.0), abs(f))

    values = identical = texts = 0
    worst = {"pointwise": (0.0, ""), "column-scaled": (0.0, "")}
    mismatches = []
    for line, (xa, xb) in enumerate(zip(ra, rb), start=2):
        for name, i, j in cols:
            sa, sb = xa[i], xb[j]
            values += 1
            fa, fb = as_float(sa), as_float(sb)
            if fa is None or fb is None:
                texts += 1
                if sa == sb:
                    identical += 1
                else:
                    mismatches.append(f"{name} at line {line}: {sa!r} vs {sb!r}")
                continue
            if fa == fb or (math.isnan(fa) and math.isnan(fb)):
                identical += 1
                continue
            rel = {}
            for measure, floor in (("pointwise", 1e-300), ("column-scaled", peak.get(name, 1e-300))):
                r = abs(fa - fb) / max(abs(fa), abs(fb), floor, 1e-300)
                rel[measure] = math.inf if math.isnan(r) else r
                if rel[measure] > worst[measure][0]:
                    worst[measure] = (rel[measure], f" in {name} at line {line} ({sa} vs {sb})")
            used = rel["column-scaled" if column_scale else "pointwise"]
            if used > tol:
                mismatches.append(f"{name} at line {line}: {sa} vs {sb} (pointwise {rel['pointwise']:.1e}, "
                                  f"column-scaled {rel['column-scaled']:.1e})")

    print(
        f"{a_path} vs {b_path}: {len(cols)} columns x {len(ra)} samples = {values} values "
        f"({texts} compared as text), {identical} identical"
    )
    for measure, (w, at) in worst.items():
        checked = (measure == "column-scaled") == column_scale
        print(f"  largest {measure} relative difference {w:.1e}{at}"
              f"{f' (checked against {tol:g})' if checked else ' (reported, not checked)'}")
    if mismatches:
        for m in mismatches[:20]:
            print(f"  mismatch: {m}", file=sys.stderr)
        measure = "column-scaled" if column_scale else "pointwise"
        sys.exit(f"error: {len(mismatches)} values disagree (different text, or beyond {tol:g} {measure} relative)")


if __name__ == "__main__":
    main(sys.argv[1:])
