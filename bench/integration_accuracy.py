"""Compares study.csv files of the reproduction's grid at several physics steps with the first
(the reference): per plant and measure, how many (cell, repetition, revolution) RMSEs are within
0.5 % or 0.01 mm / 0.01 N (the larger) of the reference, and the largest differences.
Usage: python3 bench/integration_accuracy.py OUT PREFIX REF DT..."""

import collections
import csv
import sys


def load(path):
    rows = {}
    for r in csv.DictReader(open(path)):
        key = tuple(r[k] for k in ("condition.plant", "condition.constrained", "condition.controller",
                                   "condition.nullspace", "condition.weighting", "replicate", "revolution"))
        v = r["rmse_position_mm"] or r["rmse_force_n"]
        rows[key] = (float(v) if v else None, "mm" if r["rmse_position_mm"] else "N")
    return rows


out, prefix, ref_dt, *dts = sys.argv[1:]
ref = load(f"{out}/{prefix}_{ref_dt}/study.csv")
print(f"\n{prefix}: against RK4 at {ref_dt} s")
print("| physics_dt | plant | measure | within | largest rel. | largest abs. | no value |")
print("|---|---|---|---|---|---|---|")
for dt in dts:
    d = load(f"{out}/{prefix}_{dt}/study.csv")
    stats = collections.defaultdict(lambda: [0, 0, 0.0, 0.0, 0])
    for k, (v, unit) in ref.items():
        w = d.get(k, (None, unit))[0]
        s = stats[(k[0], unit)]
        if v is None or w is None:
            s[4] += 1
            continue
        a = abs(w - v)
        s[0] += 1
        s[1] += a <= max(0.005 * abs(v), 0.01)
        s[2] = max(s[2], a / abs(v) if v else 0.0)
        s[3] = max(s[3], a)
    for (plant, unit), s in sorted(stats.items()):
        print(f"| {dt} | {plant} | {unit} | {s[1]}/{s[0]} | {100 * s[2]:.2f} % | {s[3]:.4f} {unit} | {s[4]} |")
