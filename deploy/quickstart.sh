#!/usr/bin/env bash
# The main job: install, build, run the simulator once with a go-to-goal
# controller, then train MACT on the 10-agent scenario on a local cluster
# (mact_launch: learner, discriminator and two actors over DDS on this
# machine) and evaluate it beside APF and ORCA (curve, policy and tables in
# runs/quickstart/). Extra arguments go to mact_launch (e.g. --actors 3).
case "${1:-}" in -h|--help) sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
bash deploy/build.sh
BUILD_DIR=${MACT_BUILD_DIR:-build}
echo "== simulator: go-to-goal controller, 10 agents, 5 episodes"
"$BUILD_DIR/actor/mact_simulate" --config deploy/configs/scenario_10.yaml --episodes 5
echo "== training MACT's two-stage recipe on a local cluster (deploy/configs/cluster_10.yaml -> train_10_cluster.yaml: train_10.yaml, every step its own chunk); Ctrl-C stops early and still writes results"
# A checkpoint left by an earlier run would be resumed: start afresh.
rm -f runs/quickstart/learner_checkpoint.bin
"$BUILD_DIR/deploy/tools/mact_launch" --config deploy/configs/cluster_10.yaml --output-dir runs/quickstart "$@"
deploy/plot_curves.sh --title "MACT, 10 agents, local cluster (deploy/configs/cluster_10.yaml), 1 seed" \
  runs/quickstart/curve_success.png success+danger "mact=runs/quickstart/curve.csv"
# After every stage: runs/quickstart/policy.bin; after a Ctrl-C: the policy of
# the stage that was running (its folder, <k>_<name>/).
policy=runs/quickstart/policy.bin
if [ ! -f "$policy" ]; then
  policy=$(ls -t runs/quickstart/[0-9]*_*/policy.bin 2>/dev/null | head -n 1 || true)
  [ -n "$policy" ] || { echo "quickstart: no policy.bin was written under runs/quickstart/" >&2; exit 1; }
  echo "== training stopped before its last stage ended: evaluating $policy"
fi
echo "== evaluating the trained policy beside APF and ORCA on 50 evaluation seeds"
"$BUILD_DIR/actor/mact_evaluate" --policy apf --policy orca --policy "mact=$policy" \
  --scenario deploy/configs/scenario_10.yaml --episodes 50 --trajectory 0 --out runs/quickstart/eval
echo "== done: runs/quickstart/{curve.csv,policy.bin,checkpoint.bin,curve_success.png}, each stage's folder <k>_<name>/ (its logs/) and runs/quickstart/eval/"
