#!/usr/bin/env bash
# The learning experiments of docs/RESULTS.md: SAC vs MACT on the 5- and
# 10-agent scenarios, several seeds, same env-step budget; then curves (PNG)
# and a summary table. Runs `jobs` trainings at once (one core each).
#
#   deploy/run_learning.sh [--seeds "1 2 3"] [--agents "5 10"] [--algorithms "sac mact"]
#                          [--env-steps N] [--jobs 2] [--out runs/learning]
#                          [--config FILE] [--init-from RUN_DIR]
#
# Each run: build/learner/mact_train -c deploy/configs/reference_<agents>.yaml
#           -a <algorithm> -s <seed> -n <env-steps> -o <out>/<agents>_<algorithm>_s<seed>
# (algorithm ppo: deploy/configs/train_ppo_<agents>.yaml): the reference single
# stage of docs/RESULTS.md sections 1-10 (the staged recipes, train_<agents>.yaml
# and deploy/configs/table1/, run with mact_train -c). --config: this trainer
# YAML for every run instead. --init-from: a second training stage, each run
# starts from RUN_DIR/<agents>_<algorithm>_s<seed>/checkpoint.bin.
set -euo pipefail
cd "$(dirname "$0")/.."
seeds="1 2 3"; agents="5 10"; algorithms="sac mact"; env_steps=""; jobs=2; out=runs/learning
config_file=""; init_from=""
while [ "$#" -gt 0 ]; do
  case "$1" in
    --seeds) seeds=$2; shift 2 ;;
    --agents) agents=$2; shift 2 ;;
    --algorithms) algorithms=$2; shift 2 ;;
    --env-steps) env_steps=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --config) config_file=$2; shift 2 ;;
    --init-from) init_from=$2; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run_learning: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
BUILD_DIR=${MACT_BUILD_DIR:-build}
[ -x "$BUILD_DIR/learner/mact_train" ] || bash deploy/build.sh
[ -z "$config_file" ] || [ -f "$config_file" ] || { echo "run_learning: no config $config_file" >&2; exit 2; }
if [ -n "$init_from" ]; then
  for n in $agents; do for a in $algorithms; do for s in $seeds; do
    f="$init_from/${n}_${a}_s${s}/checkpoint.bin"
    [ -f "$f" ] || { echo "run_learning: --init-from: no $f" >&2; exit 2; }
  done; done; done
fi
mkdir -p "$out"
list="$out/jobs.txt"; : > "$list"
for n in $agents; do for a in $algorithms; do for s in $seeds; do
  echo "$n $a $s" >> "$list"
done; done; done
echo "run_learning: $(wc -l < "$list") runs, $jobs at a time, logs in $out/*.log"
export BUILD_DIR out env_steps config_file init_from
# shellcheck disable=SC2016
xargs -P "$jobs" -L 1 bash -c '
  n=$0; a=$1; s=$2; dir="$out/${n}_${a}_s${s}"
  extra=(); [ -n "$env_steps" ] && extra=(-n "$env_steps")
  config="deploy/configs/reference_${n}.yaml"; [ "$a" = ppo ] && config="deploy/configs/train_ppo_${n}.yaml"
  [ -n "$config_file" ] && config=$config_file
  [ -n "$init_from" ] && extra+=(--init-checkpoint "$init_from/${n}_${a}_s${s}/checkpoint.bin")
  "$BUILD_DIR/learner/mact_train" -c "$config" -a "$a" -s "$s" "${extra[@]}" -o "$dir" \
    > "$dir.log" 2>&1 && echo "run_learning: done $dir" || echo "run_learning: FAILED $dir (see $dir.log)"
' < "$list"
bash deploy/summarize_learning.sh "$out"
