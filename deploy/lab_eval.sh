#!/usr/bin/env bash
# Policies through the gateway and the lab emulator (mocap noise 1 mm, 10 ms
# latency, 1% dropped frames: deploy/configs/lab_emulator.yaml) beside the same
# policies in the simulator, on the same evaluation seeds (starts and goals
# with the scenario's jitter), N robots:
#
#   deploy/lab_eval.sh [OUT=runs/lab_eval] [EPISODES=10] [N=8] [POLICY=NAME[=FILE]]...
#
# Default policies: APF, ORCA, and Table 1's 10-agent SAC and MACT
# (docs/results/final/10_{sac,mact}_s1/policy.bin). An episode through the
# gateway ends when every robot has arrived or after 33 simulated seconds (the
# simulator's 1000 steps of 0.032 s, plus 1 s for the gateway to start); it
# succeeds when every robot arrived. Danger-state rate: physics steps (240 Hz)
# in a danger state / physics steps before arrival, summed over robots.
# Writes OUT/lab_<N>.csv (one row per policy and episode), OUT/lab_<N>.md
# (per policy: gateway vs simulator) and OUT/sim_<N>/ (mact_evaluate's files).
# DDS uses the default profile (shared memory and 127.0.0.1) on domain
# $MACT_DOMAIN (default 90). Runs in real time: about 20 s per episode.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
cd "$(dirname "$0")/.."
out=${1:-runs/lab_eval}; episodes=${2:-10}; n=${3:-8}
shift $(( $# < 3 ? $# : 3 ))
policies=("$@")
[ ${#policies[@]} -gt 0 ] || policies=(apf orca sac=docs/results/final/10_sac_s1/policy.bin
                                       mact=docs/results/final/10_mact_s1/policy.bin)
case "$episodes" in [1-9]|[1-9][0-9]|[1-9][0-9][0-9]) ;; *) echo "lab_eval: EPISODES must be 1..999" >&2; exit 2 ;; esac
case "$n" in [1-9]|[1-5][0-9]|6[0-4]) ;; *) echo "lab_eval: N must be 1..64" >&2; exit 2 ;; esac
BUILD_DIR=${MACT_BUILD_DIR:-build}
domain=${MACT_DOMAIN:-90}
for b in gateway/mact_gateway gateway/emulator/mact_lab_emulator actor/mact_evaluate; do
  [ -x "$BUILD_DIR/$b" ] || { echo "lab_eval: $BUILD_DIR/$b missing: run deploy/build.sh" >&2; exit 2; }
done
mkdir -p "$out"
# The scenario with N robots, for both sides; the emulator with the scenario's jitter.
scenario="$out/scenario_$n.yaml"
sed "s/^  num_agents: [0-9]*/  num_agents: $n/" deploy/configs/scenario_10.yaml > "$scenario"
emulator_config="$out/lab_emulator.yaml"
sed -e "s|^scenario: .*|scenario: $scenario|" -e "s/^start_jitter: false/start_jitter: true/" \
  deploy/configs/lab_emulator.yaml > "$emulator_config"
seed_base=0xE7A1000000000000  # common/rollout/evaluation.h kEvaluationSeedBase

csv="$out/lab_$n.csv"
echo "policy,episode,seed,success,arrived,robots,danger_steps,steps_before_arrival,collisions,seconds" > "$csv"
emu_pid=""; gw_pid=""
cleanup() {
  for p in $gw_pid $emu_pid; do kill -INT "$p" 2>/dev/null || true; done
  for p in $gw_pid $emu_pid; do wait "$p" 2>/dev/null || true; done
}
trap cleanup EXIT
for spec in "${policies[@]}"; do
  name=${spec%%=*}
  for ((e = 0; e < episodes; e++)); do
    seed=$(python3 -c "print($seed_base + $e)")  # the simulator's evaluation seed e
    run="$out/runs/${n}_${name}_$e"
    rm -rf "$run"; mkdir -p "$run"
    "$BUILD_DIR/gateway/emulator/mact_lab_emulator" -c "$emulator_config" --robots "$n" --seed "$seed" \
      --domain "$domain" --tcp-base-port 0 --robots-out "$run/robots.yaml" --metrics-out "$run/metrics.csv" \
      --max-seconds 33 > "$run/emulator.log" 2>&1 &
    emu_pid=$!
    for _ in $(seq 100); do [ -f "$run/robots.yaml" ] && break; sleep 0.1; done
    # The gateway's defaults and these robots only (not deploy/configs/gateway.yaml's robots).
    printf 'robots_file: %s\n' "$run/robots.yaml" > "$run/gateway.yaml"
    "$BUILD_DIR/gateway/mact_gateway" -c "$run/gateway.yaml" --policy "$spec" --domain "$domain" \
      > "$run/gateway.log" 2>&1 &
    gw_pid=$!
    # Until every robot arrived, or the emulator's 33 s are over.
    while kill -0 "$emu_pid" 2>/dev/null; do
      sleep 0.5
      if [ -f "$run/metrics.csv" ] && awk -F, 'NR > 1 && $7 != 1 { left++ } END { exit !(NR > 1 && left == 0) }' \
          "$run/metrics.csv"; then
        sleep 1; kill -INT "$emu_pid" 2>/dev/null || true
      fi
    done
    wait "$emu_pid" || true; emu_pid=""
    kill -INT "$gw_pid" 2>/dev/null || true; wait "$gw_pid" || true; gw_pid=""
    awk -F, -v p="$name" -v e="$e" -v s="$seed" 'NR > 1 { r++; a += $7; d += $9; b += $10; c += $11
        if ($8 > t) t = $8 }
      END { printf "%s,%d,%s,%d,%d,%d,%d,%d,%d,%.2f\n", p, e, s, (a == r), a, r, d, b, c, t }' \
      "$run/metrics.csv" >> "$csv"
    tail -n 1 "$csv"
  done
done
trap - EXIT

# The same policies and seeds in the simulator.
sim_policies=()
for spec in "${policies[@]}"; do sim_policies+=(--policy "$spec"); done
"$BUILD_DIR/actor/mact_evaluate" "${sim_policies[@]}" --scenario "$scenario" --episodes "$episodes" \
  --out "$out/sim_$n" > "$out/sim_$n.log" 2>&1
md="$out/lab_$n.md"
{
  echo "| policy | robots | episodes | gateway + emulator: success | danger-state rate | collisions / episode | simulator: success | danger-state rate |"
  echo "|---|---|---|---|---|---|---|---|"
  for spec in "${policies[@]}"; do
    name=${spec%%=*}
    lab=$(awk -F, -v p="$name" 'NR > 1 && $1 == p { k++; s += $4; d += $7; b += $8; c += $9 }
      END { printf "%.0f%% | %.3f%% | %.2f", 100 * s / k, 100 * d / b, c / k }' "$csv")
    sim=$(python3 - "$out/sim_$n" "$name" <<'EOF'
import csv, glob, sys
for path in glob.glob(sys.argv[1] + "/**/results.csv", recursive=True):
    for row in csv.DictReader(open(path)):
        if row.get("policy") == sys.argv[2]:
            print("%.0f%% | %.3f%%" % (100 * float(row["success_rate"]), 100 * float(row["danger_rate"])))
            sys.exit(0)
print("? | ?")
EOF
)
    echo "| $name | $n | $episodes | $lab | $sim |"
  done
} > "$md"
cat "$md"
