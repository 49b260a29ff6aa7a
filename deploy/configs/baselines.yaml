# Parameters of the classical baselines (common/baselines, docs/BASELINES.md).
# Every key is listed with its default; read strictly by
# mact::common::load_baselines_config: an unknown key is an error.
# Forces are dimensionless (1 = drive at v_max); distances in m, times in s.

apf:
  attractive_gain: 1.0        # attraction far from the goal
  slow_radius: 0.08           # m; attraction shrinks linearly inside this goal distance
  min_approach: 0.3           # smallest attraction factor near the goal, (0, 1]
  agent_gain: 0.15            # repulsion gain of agents
  agent_influence: 0.12       # m; clearance (centre distance - danger.agent_distance) where agents repel
  obstacle_gain: 0.15         # repulsion gain of cylinders
  obstacle_influence: 0.08    # m; clearance (centre distance - danger.obstacle_distance) where cylinders repel
  wall_gain: 0.1              # repulsion gain of walls
  wall_influence: 0.05        # m; clearance (centre distance - agent radius) where walls repel
  min_clearance: 0.005        # m; clearances floored at this before 1/rho
  tangential_ratio: 0.5       # vortex share of agent/cylinder repulsion (0 = plain APF)
  drive:
    heading_gain: 4.0         # 1/s; omega = gain * heading error
    min_speed: 0.0001         # m/s; below it only turn

orca:
  neighbour_distance: 0.4     # m; <= observation.perception_range
  max_neighbours: 6           # nearest neighbours used (the observation's K caps it)
  time_horizon: 2.0           # s; agents
  time_horizon_obstacle: 1.0  # s; cylinders and walls
  agent_margin: 0.01          # m; added to the agent radius (pairs keep 0.10 m > 0.08 m danger)
  obstacle_margin: 0.02       # m; agent + cylinder = max(0.04 + 0.10, 0.15 danger) + margin = 0.17 m
  wall_margin: 0.005          # m; extra for walls
  slow_radius: 0.05           # m; preferred speed falls linearly inside this goal distance
  deadlock_bias: 0.1          # share of the preferred velocity added to its right when neighbours are near
  detour_clearance: 0.02      # m; preferred velocity aims at the tangent of a blocking cylinder (+ this)
  roundabout_share: 0.5       # nearly head-on cylinders (line within this share of the radius) are passed counter-clockwise; 0 = far side
  drive:
    heading_gain: 4.0         # 1/s
    min_speed: 0.0001         # m/s
