#!/usr/bin/env bash
# Scaling with the number of joints: our algorithms (criterion, crates/rbd/benches/scaling.rs)
# and Pinocchio's C++ (bench/pinocchio_bench.cpp) on the same generated chain URDFs of
# 7, 15, 30 and 60 joints. Needs `pip install pin cmeel-eigen cmeel-urdfdom-headers`.
# Usage: bash bench/scaling.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/.."
tmp=${TMPDIR:-/tmp}/redundancy-scaling
mkdir -p "$tmp"
cargo build --release -p rbd --example chain_urdf >/dev/null
for n in 7 15 30 60; do
  ./target/release/examples/chain_urdf "$n" > "$tmp/chain$n.urdf"
  echo "== Pinocchio, chain of $n joints"
  bash bench/pinocchio_bench.sh "$tmp/chain$n.urdf" tip
done
echo "== redundancy"
cargo bench -p rbd --bench scaling 2>&1 | grep -E "^chain/|time:" | paste - - | awk '{print $1, $(NF-4), $(NF-3)}'
