#!/usr/bin/env bash
# Draws learning curves (mean and min-max spread over seeds) from the CSV files
# that mact_train writes, with gnuplot (Debian package gnuplot-nox).
#
#   deploy/plot_curves.sh [--title TEXT] OUT.png COLUMN "label=glob" ["label=glob" ...]
#
# COLUMN is a column name of the learning-curve CSV (eval_return, success_rate,
# danger_rate, beta, ...), or several joined by '+' to draw them side by side
# in one PNG (one panel each, same legend); "success+danger" is short for
# success_rate+danger_rate. Each glob names the curve.csv files of one method
# (one file per seed); rows are matched by their position (same eval schedule).
# The x axis is env_steps; the line is the mean over seeds, the band min..max.
# --title TEXT: the figure's title, e.g. "10 agents, scenario_10, stages 1-2,
# 3 seeds" (none without it). When the CSV has a `stage` column (staged
# mact_train runs), a dashed vertical line with the stage's name marks each
# row where the stage changes, and the first stage is named at the left.
set -euo pipefail
usage() { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; }
title=""
while [ "$#" -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --title) [ "$#" -ge 2 ] || { echo "plot_curves: --title needs a value" >&2; exit 1; }
             title=$2; shift 2 ;;
    --title=*) title=${1#--title=}; shift ;;
    --) shift; break ;;
    -*) echo "plot_curves: unknown option $1 (see --help)" >&2; exit 1 ;;
    *) break ;;
  esac
done
if [ "$#" -lt 3 ]; then usage >&2; exit 1; fi
out=$1; column=$2; shift 2
[ "$column" = "success+danger" ] && column="success_rate+danger_rate"
IFS=+ read -r -a columns <<< "$column"
[ "${#columns[@]}" -gt 0 ] || { echo "plot_curves: no column in '$column'" >&2; exit 1; }
# gnuplot single-quoted strings: a quote is written twice.
quote() { local s=$1; printf "'%s'" "${s//\'/\'\'}"; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
all_files=()
plot_cmds=()
for ((c = 0; c < ${#columns[@]}; c++)); do plot_cmds+=(""); done
i=0
for spec in "$@"; do
  label=${spec%%=*}; glob=${spec#*=}
  # shellcheck disable=SC2086,SC2206  # the glob is meant to expand
  files=( $glob )
  [ -e "${files[0]}" ] || { echo "plot_curves: no files match $glob" >&2; exit 1; }
  all_files+=("${files[@]}")
  # One line per row: env_steps, then mean, min, max (over the files) of each column.
  awk -F, -v cols="$(IFS=,; echo "${columns[*]}")" '
    FNR == 1 { nc = split(cols, want, ","); x = 0
               for (j = 1; j <= nc; j++) k[j] = 0
               for (c = 1; c <= NF; c++) { if ($c == "env_steps") x = c
                 for (j = 1; j <= nc; j++) if ($c == want[j]) k[j] = c }
               for (j = 1; j <= nc; j++) if (!k[j]) {
                 print "plot_curves: no column " want[j] " in " FILENAME > "/dev/stderr"; exit 1 }
               if (!x) { print "plot_curves: no column env_steps in " FILENAME > "/dev/stderr"; exit 1 }
               next }
    { r = FNR - 1; xs[r] = $x; n[r]++; if (r > rows) rows = r
      for (j = 1; j <= nc; j++) { v = $k[j] + 0; s[r, j] += v
        if (!((r, j) in lo) || v < lo[r, j]) lo[r, j] = v
        if (!((r, j) in hi) || v > hi[r, j]) hi[r, j] = v } }
    END { for (r = 1; r <= rows; r++) { printf "%s", xs[r]
            for (j = 1; j <= nc; j++) printf " %g %g %g", s[r, j] / n[r], lo[r, j], hi[r, j]
            printf "\n" } }
  ' "${files[@]}" > "$tmp/$i.dat"
  seeds="${#files[@]} seeds"; [ "${#files[@]}" -gt 1 ] || seeds="1 seed"
  color=$((i + 1))
  for ((c = 0; c < ${#columns[@]}; c++)); do
    m=$((2 + 3 * c))
    plot_cmds[c]+="'$tmp/$i.dat' using 1:$((m + 1)):$((m + 2)) with filledcurves fs transparent solid 0.2 lc $color notitle, "
    plot_cmds[c]+="'$tmp/$i.dat' using 1:$m with lines lw 2 lc $color title $(quote "$label ($seeds)"), "
  done
  i=$((i + 1))
done
# Stage marks: "env_steps name first" for the first row of every stage of any
# file (each position and name once); first = 1 for a file's first stage.
awk -F, '
  FNR == 1 { st = 0; x = 0; for (c = 1; c <= NF; c++) { if ($c == "stage") st = c; if ($c == "env_steps") x = c }
             prev = ""; next }
  st && $st != prev { key = $x SUBSEP $st
                      if (!(key in seen)) { seen[key] = 1; printf "%s %s %d\n", $x, $st, prev == "" }
                      prev = $st }
' "${all_files[@]}" | sort -n > "$tmp/stages"
marks=""
while read -r at name first; do
  if [ "$first" = 0 ]; then
    marks+="set arrow from first $at, graph 0 to first $at, graph 1 nohead dt 2 lw 1.5 lc rgb 'gray30' front"$'\n'
  fi
  marks+="set label $(quote "$name") at first $at, graph 0.97 left offset character 0.5,0 tc rgb 'gray20' front"$'\n'
done < "$tmp/stages"
if [ "${#columns[@]}" -eq 1 ]; then
  size="900,560"
  head="set title $(quote "$title") font ',13'"
  [ -n "$title" ] || head="unset title"
else
  size="$((800 * ${#columns[@]})),600"
  head="set multiplot layout 1,${#columns[@]}"
  [ -z "$title" ] || head+=" title $(quote "$title") font ',14'"
fi
{
  echo "set terminal pngcairo size $size noenhanced"
  echo "set output $(quote "$out")"
  echo "set key below horizontal"
  echo "set grid"
  # Head room above the highest point for the stage names.
  [ -z "$marks" ] || echo "set offsets 0, 0, graph 0.1, 0"
  echo "set format x '%.0s%c'"
  echo "set xlabel 'env steps (line: mean over seeds; band: min..max)'"
  printf '%s' "$marks"
  echo "$head"
  for ((c = 0; c < ${#columns[@]}; c++)); do
    [ "${#columns[@]}" -eq 1 ] || echo "set title $(quote "${columns[c]}")"
    echo "set ylabel $(quote "${columns[c]}")"
    echo "plot ${plot_cmds[c]%, }"
  done
  [ "${#columns[@]}" -eq 1 ] || echo "unset multiplot"
} > "$tmp/plot.gp"
gnuplot "$tmp/plot.gp"
echo "plot_curves: wrote $out"
