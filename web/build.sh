#!/usr/bin/env bash
# Bundles the replay page's script (three.js and uPlot from npm, versions pinned in
# package-lock.json) into crates/replay/assets, which the Rust crate includes: building the
# project needs no npm. `--check` rebuilds into a scratch directory and fails if the committed
# assets differ.
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund --silent
out=../crates/replay/assets
[ "${1:-}" = --check ] && out=$(mktemp -d)
npx esbuild src/replay.js --bundle --minify --format=iife --legal-comments=eof --outfile="$out/replay.js" --log-level=warning
cp node_modules/uplot/dist/uPlot.min.css "$out/uPlot.min.css"
if [ "${1:-}" = --check ]; then
  for f in replay.js uPlot.min.css; do
    cmp -s "$out/$f" "../crates/replay/assets/$f" || { echo "crates/replay/assets/$f is stale: run web/build.sh" >&2; exit 1; }
  done
  echo "replay assets match their sources"
fi
