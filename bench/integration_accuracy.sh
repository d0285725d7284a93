#!/usr/bin/env bash
# The reproduction's grid (studies/hermus2021.toml) at several integrations, against a
# converged reference (Dormand–Prince at a tolerance of 1e-10; the ideal plant against 1e-8):
# per cell, repetition and revolution, whether each RMSE is within 0.5 % or 0.01 mm / 0.01 N
# (the larger). A run with the handle's mass changed by 5e-8 marks the revolutions that are
# sensitive to any perturbation (no integration can be held to the tolerance there). The
# plant's noise is drawn once per control period, so every integration sees one realisation.
# Usage: bash bench/integration_accuracy.sh [OUT]   (≈ 15 min on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/integration_accuracy}
mkdir -p "$out"
cargo build --release -p redundancy -q
exe=target/release/redundancy
grid() { # NAME PLANTS SET-LINES
  sed "s/^\[factors\]/[set]\n$3\n[factors]/; s/^\"condition.plant\" = .*/\"condition.plant\" = $2/" \
    studies/hermus2021.toml >"$out/$1.toml"
  "$exe" study "$out/$1.toml" --out "$out/$1" | tail -1 | tee "$out/$1.log"
}
both='["ideal", "hardware"]'
hw='["hardware"]'
dp='"integrator" = "dopri5"\n"physics_dt" = 0.0025'
grid dopri5_1e-10 "$hw" "$dp"'\n"tolerance" = 1e-10'
grid mass_perturbed "$hw" "$dp"'\n"tolerance" = 1e-10\n"environment.params.mass" = 2.0000001'
for tol in 1e-8 1e-6 1e-5 2e-5 3e-5 5e-5 1e-4; do
  grid "dopri5_$tol" "$both" "$dp\n\"tolerance\" = $tol"
done
# The linearly implicit method at a largest step of one control period (the ideal plant's
# default at 1e-4), and the defaults as `reproduce` runs them.
for tol in 1e-5 1e-4 1e-3; do
  grid "rosenbrock_$tol" "$both" "\"integrator\" = \"rosenbrock\"\n\"physics_dt\" = 0.005\n\"tolerance\" = $tol"
done
grid default "$both" ''

grid rk4_0.000125 "$hw" '"integrator" = "rk4"\n"physics_dt" = 0.000125'
for dt in 0.00025 0.001 0.0025 0.005; do
  grid "rk4_$dt" "$both" "\"integrator\" = \"rk4\"\n\"physics_dt\" = $dt"
done
python3 bench/integration_accuracy.py "$out" dopri5_1e-10 mass_perturbed default \
  dopri5_1e-8 dopri5_1e-6 dopri5_1e-5 dopri5_2e-5 dopri5_3e-5 dopri5_5e-5 dopri5_1e-4 rosenbrock_1e-5 rosenbrock_1e-4 rosenbrock_1e-3 \
  rk4_0.000125 rk4_0.00025 rk4_0.001 rk4_0.0025 rk4_0.005
echo "(ideal plant, against dopri5_1e-8)"
python3 bench/integration_accuracy.py "$out" dopri5_1e-8 dopri5_1e-8 default \
  dopri5_1e-6 dopri5_1e-5 dopri5_3e-5 dopri5_1e-4 rosenbrock_1e-5 rosenbrock_1e-4 rosenbrock_1e-3 rk4_0.00025 rk4_0.001 rk4_0.0025 rk4_0.005 | grep -E "ideal|---|integration"
