#!/usr/bin/env bash
# The reproduction's grid (studies/hermus2021.toml) at several physics steps, against RK4 at
# 0.25 ms: per cell and revolution, whether each RMSE is within 0.5 % or 0.01 mm / 0.01 N (the
# larger) of the reference. Twice: the full plants, and the hardware-like plant without its
# per-step noise (torque ripple, slow disturbance, encoder and InMotion sensor noise), which
# separates integration error from a different noise realisation.
# Usage: bash bench/integration_accuracy.sh [OUT]   (≈ 6 min on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/integration_accuracy}
mkdir -p "$out"
cargo build --release -p redundancy -q
exe=target/release/redundancy
quiet='"plant.torque_noise_std" = 0.0\n"plant.disturbance_std" = 0.0\n"plant.position_noise_std" = 0.0\n"plant.velocity_noise_std" = 0.0\n"environment.sensors.position_std" = 0.0\n"environment.sensors.force_std" = 0.0\n'
for dt in 0.00025 0.001 0.0025 0.005; do
  sed "s/^\[factors\]/[set]\n\"physics_dt\" = $dt\n\n[factors]/" studies/hermus2021.toml >"$out/full_$dt.toml"
  "$exe" study "$out/full_$dt.toml" --out "$out/full_$dt" | tail -1
done
for dt in 0.00025 0.001 0.0025; do
  sed "s/^\[factors\]/[set]\n\"physics_dt\" = $dt\n$quiet\n[factors]/; s/^\"condition.plant\" = .*/\"condition.plant\" = [\"hardware\"]/; s/^replicates = 2/replicates = 1/" \
    studies/hermus2021.toml >"$out/quiet_$dt.toml"
  "$exe" study "$out/quiet_$dt.toml" --out "$out/quiet_$dt" | tail -1
done
python3 bench/integration_accuracy.py "$out" full 0.00025 0.001 0.0025 0.005
python3 bench/integration_accuracy.py "$out" quiet 0.00025 0.001 0.0025
