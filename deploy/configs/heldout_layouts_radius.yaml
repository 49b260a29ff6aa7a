# The held-out layouts of heldout_layouts.yaml (the same arenas, episode for
# episode) observed with each cylinder's radius (observation.obstacle_radius):
# for policies trained with that observation, and for APF and ORCA planning
# with each cylinder's own size. A policy trained without it is refused here
# (another observation spec), and one trained with it is refused there.
#   mact_evaluate --policy apf --policy orca --policy NAME=FILE \
#     --scenario deploy/configs/heldout_layouts_radius.yaml --episodes 50
base: deploy/configs/heldout_layouts.yaml
observation:
  obstacle_radius: true
