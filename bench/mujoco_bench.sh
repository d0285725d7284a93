#!/usr/bin/env bash
# Builds and runs bench/mujoco_bench.c against the `mujoco` wheel's headers and library
# (pip install mujoco). Usage: bash bench/mujoco_bench.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
pkg=$(python3 -c "import mujoco, os; print(os.path.dirname(mujoco.__file__))")
lib=$(ls "$pkg"/libmujoco.so.* | head -n 1)
out=${TMPDIR:-/tmp}/mujoco_bench
gcc -O2 "$here/mujoco_bench.c" -o "$out" -I"$pkg/include" "$lib" -Wl,-rpath,"$pkg" -lm
"$out" "$here/../crates/rbd/models/iiwa7.urdf"
