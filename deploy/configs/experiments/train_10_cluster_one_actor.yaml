# Experiment (docs/RESULTS.md section 35): the clocked cluster's recipe
# (train_10_cluster_clocked.yaml, the default of sections 32-37) with ONE
# actor stepping the recipe's 4 arenas, so
# each policy version buys that actor one step of its 4 arenas (the 4 env
# steps the learner's 4 updates per version stand for: policy_every 4 = 4
# env steps per policy x 1 actor x 1 update per env step). Read by
# experiments/cluster_10_one_actor.yaml.
base: deploy/configs/experiments/train_10_cluster_clocked.yaml
output_dir: runs/experiments/train_10_cluster_one_actor
service:
  env_steps_per_policy: 4       # EXPERIMENT (clocked 2: one step of an actor's 2 arenas)
