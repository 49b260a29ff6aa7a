# The held-out layouts as docs/RESULTS.md sections 13 and 14 measured them:
# 10 robots in every episode (heldout_layouts.yaml draws 8-10). A count range
# of one draws nothing, so these are the arenas of those sections bit for bit.
#   mact_evaluate ... --scenario deploy/configs/experiments/heldout_layouts_10_agents.yaml --episodes 50
base: deploy/configs/heldout_layouts.yaml
arena:
  random:
    agents: [10, 10]
