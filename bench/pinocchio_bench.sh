#!/usr/bin/env bash
# Builds and runs bench/pinocchio_bench.cpp against the headers and libraries of the `pin` wheel
# (pip install pin cmeel-eigen cmeel-urdfdom-headers).
# Usage: bash bench/pinocchio_bench.sh [URDF FRAME]   (default: the iiwa7 and its tool frame)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
prefix=$(python3 -c "import site; print(site.getsitepackages()[0])")/cmeel.prefix
out=${TMPDIR:-/tmp}/pinocchio_bench
# Rebuild only when the source changed (the header-only build takes minutes).
[ "$out" -nt "$here/pinocchio_bench.cpp" ] || g++ -O3 -DNDEBUG -std=c++17 -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 -DPINOCCHIO_WITH_URDFDOM -DPINOCCHIO_URDFDOM_HEADERS_MAJOR_VERSION=3 -DPINOCCHIO_URDFDOM_HEADERS_MINOR_VERSION=0 -DPINOCCHIO_URDFDOM_HEADERS_PATCH_VERSION=0 "$here/pinocchio_bench.cpp" -o "$out" \
  -I"$prefix/include" -I"$prefix/include/eigen3" -I"$prefix/include/urdfdom_headers" -I"$prefix/include/urdfdom" \
  -L"$prefix/lib" -Wl,-rpath,"$prefix/lib" \
  -lpinocchio_parsers -lpinocchio_default -lurdfdom_model -lboost_filesystem -lboost_serialization 2>&1 | grep -v warning || true
if [ $# -ge 1 ]; then "$out" "$@"; else "$out" "$here/../crates/rbd/models/iiwa7.urdf" tool; fi
