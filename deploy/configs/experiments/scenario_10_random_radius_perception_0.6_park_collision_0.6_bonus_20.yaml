# Experiment scenario (docs/RESULTS.md section 34): the parked arrival with a
# contact dearer than a step's progress (..._park_collision_0.6.yaml) and an
# arrival worth four times more (20 in all): waiting then costs more against
# arriving (as a cost per step before arrival would).
base: deploy/configs/experiments/scenario_10_random_radius_perception_0.6_park_collision_0.6.yaml
reward:
  terminal_arrival_bonus: 19.95  # EXPERIMENT (the park scenarios: 4.95)
