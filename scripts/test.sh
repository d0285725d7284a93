#!/usr/bin/env bash
# Every test: the Rust workspace, then the Python package in a fresh virtual environment that
# installs it as python/README.md says (pip install "./python[test]": maturin, numpy, pytest,
# pandas, matplotlib, ray from PyPI).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --workspace --release
venv="$(mktemp -d)/venv"
python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check "./python[test]"
"$venv/bin/pytest" -q python/tests
# The replay page in a real browser: Debian's chromium (apt-get install chromium; .ci/run
# installs it), driven by playwright-core from web/package-lock.json. The bundle committed in
# crates/replay/assets must be what web/build.sh makes from the pinned sources.
bash web/build.sh --check
pages="$(mktemp -d)"
cargo run --release -q -p replay --example pages "$pages"
# The passivity study (docs/passivity.md): its stability map and report, no trial failed.
cargo run --release -q -- study studies/passivity.toml --out "$pages/passivity" 2>&1 | tee "$pages/passivity.log"
grep -q "576 of 576 trials.*; 0 failed)" "$pages/passivity.log"
grep -q "0 diverged" "$pages/passivity/stability.md"
test -s "$pages/passivity/stability.png"
# A study's and a reproduction's pages (both plants: the report's every kind of link).
cargo run --release -q -- study examples/studies/panda-weighting.toml --html --out "$pages/study" >/dev/null
cargo run --release -q -- reproduce --quick --replicates 1 --html --out "$pages/reproduce" >/dev/null
# An arm with meshes: example-robot-data's Panda, its STL and COLLADA files from the fixtures.
cargo run --release -q -- run --model fixtures/rbd/panda_fingers.urdf --duration 2 --html \
  --package-path fixtures/meshes --out "$pages/meshed" >/dev/null
node web/test/replay.test.mjs "$pages/replay.html" "$pages/empty.html" "$pages/shots" \
  "$pages/study/replays/index.html" "$pages/reproduce/replays/index.html" "$pages/reproduce/report.md" \
  "$pages/meshed/replay.html"
# Every arm of example-robot-data (PyPI, its published URDFs and meshes) through `run --model`
# with the defaults: ideal and hardware-like plants, W = 0 and W = I, none may fail; each W = I
# page with its meshes opens in chromium without a console error.
bash bench/example_robot_data.sh
