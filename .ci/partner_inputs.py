#!/usr/bin/env python3
"""Input files for the partner FMUs from a CableCut result, wired as the test bench wires them.

    partner_inputs.py CABLECUT_CSV OSP_SYSTEM_STRUCTURE OUT_DIR

Reads fmi-sim's CSV of CableCut (a `time` column and every output) and the test bench's
OspSystemStructure.xml, and writes OUT_DIR/<partner>.inputs.csv for every simulator that
CableCut feeds: a `time` column and one column per connected input, named as the partner's
input and holding CableCut's output values as written (the text is copied, not reformatted).
This drives each partner open loop with CableCut's trajectories (the feedback, e.g. the
drives' torque back into CableCut, is not closed), for `fmi-sim -i`.

One substitution: the bench feeds PlatformVibration's excitation from CableCut's
wrench.unbalanced.*, which is identically zero in the paper scenario (the tensions balance
the wrench) and would leave the model at rest; the files take the cutting wrench cut.wrench.*
instead, so the vibration model is actually excited. Each substitution is printed.
"""

import csv
import os
import sys
import xml.etree.ElementTree as ET

SUBSTITUTE = {f"wrench.unbalanced.{c}": f"cut.wrench.{c}" for c in ("Fx", "Fy", "Mz")}
NS = {"osp": "http://opensimulationplatform.com/MSMI/OSPSystemStructure"}


def main(cablecut_csv, osp, out_dir):
    with open(cablecut_csv, newline="") as f:
        rows = list(csv.reader(f))
    header, samples = rows[0], rows[1:]
    column = {name: i for i, name in enumerate(header)}
    inputs = {}  # partner -> [(its input, CableCut's output)]
    for conn in ET.parse(osp).getroot().iterfind("osp:Connections/osp:VariableConnection", NS):
        (src, dst) = conn.iterfind("osp:Variable", NS)
        if src.get("simulator") == "CableCut" and dst.get("simulator") != "CableCut":
            out = src.get("name")
            if out in SUBSTITUTE:
                print(f"{dst.get('simulator')}.{dst.get('name')}: CableCut's {SUBSTITUTE[out]}, not {out}")
                out = SUBSTITUTE[out]
            inputs.setdefault(dst.get("simulator"), []).append((dst.get("name"), out))
    if not inputs:
        sys.exit(f"error: {osp} connects no CableCut output to another simulator")
    os.makedirs(out_dir, exist_ok=True)
    for partner, pairs in inputs.items():
        missing = [out for _, out in pairs if out not in column]
        if missing:
            sys.exit(f"error: {cablecut_csv} has no column {missing}")
        path = os.path.join(out_dir, f"{partner}.inputs.csv")
        with open(path, "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["time"] + [inp for inp, _ in pairs])
            for r in samples:
                w.writerow([r[column["time"]]] + [r[column[out]] for _, out in pairs])
        print(f"{path}: {len(pairs)} inputs from CableCut x {len(samples)} samples")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
