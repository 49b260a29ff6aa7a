# mact_lab_emulator: simulated E-puck2 robots in the Box2D arena, presented as a lab
# presents real ones (gateway/emulator/lab_emulator.h). Every key is listed with its
# default; units in the comments. Read strictly: an unknown key is an error.
#
#   mact_lab_emulator -c deploy/configs/lab_emulator.yaml --robots 8 --robots-out robots.yaml
#   mact_lab_emulator --robots 5 --hide 2@10 --metrics-out metrics.csv
#
# Robot i (0..N-1) is: arena agent i, MocapPose.id i, WheelCmd.robot_id i, body
# <body_prefix>i, TCP port tcp_base_port + i. The robots never stop on their own:
# each drives at its last commanded wheel speeds, through its goal, until the
# emulator stops (SIGINT/SIGTERM).

# --- robots and arena ---
scenario: runs/lab_eval/scenario_5.yaml
                          # (arena, agents, danger, episode.arrival_radius, ...); the emulator
                          # runs it with arrival mode continue, free running, dt = 1/physics_rate
robots: 0                 # robots N, in [0, 64]; 0: the scenario's agents.num_agents (10).
                          # The real-robot demo: --robots 8; the small scenario: --robots 5
seed: 1                   # Arena::reset seed (starts, goals) and the mocap noise/drop stream; --seed
start_jitter: true       # false: the symmetric circle crossing (every robot facing its goal);
                          # true: the scenario's training jitter
physics_rate: 240         # Hz, in [10, 1000], >= mocap_rate; paced in real time

# --- motion capture out ---
mocap_rate: 120           # frames per second, in [1, 1000]
noise: 0.001              # m; Gaussian standard deviation on x and on y, in [0, 0.1]
yaw_noise: 0.01           # rad; Gaussian standard deviation on yaw, in [0, 1]
latency: 0.01             # s; capture to publish (frames are queued), in [0, 1]
drop: 0.01                # probability that a body's pose is missing from a frame, in [0, 1]
mocap_output: mact        # mact: mact/mocap (MocapPose: id, x, y, yaw, valid, stamp_ns = capture time)
                          # ros2: PoseStamped on rt/<ros2_prefix>/<body>/pose (vrpn_mocap's topics;
                          #       type geometry_msgs::msg::dds_::PoseStamped_, stamp = capture time)
                          # both: both
ros2_prefix: vrpn_mocap   # ROS 2 pose topics: /<ros2_prefix>/<body>/pose
body_prefix: epuck_       # body (tracker) name of robot i: <body_prefix>i
frame_id: world           # header.frame_id of the ROS 2 poses
hide: []                  # test hook, an occluded marker: robot id's poses stop from `after`
                          # seconds (simulated, since start) on, the robot keeps moving;
                          # e.g. [{id: 2, after: 10.0}] or ["2@10"]; also --hide ID@SECONDS

# --- commands in (all accepted; the newest per robot wins) ---
tcp_base_port: 41000      # E-puck2 Wi-Fi: robot i listens on 127.0.0.1:(tcp_base_port + i), one client
                          # at a time (a new one replaces it), 21-byte actuator packets; 0: any free
                          # port for each (see robots_out)
stop_on_link_loss: false  # false: like a real E-puck2 (no watchdog) a robot whose TCP client goes
                          # keeps its last speed; true: a link guard zeroes its wheels
cmd_vel_prefix: ""        # ROS 2 velocity commands: /<cmd_vel_prefix><body>/cmd_vel (Twist:
                          # linear.x m/s, angular.z rad/s)
domain: 0                 # DDS domain id, in [0, 232]; --domain
topic_prefix: mact/       # mact/ topics: <topic_prefix>mocap, <topic_prefix>wheel_cmd (m/s)

# --- files ---
robots_out: ""            # written once at start (atomically): ids, bodies, goals, starts, TCP
                          # endpoints, the YAML the gateway reads; "": none; --robots-out
metrics_out: ""           # per-robot CSV rewritten atomically every metrics_period and at exit:
                          # id,x,y,yaw,left,right,arrived,arrival_time,danger_steps,
                          # steps_before_arrival,collisions,min_clearance,commands,connected;
                          # "": none; --metrics-out
metrics_period: 0.5       # s between metrics_out rewrites, in [0.05, 3600]
