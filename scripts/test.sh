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
