# mact_gateway: E-puck2 robots driven by a policy from mocap poses (docs/LAB.md).
# Every key is optional (defaults as written here) and read strictly: an
# unknown key is an error naming it. Paths are relative to the working
# directory, as in every MACT config.

# The lab: walls (arena.half_size), the obstacle map (arena.obstacles, arena
# frame), robot radius, v_max, axle, arrival radius and the observation spec
# the policy was trained with. agents.num_agents is set to the robots' count.
scenario: deploy/configs/scenario_10.yaml
baselines: deploy/configs/baselines.yaml   # APF / ORCA parameters, for policy spec apf or orca

# One entry per robot: id (mact/mocap id, mact/wheel_cmd robot_id), body
# (the mocap body name: ROS 2 input rt/<ros2_prefix>/<body>/pose, cmd_vel
# rt/<body>/cmd_vel), goal (arena frame, m), tcp (E-puck2 Wi-Fi address,
# port 1000 on a real robot; omit for none). Or, instead of robots:
# robots_file: a YAML file holding a robots: list (mact_lab_emulator writes
# one), also given on the command line with --robots.
robots:
  - {id: 0, body: epuck_0, goal: [0.85, 0.0]}   # a real robot adds e.g. tcp: "192.168.1.100:1000"

policy:
  # file: the pinned `spec`, never swapped (the default: the lab decides).
  # promoted: start from `spec` (robots stay stopped if it is empty) and swap
  #   to each policy promoted on purpose with mact_promote (mact/promoted_policy).
  # live: follow the training policy on mact/policy (explicit opt-in).
  source: file
  # NAME[=FILE]: apf, orca, go_to_goal, or a learned policy NAME=policy.bin
  # (Table 1's 10-agent MACT policy below).
  spec: mact=docs/results/final/10_mact_s1/policy.bin

mocap:
  input: mact               # mact: mact/mocap (MocapPose, id = robot id); ros2: PoseStamped per body
  ros2_prefix: vrpn_mocap   # ros2 input: rt/<ros2_prefix>/<body>/pose (best-effort readers match vrpn_mocap)
  frame:                    # arena = R(rotation) * (scale * p_mocap) + offset; yaw + rotation
    offset: [0.0, 0.0]      # m
    rotation_deg: 0.0
    scale: 1.0              # mocap units to metres (0.001 for millimetres)
  estimator:                # velocities from the pose stream: a line fitted over a window
    window: 0.12            # s of poses fitted (measured trade-off of noise and lag: velocity_estimator.h)
    min_samples: 3          # fewer in the window: velocities 0
    min_span: 0.02          # s; samples spanning less: velocities 0
    max_gap: 0.1            # s; a longer silence restarts the fit

outputs:                    # any of them
  wheel_cmd: true           # mact/wheel_cmd (also what mact_watchdog watches)
  cmd_vel: false            # ROS 2 rt/<body>/cmd_vel (geometry_msgs Twist), for the e-puck ROS 2 driver
  tcp: true                 # E-puck2 Wi-Fi to every robot with a tcp address
  max_steps_per_second: 1100  # motor speed clamp, steps/s (the firmware's limit is 1100)
  reconnect_interval: 0.5   # s between connection attempts to a robot
  connect_timeout: 1.0      # s a connection attempt may stay pending (never blocks the other robots)

safety:
  stale_pose_timeout: 0.15  # s without a pose of a robot: zero speeds to it
  max_wheel_speed: 0.14     # m/s per wheel (default: the scenario's v_max)
  max_wheel_acceleration: 2.0  # m/s^2 per wheel on policy commands (stops are immediate)
  geofence_half_size: 0.97  # m; a robot whose centre leaves |x|, |y| <= this is stopped (latched)
  arrival_radius: 0.03      # m; an arrived robot stops and stays stopped (default: the scenario's)

# The robots' own transitions on mact/transitions, so a lab run feeds a
# learner like any actor (docs/LAB.md "Feeding the learner"). Each control
# step a robot drives under the policy is one transition: the observation the
# policy saw, the wheel speeds the safety layer let through (as an action),
# eq. 5's reward from the mocap positions, the next step's observation.
# Arrival is terminal (scenario episode.arrival_terminal); any other stop ends
# the robot's episode truncated and the next one gets a new episode id. The
# chunks carry the policy's version: 0 for a pinned file (the learner's
# "random warm-up" version, always accepted unless it sets max_policy_lag),
# the learner's own for policy.source live, and for promoted the version
# mact_promote gave it (a promoted file's default is Unix seconds, which no
# learner has published: it drops those chunks; promote with --version N).
transitions:
  publish: false            # off by default
  actor_id: 1000            # chunks' actor_id, >= 1: pick one no simulated actor uses
  chunk_length: 50          # steps per chunk at most, 1..10000 (a chunk also ends with its episode)

control_period: 0           # s between control steps; 0 = the scenario's dt (0.032 s, as trained)
domain: 0                   # DDS domain id
topic_prefix: mact/
status_period: 2.0          # s between status lines
