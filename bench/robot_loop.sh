#!/usr/bin/env bash
# The control loop's own latency over the wire (state received → command sent), on loopback
# against robot-sim, 10 s at each period, with and without mlockall + SCHED_FIFO. Prints a
# Markdown table (the BENCHMARKS.md section "The real-time loop"); each row with the session
# token only and with every datagram keyed (HMAC-SHA256).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p redundancy
bin=target/release/redundancy
out=$(mktemp -d)
port=30400
head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$out/link.key"
echo "| period | real-time | keyed | p50 [µs] | p99 [µs] | p99.9 [µs] | max [µs] | over budget | robot's mean round trip [µs] |"
echo "|---|---|---|---|---|---|---|---|---|"
for period in 1ms 2ms 5ms; do
  for rt in yes no; do
    for keyed in no yes; do
      port=$((port + 1))
      flag=""; [ "$rt" = no ] && flag="--no-realtime"
      key=""; [ "$keyed" = yes ] && key="--key $out/link.key"
      "$bin" robot-sim --period "$period" --port "$port" --duration 10 $key > "$out/robot.json" 2>/dev/null &
      sleep 0.3
      "$bin" control --robot "udp://127.0.0.1:$port" --period "$period" --duration 10 $flag $key --out "$out/c" > /dev/null 2>&1
      wait
      python3 - "$out/c/summary.json" "$out/robot.json" "$period" "$rt" "$keyed" <<'PY'
import json, sys
c, r = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
l = c["latency"]
print(f"| {sys.argv[3]} | {sys.argv[4]} | {sys.argv[5]} | {l['p50_us']:.0f} | {l['p99_us']:.0f} | {l['p999_us']:.0f} | {l['max_us']:.0f} | {c['deadline_misses']} of {l['samples']} | {r['mean_round_trip_us']:.0f} |")
PY
    done
  done
done
