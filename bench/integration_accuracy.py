"""Compares the study.csv files of the reproduction's grid run at several integrations with a
reference, per plant and measure: how many (cell, repetition, revolution) RMSEs are within
0.5 % or 0.01 mm / 0.01 N (the larger) of the reference, and the largest differences. With
PERTURBED (the reference's integration with the handle's mass changed by 5e-8), revolutions
that the perturbation alone moves beyond the tolerance are "sensitive": no integration can be
held to the tolerance there, and they are counted apart (the largest difference there is shown
beside the perturbation's own).
Usage: python3 bench/integration_accuracy.py OUT REF PERTURBED NAME..., each a directory
OUT/NAME with study.csv (and OUT/NAME.log with the study's "in T s" line)."""

import collections
import csv
import re
import sys


def load(path):
    rows = {}
    for r in csv.DictReader(open(path)):
        key = tuple(r[k] for k in ("condition.plant", "condition.constrained", "condition.controller",
                                   "condition.nullspace", "condition.weighting", "replicate", "revolution"))
        v = r["rmse_position_mm"] or r["rmse_force_n"]
        rows[key] = (float(v) if v else None, "mm" if r["rmse_position_mm"] else "N")
    return rows


def wall(out, name):
    try:
        m = re.search(r"in ([0-9.]+) s", open(f"{out}/{name}.log").read())
        return f"{m.group(1)} s" if m else "?"
    except OSError:
        return "?"


def within(a, b):
    return abs(a - b) <= max(0.005 * abs(b), 0.01)


out, ref_name, perturbed_name, *names = sys.argv[1:]
ref = load(f"{out}/{ref_name}/study.csv")
perturbed = load(f"{out}/{perturbed_name}/study.csv")
sensitive = {k for k, (v, _) in ref.items()
             if v is not None and k in perturbed and perturbed[k][0] is not None
             and not within(perturbed[k][0], v)}
print(f"\nagainst {ref_name}; sensitive: moved beyond the tolerance by {perturbed_name}")
print("| integration | study wall (2 cores) | plant | measure | within (not sensitive) | largest rel. | largest abs. | sensitive: largest abs. (perturbation's) | failed |")
print("|---|---|---|---|---|---|---|---|---|")
for name in names:
    d = load(f"{out}/{name}/study.csv")
    stats = collections.defaultdict(lambda: [0, 0, 0.0, 0.0, 0.0, 0.0, 0])
    for k, (v, unit) in ref.items():
        w = d.get(k, (None, unit))[0]
        s = stats[(k[0], unit)]
        if v is None or w is None:
            s[6] += 1
            continue
        a = abs(w - v)
        if k in sensitive:
            s[4] = max(s[4], a)
            s[5] = max(s[5], abs(perturbed[k][0] - v))
            continue
        s[0] += 1
        s[1] += within(w, v)
        s[2] = max(s[2], a / abs(v) if v else 0.0)
        s[3] = max(s[3], a)
    for (plant, unit), s in sorted(stats.items()):
        sens = f"{s[4]:.4f} ({s[5]:.4f}) {unit}" if s[5] > 0 else "none"
        print(f"| {name} | {wall(out, name)} | {plant} | {unit} | {s[1]}/{s[0]} | {100 * s[2]:.2f} % | {s[3]:.4f} {unit} | {sens} | {s[6]} |")
