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
  random:                   # a new random arena every episode (off: the obstacles above, circle crossing)
    enabled: false          # true: every reset(seed) draws cylinders, starts and goals from the seed;
                            # the obstacles list above is then not used
    obstacles: [5, 7]       # cylinders per episode, [min, max] inclusive, in [0, 64]
    obstacle_radius: [0.06, 0.14]  # m; each cylinder's radius, uniform in [min, max]
    wall_margin: 0.15       # m; pairs/swap starts and goals, and cylinder surfaces, keep this from the walls
    obstacle_gap: 0.12      # m; smallest gap between two cylinder surfaces
    clearance_margin: 0.02  # m; starts (and goals) pairwise > danger.agent_distance + this; a cylinder of
                            # radius r > max(its danger distance, r + agents.radius) + this from every start/goal
    layouts: [circle]       # drawn uniformly per episode: circle = the start circle below (its jitter),
                            # pairs = each robot a start and a goal anywhere, swap = robots 2k, 2k+1 swap places
    min_start_goal_distance: 1.0  # m; pairs and swap
    max_tries: 1000         # rejection-sampling bound per point / cylinder and per start-goal set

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
  obstacle_distance: 0.15   # m; centre distance to a 0.10 m cylinder's centre (0.10 + 0.04 + 0.01);
                            # a cylinder of radius r: 0.15 + (r - 0.10), the same clearance
  wall_contact_margin: 0.002  # m; gap to a wall counted as touching

reward:                     # r = w_goal*(d_prev - d) + r_arrival + c_collision * collisions
  w_goal: 100.0             # per m of progress
  r_arrival: 0.05           # on a step ending within arrival_radius
  c_collision: -0.35        # per collision (agent, obstacle or wall) on a step
  c_proximity: 0.0          # not in the paper (0 = off): shaping cost before contact, <= 0, times
                            # the sum over agents/obstacles of clamp((danger distance + margin - d) / margin, 0, 1)
  proximity_margin: 0.0     # m; width of that band outside the danger distances (> 0 when c_proximity is set)
  proximity_obstacles: true # the proximity cost counts obstacles too (false: other agents only)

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

safety_filter:              # common/sim/safety_filter.h; not in the paper, off by default
  enabled: false            # true: every action's forward speed is clamped so that no step brings a
                            # robot within its danger distance + margin of a robot, cylinder or wall
  margin: 0.005             # m kept beyond the danger distances
  gain: 0.5                 # share of the remaining gap one step may close (half each towards a moving robot)
