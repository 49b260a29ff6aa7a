#!/usr/bin/env bash
# The gateway's latency from a mocap pose in to every wheel command out, with
# N emulated robots (default 10) for SECONDS (default 30) of real time:
#
#   deploy/bench_gateway.sh [N=10] [SECONDS=30] [INPUT=mact|ros2]
#
# mact_lab_emulator publishes poses at 120 Hz (1 mm noise, 10 ms latency, 1%
# dropped frames); mact_gateway runs Table 1's 10-agent MACT policy every
# 32 ms on the first pose that arrives once a step is due and reports, at
# exit, the time from that pose's arrival to the last output written (E-puck2
# Wi-Fi packets and mact/wheel_cmd for every robot): p50 and p99 over the
# steps. DDS: the default profile (shared memory, 127.0.0.1), domain
# $MACT_DOMAIN (default 91).
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
cd "$(dirname "$0")/.."
n=${1:-10}; seconds=${2:-30}; input=${3:-mact}
case "$input" in mact|ros2) ;; *) echo "bench_gateway: INPUT must be mact or ros2" >&2; exit 2 ;; esac
BUILD_DIR=${MACT_BUILD_DIR:-build}
domain=${MACT_DOMAIN:-91}
dir=$(mktemp -d /tmp/mact_bench_gateway_XXXXXX)
"$BUILD_DIR/gateway/emulator/mact_lab_emulator" --robots "$n" --domain "$domain" --tcp-base-port 0 \
  --mocap-output "$input" --robots-out "$dir/robots.yaml" --max-seconds "$((seconds + 5))" > "$dir/emulator.log" 2>&1 &
emu=$!
for _ in $(seq 100); do [ -f "$dir/robots.yaml" ] && break; sleep 0.1; done
config="$dir/gateway.yaml"
printf 'robots_file: %s\nmocap: {input: %s}\n' "$dir/robots.yaml" "$input" > "$config"
"$BUILD_DIR/gateway/mact_gateway" -c "$config" --policy mact=docs/results/final/10_mact_s1/policy.bin \
  --domain "$domain" > "$dir/gateway.log" 2>&1 &
gw=$!
sleep "$seconds"
kill -INT "$gw"; wait "$gw" || true
kill -INT "$emu" 2>/dev/null || true; wait "$emu" || true
echo "bench_gateway: $n robots, $input input, $seconds s ($(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg))"
grep -o "done: .*" "$dir/gateway.log"
grep -o "stopped: .*" "$dir/emulator.log" || true
rm -rf "$dir"
