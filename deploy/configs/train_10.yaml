# MACT's measured recipe on 10 agents, the default of mact_train
# (docs/RESULTS.md, summary and sections 14, 21, 22). Two stages on the reference
# configuration (reference_10.yaml, the paper's single stage), run one after
# another by one command, each from the previous one's checkpoint:
#   build/learner/mact_train -c deploy/configs/train_10.yaml -s 1 -o runs/train_10_s1
# The local cluster (mact_launch -c deploy/configs/cluster_10.yaml, the README's
# first command) runs train_10_cluster.yaml: this recipe, plus how the service
# hands the steps over (every step its own chunk to free-running actors:
# docs/RESULTS.md sections 27, 37, 38).
# 1. 300k env steps of the paper's reward (continue mode) with the slot guard;
# 2. 150k env steps with a contact cost before collisions, arrival ending the
#    agent's episode (stop mode, as in evaluation), the actor at a sixth of
#    stage 1's learning rate.
# Both stages tune beta under an absolute tolerance that binds on this energy
# scale (M = 2e-5, then 3e-6, as Table 1's recipe; the relative tolerance,
# beta_solver.relative_tolerance, did not reproduce them at 0.5, and at 0.3
# came close on 3 seeds with more danger: docs/RESULTS.md section 14b).
# The stages are Table 1's recipe with the slot guard in both (section 10b),
# shortened from 600k + 300k env steps (experiments/recipe_10.yaml). Each stage is an overlay on
# this file without `stages` (learner/training_stages.h); stage k writes
# <output_dir>/<k>_<name>/, <output_dir>/curve.csv continues across the stages
# (a `stage` column) and gets the last stage's policy.bin and checkpoint.bin.
# After a Ctrl-C, --from-stage NAME reruns the stages from NAME on.
base: deploy/configs/reference_10.yaml
output_dir: runs/train_10
# The policy shipped: each stage's policy.bin is the latest of its evaluations'
# policies whose score on 50 validation episodes (seeds that no evaluation and
# no training arena uses), success - 10 x danger-state rate, is within 0.05 of
# the best; policy_last.bin is the last (learner/policy_selector.h;
# docs/RESULTS.md section 23).
select_policy:
  validation_episodes: 50
stages:
  - name: stage1                # the paper's reward, continue mode
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25       # mix only pairs whose neighbour/obstacle slots hold the same objects
    beta_solver:
      tolerance: 2.0e-5         # M that binds on this energy scale (the reference 0.1 never does)
      learning_rate: 50.0       # learning_rate * M = 1e-3, the reference's relative step
  - name: stage2                # contact cost, stop mode, from stage1's checkpoint
    scenario: deploy/configs/experiments/scenario_10_stage2.yaml
    train_arrival_mode: stop
    env_steps: 150000
    warmup_env_steps: 0         # refill the buffer with the loaded policy, not random actions
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0
    sac:
      actor_learning_rate: 5.0e-5  # a sixth of stage 1's: the policy follows the critic as it learns the
                                   # new reward instead of collapsing first (docs/RESULTS.md section 21)
