# Experiment scenario (docs/RESULTS.md section 7d): the second training stage's
# reward. c_collision = -1.0 (a step in danger never pays: progress is at most
# 0.45 per step); a proximity cost of up to -0.2 per neighbour or obstacle in a
# 0.04 m band outside the danger distances; and, for training in stop mode
# (arrival ends the agent's episode, as in evaluation), r_arrival = 5.0 paid
# once, the discounted value of the paper's 0.05 per step inside the radius.
# This variant (section 7d): the proximity cost counts the other agents only,
# not the cylinders (the cylinder band made a detour a local optimum, 7b).
# MACT scenario: 10 E-puck2 robots crossing a 2 m x 2 m arena (DESIGN.md "Scenario").
# Every key is listed with its default; units in the comments. Read strictly by
# mact::common::load_scenario_config: an unknown key is an error.

arena:
  half_size: 1.0            # m; walls at x, y = +-half_size
  obstacles:                # static cylinders: centre (m) and radius (m); default crossing layout
    - {x: 0.0,   y: 0.0,   radius: 0.10}
    - {x: 0.45,  y: 0.20,  radius: 0.10}
    - {x: -0.45, y: -0.20, radius: 0.10}
    - {x: 0.20,  y: -0.45, radius: 0.10}
    - {x: -0.20, y: 0.45,  radius: 0.10}

agents:
  num_agents: 10            # N robots, in [1, 64]; must fit on the start circle
  radius: 0.04              # m; E-puck2 diameter 0.08 m
  v_max: 0.14               # m/s; wheel speed at action +-1
  wheel_radius: 0.0205      # m
  axle_length: 0.052        # m; omega = (v_right - v_left) / axle_length

starts:
  circle_radius: 0.85       # m; starts on this circle, goals antipodal
  jitter: true              # true for training, false for evaluation (symmetric crossing)
  angle_jitter: 0.1         # rad; uniform +-, start and goal independently
  radius_jitter: 0.05       # m; uniform +-, start and goal independently
  heading_jitter: 3.14159265358979  # rad; initial heading uniform +- around the goal direction

episode:
  dt: 0.032                 # s; control step = physics step
  max_steps: 1000           # step limit: a truncation, not a terminal
  arrival_radius: 0.03      # m; arrived when the centre is closer than this to the goal
  arrival_mode: stop        # stop: arrived agent stops, stays as an obstacle, its episode ends
                            # continue: agent keeps acting, r_arrival paid every step inside the radius
  arrival_terminal: true    # stop mode: the arrival transition is terminal

danger:
  agent_distance: 0.08      # m; centre distance to another agent
  obstacle_distance: 0.15   # m; centre distance to an obstacle centre (0.04 + 0.11)
  wall_contact_margin: 0.002  # m; gap to a wall counted as touching

reward:                     # r = w_goal*(d_prev - d) + r_arrival + c_collision * collisions
  w_goal: 100.0             # per m of progress
  r_arrival: 5.0            # EXPERIMENT: the paper (default) uses 0.05 on every step inside; trained in
                            # stop mode (arrival terminal) this is paid once: 0.05 / (1 - gamma) = 5
  c_collision: -1.0         # EXPERIMENT: per collision; the paper (default) uses -0.35
  c_proximity: -0.2         # EXPERIMENT: not in the paper (default 0)
  proximity_margin: 0.04    # EXPERIMENT: m (default 0)
  proximity_obstacles: false  # EXPERIMENT: agents only (default true)

observation:                # hashed into the observation spec
  perception_range: 0.4     # m; farther neighbours/obstacles are not observed
  max_neighbours: 6         # K nearest neighbours
  max_obstacles: 3          # M nearest obstacles
  goal_scale: 1.0           # m; goal vector divided by this
  goal_distance_clip: 2.0   # m
  near_goal_radius: 0.2     # m; near-goal feature min(d, r)/r

physics:
  velocity_iterations: 6    # Box2D velocity constraint iterations
  position_iterations: 2    # Box2D position constraint iterations
