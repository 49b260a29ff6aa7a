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
# OUT/table1.md (methods: mean over seeds, min..max spread, seed count), a
# trajectory figure per scenario (evaluation seed index 0; the paper's Fig. 4)
# and, from the runs' curve.csv files, the learning curves (Fig. 3) and their
# summary (deploy/summarize_learning.sh RUN_DIR OUT).
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
cd "$(dirname "$0")/.."
run_dir=${1:-runs/learning}; out=${2:-runs/table1}; episodes=${3:-50}; trained_on=${4:-}
case "$trained_on" in ""|[1-9]|[1-9][0-9]) ;; *) echo "table1: TRAINED_ON must be an agent count, got '$trained_on'" >&2; exit 2 ;; esac
[ -d "$run_dir" ] || { echo "table1: no run folder $run_dir" >&2; exit 2; }
BUILD_DIR=${MACT_BUILD_DIR:-build}
[ -x "$BUILD_DIR/actor/mact_evaluate" ] || bash deploy/build.sh
mkdir -p "$out"
table="$out/table1.md"
{
  echo "| agents | method | seeds | success | danger-state rate | danger with agents / obstacles | collisions / episode | not arrived / episode (within 5 cm) | extra distance (m) | extra steps | common episodes |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
} > "$table"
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
  # Group rows by method (policy name without _s<seed>): mean, min..max over seeds.
  awk -F, -v n="$n" '
    BEGIN { nf = split("success_rate danger_rate collisions extra_distance danger_rate_agents danger_rate_obstacles not_arrived near_misses", name, " ") }
    NR == 1 { for (c = 1; c <= NF; c++) col[$c] = c; next }
    { m = $col["policy"]; sub(/_s[0-9]+$/, "", m)
      if (!(m in k)) order[++nm] = m
      k[m]++; common[m] = $col["common_episodes"]
      for (f = 1; f <= nf; f++) {
        v = $col[name[f]] + 0; sum[m, f] += v
        if (k[m] == 1 || v < lo[m, f]) lo[m, f] = v; if (k[m] == 1 || v > hi[m, f]) hi[m, f] = v }
      es[m] += $col["extra_steps"] }
    function cell(m, f, scale, fmt) {
      s = sprintf(fmt, scale * sum[m, f] / k[m])
      if (k[m] > 1) s = s sprintf(" (" fmt ".." fmt ")", scale * lo[m, f], scale * hi[m, f])
      return s }
    END { for (i = 1; i <= nm; i++) { m = order[i]
      # Without a common solved episode there is nothing to compare: say so, do not print 0.
      xd = common[m] > 0 ? cell(m, 4, 1, "%.3f") : "n/a"
      xs = common[m] > 0 ? sprintf("%.1f", es[m] / k[m]) : "n/a"
      split_cell = sprintf("%.2f%% / %.2f%%", 100 * sum[m, 5] / k[m], 100 * sum[m, 6] / k[m])
      miss_cell = sprintf("%.2f (%.2f)", sum[m, 7] / k[m], sum[m, 8] / k[m])
      printf "| %d | %s | %d | %s | %s | %s | %s | %s | %s | %s | %d |\n", n, m, k[m], cell(m, 1, 100, "%.0f%%"),
        cell(m, 2, 100, "%.2f%%"), split_cell, cell(m, 3, 1, "%.1f"), miss_cell, xd, xs, common[m] } }
  ' "$out/scenario_${n}/results.csv" >> "$table"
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
echo "table1: wrote $table, $out/scenario_*/trajectory_*.png and (from curve.csv) $out/curves_*.png, $out/summary.md"
cat "$table"
