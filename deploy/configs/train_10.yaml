# MACT's measured recipe on 10 agents, the default of mact_train, mact_launch
# (deploy/configs/cluster_10.yaml) and the README's first command
# (docs/RESULTS.md, summary and section 14). Two stages on the reference
# configuration (reference_10.yaml, the paper's single stage), run one after
# another by one command, each from the previous one's checkpoint:
#   build/learner/mact_train -c deploy/configs/train_10.yaml -s 1 -o runs/train_10_s1
#   build/deploy/tools/mact_launch -c deploy/configs/cluster_10.yaml        (the same, as a local cluster)
# 1. 300k env steps of the paper's reward (continue mode) with the slot guard;
# 2. 150k env steps with a contact cost before collisions, arrival ending the
#    agent's episode (stop mode, as in evaluation).
# Both stages tune beta under a RELATIVE tolerance: E[energy] of the mixes at
# beta <= 0.5 x E[energy] of uniform mixes of the same pairs (beta ~ 0.3 on
# any energy scale; the hand-found absolute M of Table 1's recipe,
# experiments/recipe_10.yaml, are 2e-5 and 3e-6). Each stage is an overlay on
# this file without `stages` (learner/training_stages.h); stage k writes
# <output_dir>/<k>_<name>/, <output_dir>/curve.csv continues across the stages
# (a `stage` column) and gets the last stage's policy.bin and checkpoint.bin.
# After a Ctrl-C, --from-stage NAME reruns the stages from NAME on.
base: deploy/configs/reference_10.yaml
output_dir: runs/train_10
stages:
  - name: stage1                # the paper's reward, continue mode
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25       # mix only pairs whose neighbour/obstacle slots hold the same objects
    beta_solver:
      relative_tolerance: 0.5
  - name: stage2                # contact cost, stop mode, from stage1's checkpoint
    scenario: deploy/configs/experiments/scenario_10_stage2.yaml
    train_arrival_mode: stop
    env_steps: 150000
    warmup_env_steps: 0         # refill the buffer with the loaded policy, not random actions
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      relative_tolerance: 0.5
