#!/usr/bin/env bash
# Draws learning curves (mean and min-max spread over seeds) from the CSV files
# that mact_train writes, with gnuplot (Debian package gnuplot-nox).
#
#   deploy/plot_curves.sh OUT.png COLUMN "label=glob" ["label=glob" ...]
#
# COLUMN is a column name of the learning-curve CSV (eval_return, success_rate,
# danger_rate, beta, ...). Each glob names the curve.csv files of one method
# (one file per seed); rows are matched by their position (same eval schedule).
# The x axis is env_steps.
set -euo pipefail
if [ "$#" -lt 3 ] || [ "$1" = "--help" ] || [ "$1" = "-h" ]; then
  sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'
  [ "$#" -ge 3 ] || exit 1
  exit 0
fi
out=$1; column=$2; shift 2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
plot_cmd=""
i=0
for spec in "$@"; do
  label=${spec%%=*}; glob=${spec#*=}
  # shellcheck disable=SC2086
  files=( $glob )
  [ -e "${files[0]}" ] || { echo "plot_curves: no files match $glob" >&2; exit 1; }
  awk -F, -v col="$column" '
    FNR == 1 { for (c = 1; c <= NF; c++) { if ($c == col) k = c; if ($c == "env_steps") x = c }
               if (!k) { print "plot_curves: no column " col " in " FILENAME > "/dev/stderr"; exit 1 }
               next }
    { r = FNR - 1; xs[r] = $x; v = $k + 0; n[r]++; s[r] += v
      if (!(r in lo) || v < lo[r]) lo[r] = v; if (!(r in hi) || v > hi[r]) hi[r] = v
      if (r > rows) rows = r }
    END { for (r = 1; r <= rows; r++) printf "%s %g %g %g %d\n", xs[r], s[r] / n[r], lo[r], hi[r], n[r] }
  ' "${files[@]}" > "$tmp/$i.dat"
  seeds=${#files[@]}
  color=$((i + 1))
  plot_cmd+="'$tmp/$i.dat' using 1:3:4 with filledcurves fs transparent solid 0.2 lc $color notitle, "
  plot_cmd+="'$tmp/$i.dat' using 1:2 with lines lw 2 lc $color title '$label ($seeds seeds)', "
  i=$((i + 1))
done
gnuplot <<GP
set terminal pngcairo size 900,560 noenhanced
set output '$out'
set key bottom right
set grid
set xlabel 'env steps'
set ylabel '$column'
plot ${plot_cmd%, }
GP
echo "plot_curves: wrote $out"
