#!/usr/bin/env python3
"""Prints the BENCHMARKS.md figures from criterion's results (target/criterion/*/new/estimates.json).

    python3 benches/report.py [CRITERION_DIR]

Every figure is criterion's median with its 95 % bootstrap confidence interval and the median
absolute deviation (MAD) of the samples. Ratios are of medians from the same run.
"""
import json
import os
import sys

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "target", "criterion")


def est(path):
    """(median, lo, hi, mad) in ns, or None."""
    f = os.path.join(ROOT, path, "new", "estimates.json")
    try:
        e = json.load(open(f))
    except OSError:
        return None
    m = e["median"]
    return (m["point_estimate"], m["confidence_interval"]["lower_bound"], m["confidence_interval"]["upper_bound"], e["median_abs_dev"]["point_estimate"])


def fmt_ns(x):
    if x >= 1e9:
        return f"{x / 1e9:.3f} s"
    if x >= 1e6:
        return f"{x / 1e6:.3f} ms"
    if x >= 1e3:
        return f"{x / 1e3:.2f} µs"
    return f"{x:.1f} ns"


def cell(e, per=1):
    if e is None:
        return "—"
    m, lo, hi, mad = (v / per for v in e)
    return f"{fmt_ns(m)} [{fmt_ns(lo)}, {fmt_ns(hi)}] ±{fmt_ns(mad)}"


def ratio(a, b):
    return f"{a[0] / b[0]:.1f}×" if a and b else "—"


def verdict(ok):
    return "**met**" if ok else "**not met**"


def main():
    print("## Tension solve (time per solve; median [95 % CI] ±MAD)\n")
    print("| wires | ours | transcription (DMatrix) | Clarabel, reused solver | Clarabel, new solver | transcription / ours | Clarabel reused / ours | Clarabel new / ours |")
    print("|---|---|---|---|---|---|---|---|")
    t = {}
    for n in (4, 6, 8):
        g = f"tensions_n{n}"
        o, tr, cr, cn = (est(f"{g}/{k}") for k in ("ours", "transcription_dmatrix", "clarabel_reused", "clarabel_new"))
        t[n] = (o, tr, cr, cn)
        print(f"| {n} | {cell(o)} | {cell(tr)} | {cell(cr)} | {cell(cn)} | {ratio(tr, o)} | {ratio(cr, o)} | {ratio(cn, o)} |")
    print("\nScaling of ours with n (median, relative to n = 4): " + ", ".join(
        f"n = {n}: {t[n][0][0] / t[4][0][0]:.1f}×" for n in (6, 8) if t[n][0] and t[4][0]))

    print("\n## One step at Δt = 1 ms (time per step; median [95 % CI] ±MAD)\n")
    rows = [
        ("model/cut", "model: evaluate + commit, cutting"),
        ("model/nocut", "model: evaluate + commit, approach (no cut)"),
        ("fmi_src0_dostep/cut", "fmi2DoStep, path.source = 0, cutting"),
        ("fmi_src0_dostep/nocut", "fmi2DoStep, path.source = 0, approach"),
        ("fmi_src0_dostep_get/cut", "fmi2DoStep + GetReal(8) + GetBoolean, path.source = 0, cutting"),
        ("fmi_src1_set_dostep_get/cut", "SetReal(10) + fmi2DoStep + GetReal(8) + GetBoolean, path.source = 1, cutting"),
        ("fmi_src1_set_dostep_get/nocut", "the same, approach"),
    ]
    s = {k: est("step/" + k.replace("/", "_")) for k, _ in rows}
    model = s["model/cut"]
    print("| what | time | / model step (cutting) |")
    print("|---|---|---|")
    for k, label in rows:
        print(f"| {label} | {cell(s[k])} | {ratio(s[k], model)} |")

    print("\n## Scenario through the FMU's C functions (per run; per step = (run − setup) / steps)\n")
    sc = [("setup_only", 0), ("paper_10s_1e4", 10_000), ("paper_100s_1e5", 100_000), ("paper_1000s_1e6", 1_000_000)]
    e = {k: est("scenario/" + k) for k, _ in sc}
    setup = e["setup_only"]
    print("| run | steps | time per run | time per step | faster than real time |")
    print("|---|---|---|---|---|")
    for k, n in sc:
        if n == 0:
            print(f"| {k} | 0 | {cell(e[k])} | — | — |")
            continue
        per = (e[k][0] - (setup[0] if setup else 0)) / n if e[k] else None
        rt = f"{n * 1e6 / e[k][0]:.0f}×" if e[k] else "—"  # n ms simulated / run time in ns
        print(f"| {k} | {n:,} | {cell(e[k])} | {fmt_ns(per) if per else '—'} | {rt} |")
    two = est("scenario/paper_10s_two_threads")
    if two and e["paper_10s_1e4"]:
        print(f"\nTwo paper runs at once on two threads (one instance each): {cell(two)} per pair "
              f"= {two[0] / e['paper_10s_1e4'][0]:.2f}× one run alone, i.e. {2 * e['paper_10s_1e4'][0] / two[0]:.2f}× the throughput.")

    print("\n## Targets (issue 4)\n")
    o4, _, cr4, cn4 = t[4]
    if o4 and cr4 and cn4:
        best = min(cr4[0], cn4[0])
        print(f"- 4-wire solve ≥ 100× faster than Clarabel: {best / o4[0]:.0f}× against the faster Clarabel variant → {verdict(best / o4[0] >= 100)}")
    if model:
        print(f"- model step < 250 ns: {fmt_ns(model[0])} (cutting) → {verdict(model[0] < 250)}")
    full = s["fmi_src1_set_dostep_get/cut"]
    if full and model:
        r = full[0] / model[0]
        print(f"- fmi2DoStep + Set/Get ≤ 2× model step: {r:.2f}× (path.source = 1, inputs set each step) → {verdict(r <= 2)}")
    g0 = s["fmi_src0_dostep_get/cut"]
    if g0 and model:
        print(f"  (path.source = 0, DoStep + Get: {g0[0] / model[0]:.2f}×)")
    if e["paper_10s_1e4"]:
        m = e["paper_10s_1e4"][0]
        print(f"- 10,001-step scenario < 5 ms: {fmt_ns(m)} ({10_000 * 1e6 / m:.0f}× real time) → {verdict(m < 5e6)}")


if __name__ == "__main__":
    main()
