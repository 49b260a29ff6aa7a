# Held-out evaluation layouts (issue 12, "Generalisation to unseen arenas"):
# 8-10 robots (drawn per episode) in random arenas of 5-7 cylinders of
# 0.06-0.14 m radius, starts and goals as random pairs or head-on swaps (no
# circle crossing). Evaluate with
#   mact_evaluate --scenario deploy/configs/heldout_layouts.yaml ...
# What is held out: every arena itself. mact_evaluate draws each episode's
# cylinders, starts and goals from the evaluation seeds (common/rollout/evaluation.h,
# kEvaluationSeedBase), which no training run uses, so no evaluated arena is
# one a training episode saw (training on experiments/scenario_10_random.yaml
# draws from the same kind of ranges, with other seeds). The paper's fixed
# layout (deploy/configs/scenario_10.yaml) is not among them. Policies trained
# with the cylinders' radii in their observation are evaluated on
# heldout_layouts_radius.yaml: the same arenas, that observation. Sections 13
# and 14 of docs/RESULTS.md used 10 robots in every episode:
# experiments/heldout_layouts_10_agents.yaml.
base: deploy/configs/scenario_10.yaml
arena:
  random:
    enabled: true
    agents: [8, 10]                 # robots per episode, inclusive (the policy's 10 slots)
    obstacles: [5, 7]               # cylinders per episode, inclusive
    obstacle_radius: [0.06, 0.14]   # m, inclusive
    layouts: [pairs, swap]          # drawn uniformly per episode
    min_start_goal_distance: 1.0    # m
starts:
  jitter: false                     # evaluation: every robot starts facing its goal
