#!/usr/bin/env bash
# Table 1 and Fig. 4 of the paper from trained checkpoints: APF, ORCA and every
# learned policy found under RUN_DIR (<agents>_<algorithm>_s<seed>/policy.bin,
# as deploy/run_learning.sh and mact_train -a ppo write them), on the 5- and
# 10-agent scenarios, 50 evaluation episodes each.
#
#   deploy/table1.sh [RUN_DIR=runs/learning] [OUT=runs/table1] [EPISODES=50] [TRAINED_ON]
#
# TRAINED_ON (e.g. 10): evaluate the policies trained on that many agents
# (RUN_DIR/<TRAINED_ON>_<algorithm>_s<seed>) on both scenarios; the table says so.
# Writes OUT/scenario_<n>/results.{csv,md,json} (one row per policy and seed),
# OUT/table1.md (methods: mean over seeds, min..max spread, seed count, each
# seed's policy file by its SHA-256; results.csv has the paths), a
# trajectory figure per scenario (evaluation seed index 0; the paper's Fig. 4)
# in a grid of at most 4 panels a row and, from the runs' curve.csv files, the
# learning curves (Fig. 3: OUT/curves_<n>_success_danger.png, success and
# danger side by side, and OUT/curves_<n>_eval_return.png, titled with the
# agents, RUN_DIR, stages and seeds) and their summary
# (deploy/summarize_learning.sh RUN_DIR OUT).
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
cd "$(dirname "$0")/.."
run_dir=${1:-runs/learning}; out=${2:-runs/table1}; episodes=${3:-50}; trained_on=${4:-}
case "$trained_on" in ""|[1-9]|[1-9][0-9]) ;; *) echo "table1: TRAINED_ON must be an agent count, got '$trained_on'" >&2; exit 2 ;; esac
[ -d "$run_dir" ] || { echo "table1: no run folder $run_dir" >&2; exit 2; }
BUILD_DIR=${MACT_BUILD_DIR:-build}
[ -x "$BUILD_DIR/actor/mact_evaluate" ] || bash deploy/build.sh
mkdir -p "$out"
table="$out/table1.md"
: > "$table"
for n in 5 10; do
  policies=(--policy apf --policy orca)
  for algo in ppo sac mact; do
    for f in "$run_dir/${trained_on:-$n}_${algo}_s"*/policy.bin; do
      [ -e "$f" ] || continue
      seed=$(basename "$(dirname "$f")" | sed 's/.*_s//')
      policies+=(--policy "${algo}_s${seed}=$f")
    done
  done
  "$BUILD_DIR/actor/mact_evaluate" "${policies[@]}" --scenario "deploy/configs/scenario_${n}.yaml" \
    --episodes "$episodes" --trajectory 0 --out "$out/scenario_${n}"
  # Table 1's rows: mact_evaluate's methods.md groups the policies by method
  # (name without _s<seed>): mean and min..max over seeds. One header.
  methods="$out/scenario_${n}/methods.md"
  [ -s "$table" ] || head -n 2 "$methods" > "$table"
  tail -n +3 "$methods" >> "$table"
done
{
  echo ""
  echo "Success, danger-state rate and collisions are over all $episodes evaluation episodes of each policy;"
  echo "extra distance and extra steps only over the episodes that every listed policy (every seed) solved"
  echo "on that scenario (column 'common episodes'). Learned methods: mean over training seeds, (min..max)."
  [ -z "$trained_on" ] || echo "Learned policies: those trained on $trained_on agents ($run_dir/${trained_on}_*), on both scenarios."
} >> "$table"
if ls "$run_dir"/*_s*/curve.csv > /dev/null 2>&1; then
  bash deploy/summarize_learning.sh "$run_dir" "$out" > /dev/null
fi
echo "table1: wrote $table, $out/scenario_*/trajectory_*.png and (from curve.csv) $out/curves_*_success_danger.png, $out/curves_*_eval_return.png, $out/summary.md"
cat "$table"
