#!/usr/bin/env bash
# Every arm of the PyPI package example-robot-data through `run --model` with the defaults:
# ideal and hardware-like plants, W = 0 and W = I; the W = I ideal trial's replay page with its
# meshes, its size and the time it takes to open in headless Chromium. Writes
# out/example-robot-data/table.md (the table of issue 21's closing note), and exits non-zero if
# any trial failed or any page did not open cleanly (scripts/test.sh runs it as a test).
#   bash bench/example_robot_data.sh [PREFIX]   (PREFIX: where example-robot-data is installed;
#   default: pip install --target a scratch directory)
set -euo pipefail
cd "$(dirname "$0")/.."
prefix="${1:-}"
if [ -z "$prefix" ]; then
  prefix="$(mktemp -d)"
  pip install --quiet --no-deps --target "$prefix" example-robot-data
fi
share="$(find "$prefix" -type d -path '*share/example-robot-data' | head -1)"
robots="$share/robots"
out=out/example-robot-data
mkdir -p "$out"
cargo build --release -q -p redundancy
bin=target/release/redundancy
arms="panda_description/urdf/panda.urdf ur_description/urdf/ur3_robot.urdf ur_description/urdf/ur5_robot.urdf
ur_description/urdf/ur10_robot.urdf ur_description/urdf/ur5_gripper.urdf xarm_description/urdf/xarm7.urdf
kinova_description/robots/kinova.urdf z1_description/urdf/z1.urdf so_arm_description/urdf/so100.urdf
so_arm_description/urdf/so101.urdf talos_data/robots/talos_left_arm.urdf"
pages=()
rows=()
failed=0
for arm in $arms; do
  name=$(basename "$arm" .urdf)
  rmse=() limits=0 speed=0
  for plant in ideal hardware; do
    for w in 0 I; do
      dir="$out/$name-$plant-$w"
      extra=()
      [ "$plant/$w" = ideal/I ] && extra=(--html --package-path "$share/..")
      # A failed trial is a row of the table, not the end of the run: its error is reported.
      "$bin" run --model "$robots/$arm" --plant "$plant" --weighting "$w" --out "$dir" "${extra[@]}" >/dev/null 2>"$dir.err" || { echo "FAIL $name $plant $w: $(tail -1 "$dir.err")" >&2; failed=$((failed + 1)); }
      rmse+=("$(python3 -c "
import json
s=json.load(open('$dir/summary.json'))
e=s.get('error')
print('%.1f' % (1e3*s['task_rmse_m']) if not e else '**fails** (%s)' % (e.split(': ')[1] if ': ' in e else e))")")
      limits=$(python3 -c "import json;s=json.load(open('$dir/summary.json'));print(max($limits, sum(l['time_s'] for l in s['joint_limits'])))")
      speed=$(python3 -c "import json;s=json.load(open('$dir/summary.json'));print(max($speed, sum(l.get('speed_time_s', 0) for l in s['joint_limits'])))")
    done
  done
  dir="$out/$name-ideal-I"
  pages+=("$dir/replay.html")
  head=$(python3 -c "import json;s=json.load(open('$dir/summary.json'));print('%d | %s | %s' % (len(s['joints']), ', '.join(s['locked']) or '—', s['frame']))")
  rows+=("$name | $head | ${rmse[0]} / ${rmse[1]}, ${rmse[2]} / ${rmse[3]} | $(printf %.2f "$limits") s / $(printf %.2f "$speed") s")
done
(cd web && npm ci --no-audit --no-fund --silent)
node web/test/page_load.mjs "${pages[@]}" > "$out/pages.tsv" || { echo "FAIL: a page did not open cleanly:" >&2; cat "$out/pages.tsv" >&2; failed=$((failed + 1)); }
{
  echo "| arm | joints | locked | frame | task RMSE [mm] ideal W=0 / I, hardware W=0 / I | time at position / velocity limits (largest of the four) | page [MB] | meshes drawn | opens in [ms] |"
  echo "|---|---|---|---|---|---|---|---|---|"
  i=0
  while IFS=$'\t' read -r file bytes ms state errors; do
    meshes=$(python3 -c "
import json,re
s=open('$file').read()
d=json.loads(re.search(r'id=\"replay-data\">(.*?)</script>',s,re.S).group(1).replace('<\\\\/','</'))
print(sum(k['kind']=='mesh' for k in d['traces'][0]['shapes']))")
    echo "| ${rows[$i]} | $(python3 -c "print('%.2f' % ($bytes/1e6))") | $meshes | $ms |"
    i=$((i+1))
  done < "$out/pages.tsv"
} > "$out/table.md"
cat "$out/table.md"
if [ "$failed" -gt 0 ]; then
  echo "example-robot-data: $failed failure(s)" >&2
  exit 1
fi
