#!/usr/bin/env bash
# Side-by-side timings for BENCHMARKS.md: Pinocchio's C++ and MuJoCo's C on the same iiwa7 URDF,
# then this project's criterion benchmarks, in one run. Needs `pip install pin cmeel-eigen
# cmeel-urdfdom-headers mujoco` for the references. Usage: bash bench/compare.sh
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== Pinocchio (C++, header-only algorithms, -O3)"
bash bench/pinocchio_bench.sh
echo "== MuJoCo (C, mj_step)"
bash bench/mujoco_bench.sh
echo "== redundancy (criterion; median estimate)"
for b in "rbd dynamics" "control step" "sim trial"; do
  set -- $b
  cargo bench -q -p "$1" --bench "$2" 2>/dev/null | grep -E "time:" -B0 | sed 's/^/  /' || true
done
