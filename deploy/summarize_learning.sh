#!/usr/bin/env bash
# Curves and a summary table from the runs of deploy/run_learning.sh
# (<agents>_<algorithm>_s<seed>/curve.csv under RUN_DIR).
#   deploy/summarize_learning.sh RUN_DIR [OUT=RUN_DIR]
# Writes OUT/curves_<agents>_success_danger.png (success and danger-state rate
# side by side), OUT/curves_<agents>_eval_return.png and OUT/summary.md; each
# figure is titled with the agent count, RUN_DIR, the stages and the seeds.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
cd "$(dirname "$0")/.."
dir=${1:?usage: summarize_learning.sh RUN_DIR [OUT]}
out=${2:-$dir}
mkdir -p "$out"
summary="$out/summary.md"
{
  echo "| agents | algorithm | seeds | final success | final danger rate | final return | best success | wall s | env steps | 95% reached: first of two evaluations in a row >= 95% success (env steps / wall s; seeds 1, 2, ...) |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
} > "$summary"
for n in 5 10; do
  specs=(); seed_counts=()
  for a in sac ppo mact; do
    ls "$dir/${n}_${a}_s"*/curve.csv > /dev/null 2>&1 || continue
    specs+=("$a=$dir/${n}_${a}_s*/curve.csv")
    seeds_of=( "$dir/${n}_${a}_s"*/curve.csv ); seed_counts+=("${#seeds_of[@]}")
    # Final row of each seed's curve; mean over seeds.
    awk -F, -v n="$n" -v a="$a" '
      FNR == 1 { for (c = 1; c <= NF; c++) col[$c] = c; files[++nf] = FILENAME; prev = -1; next }
      { last[FILENAME] = $0; s = $col["success_rate"] + 0; if (s > best[FILENAME]) best[FILENAME] = s
        # A single evaluation of 20 episodes can show 100% by luck (even early,
        # while agents push through each other): require two in a row.
        if (s >= 0.95 && prev >= 0.95 && !(FILENAME in first)) first[FILENAME] = prev_at
        prev = s; prev_at = sprintf("%dk / %.0f s", $col["env_steps"] / 1000, $col["wall_seconds"]) }
      END {
        k = 0
        for (i = 1; i <= nf; i++) { f = files[i]; split(last[f], v, ","); k++
          succ += v[col["success_rate"]]; dang += v[col["danger_rate"]]; ret += v[col["eval_return"]]
          wall += v[col["wall_seconds"]]; steps += v[col["env_steps"]]; bs += best[f]
          hits = hits (k > 1 ? ", " : "") (f in first ? first[f] : "never") }
        printf "| %d | %s | %d | %.1f%% | %.2f%% | %.1f | %.1f%% | %.0f | %.0f | %s |\n", n, a, k,
          100 * succ / k, 100 * dang / k, ret / k, 100 * bs / k, wall / k, steps / k, hits
      }' "$dir/${n}_${a}_s"*/curve.csv >> "$summary"
  done
  [ "${#specs[@]}" -gt 0 ] || continue
  # The figures' title: stages from curve.csv's stage column (staged runs),
  # else whether the runs continued from a checkpoint (train.log's first line).
  curves=( "$dir/${n}_"*_s*/curve.csv )
  stages=$(awk -F, 'FNR == 1 { st = 0; for (c = 1; c <= NF; c++) if ($c == "stage") st = c; next }
    st && !($st in seen) { seen[$st] = 1; names = names (names == "" ? "" : ", ") $st } END { print names }' "${curves[@]}")
  if [ -n "$stages" ]; then
    stages="stages $stages"
  elif head -q -n 1 "$dir/${n}_"*_s*/train.log 2> /dev/null | grep -q "starting from"; then
    stages="continued from a checkpoint"
  else
    stages="from scratch"
  fi
  seeds=$(printf '%s\n' "${seed_counts[@]}" | sort -n | uniq \
    | awk '{ v[NR] = $1 } END { print (NR == 1 ? v[1] : v[1] "-" v[NR]) (v[NR] == 1 ? " seed" : " seeds") " per method" }')
  title="$n agents ($dir): $stages; $seeds"
  bash deploy/plot_curves.sh --title "$title" "$out/curves_${n}_success_danger.png" success+danger "${specs[@]}" > /dev/null
  bash deploy/plot_curves.sh --title "$title" "$out/curves_${n}_eval_return.png" eval_return "${specs[@]}" > /dev/null
  # Env steps at which the seed-mean MACT curve first reaches SAC's final seed-mean success.
  if ls "$dir/${n}_sac_s"*/curve.csv "$dir/${n}_mact_s"*/curve.csv > /dev/null 2>&1; then
    mean_curve() { awk -F, 'FNR == 1 { for (c = 1; c <= NF; c++) col[$c] = c; next }
      { r = FNR - 1; x[r] = $col["env_steps"]; s[r] += $col["success_rate"]; ret[r] += $col["eval_return"]; k[r]++; if (r > m) m = r }
      END { for (r = 1; r <= m; r++) printf "%s %g %g\n", x[r], s[r] / k[r], ret[r] / k[r] }' "$@"; }
    mean_curve "$dir/${n}_sac_s"*/curve.csv > "$out/.sac_$n"
    mean_curve "$dir/${n}_mact_s"*/curve.csv > "$out/.mact_$n"
    read -r sac_steps sac_final sac_return < <(tail -n 1 "$out/.sac_$n")
    hit=$(awk -v t="$sac_final" '$2 >= t { print $1; exit }' "$out/.mact_$n")
    hit_r=$(awk -v t="$sac_return" '$3 >= t { print $1; exit }' "$out/.mact_$n")
    echo "" >> "$summary"
    echo "$n agents: SAC's final mean success $(awk -v v="$sac_final" 'BEGIN{printf "%.1f%%", 100*v}') at $sac_steps env steps;" \
      "MACT's mean curve first reaches it at ${hit:-no point within the budget} env steps" \
      "$( [ -n "${hit:-}" ] && awk -v h="$hit" -v s="$sac_steps" 'BEGIN{printf "(%.0f%% of SAC'"'"'s steps)", 100*h/s}')," \
      "and SAC's final return $(printf %.1f "$sac_return") at $( [ -n "${hit_r:-}" ] \
        && awk -v h="$hit_r" -v s="$sac_steps" 'BEGIN{printf "%s env steps (%.0f%%)", h, 100*h/s}' \
        || echo "no point within the budget")." >> "$summary"
    rm -f "$out/.sac_$n" "$out/.mact_$n"
  fi
done
echo "summarize_learning: wrote $summary, $out/curves_*_success_danger.png and $out/curves_*_eval_return.png"
cat "$summary"
