#!/usr/bin/env bash
# Scaling with the number of joints: our algorithms (criterion, crates/rbd/benches/scaling.rs;
# one controller step, crates/control/benches/step.rs) and Pinocchio's C++
# (bench/pinocchio_bench.cpp) on the same generated chain URDFs of 7, 15, 30 and 60 joints, and
# a whole general trial on them (crates/sim/benches/chain_trial.rs).
# Writes bench/scaling.csv and the log-log plot bench/scaling.png (and .svg).
# Needs `pip install pin cmeel-eigen cmeel-urdfdom-headers`. Usage: bash bench/scaling.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/.."
tmp=${TMPDIR:-/tmp}/redundancy-scaling
mkdir -p "$tmp"
cargo build --release -p rbd --example chain_urdf >/dev/null
: > "$tmp/pinocchio.txt"
for n in 7 15 30 60; do
  ./target/release/examples/chain_urdf "$n" > "$tmp/chain$n.urdf"
  bash bench/pinocchio_bench.sh "$tmp/chain$n.urdf" tip | awk -v n="$n" 'NF == 3 && $3 == "ns" {print n, $1, $2}' >> "$tmp/pinocchio.txt"
done
# criterion's bencher format: "test chain/crba/7 ... bench: 311 ns/iter (+/- 1)"
cargo bench -p rbd --bench scaling -- --output-format bencher 2>/dev/null | grep '^test' > "$tmp/ours.txt"
cargo bench -p control --bench step -- --output-format bencher chain_step 2>/dev/null | grep '^test' >> "$tmp/ours.txt"
cargo bench -p sim --bench chain_trial -- --output-format bencher 2>/dev/null | grep '^test' >> "$tmp/ours.txt"
python3 - "$tmp" > bench/scaling.csv <<'PY'
import sys, re
tmp = sys.argv[1]
pin = {}
for line in open(f"{tmp}/pinocchio.txt"):
    n, name, ns = line.split()
    pin[(name, int(n))] = float(ns)
names = {"fk_jacobian": "fk_jacobian", "rnea": "rnea", "crba": "crba", "aba": "aba", "minv": "minv"}
# Pinocchio fills the upper triangle of M and M⁻¹ only: *_full adds the copy to a full matrix.
print("algorithm,n,redundancy_ns,pinocchio_ns,ratio,pinocchio_full_ns,ratio_full")
for line in open(f"{tmp}/ours.txt"):
    m = re.match(r"test (\S+) \.\.\. bench:\s+([\d,]+) ns/iter", line)
    if not m:
        continue
    parts = m.group(1).split("/")
    ns = float(m.group(2).replace(",", ""))
    if parts[0] == "chain" and parts[1] in names:
        name, n = parts[1], int(parts[2])
        p = pin.get((name, n))
        full = pin.get((name + "_full", n))
        tail = f",{full:g},{ns / full:.2f}" if full else ",,"
        print((f"{name},{n},{ns:g},{p:g},{ns / p:.2f}" if p else f"{name},{n},{ns:g},,") + tail)
    elif parts[0] == "chain_step":
        print(f"controller_step_{parts[1].replace('=', '')},{int(parts[2])},{ns:g},,,,")
    elif parts[0] == "chain_trial":
        print(f"trial_{parts[1]},{int(parts[2])},{ns:g},,,,")
PY
cargo run --release -q -p study --example scaling_plot -- bench/scaling.csv bench/scaling
cat bench/scaling.csv
