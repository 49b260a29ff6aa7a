#pragma once
/// The scenario definition: every number the paper fixes (arena, robots,
/// thresholds, reward weights) as a documented default with units. One source
/// of truth: the simulator, reward, observation spec, baselines and gateway all
/// read these fields. Validated once (validate()) when an Arena is built.

#include <string>
#include <vector>

#include "common/sim/types.h"
#include "common/util/yaml_fields.h"

namespace mact::common {

/// What happens to an agent that reaches its goal (distance < arrival_radius).
enum class ArrivalMode {
  /// The agent stops and stays as a static obstacle; its episode ends at the
  /// arrival step (terminal iff EpisodeConfig::arrival_terminal). Evaluation
  /// and real robots use this.
  kStop,
  /// The agent keeps acting; eq. 5 pays r_arrival on every step it ends inside
  /// the radius; its transitions are never terminal.
  kContinue,
};

/// "stop" / "continue".
const char* to_string(ArrivalMode mode);
/// Parses "stop" / "continue"; throws ConfigError naming `field` otherwise.
ArrivalMode parse_arrival_mode(const std::string& text, const std::string& field);

/// The default crossing layout: one cylinder at the centre and four in a
/// pinwheel around it, all 0.10 m radius, clear of the 0.85 m start circle.
std::vector<Obstacle> default_obstacle_layout();

/// How an episode of a random arena places its starts and goals
/// (RandomArenaConfig::layouts). Pairs and swap points lie in the placement
/// square |x|, |y| <= half_size - wall_margin.
enum class StartLayout {
  /// Today's circle crossing: starts on starts.circle_radius, goals antipodal,
  /// with starts.jitter as configured (the same draws as the fixed arena).
  kCircle,
  /// Every agent its own start and goal, uniform in the placement square, at
  /// least min_start_goal_distance apart.
  kPairs,
  /// Agents 2k and 2k+1 exchange positions: two points uniform in the
  /// placement square, at least min_start_goal_distance apart, one agent's
  /// start is the other's goal (a head-on swap). With an odd number of agents
  /// the last one gets a pairs-style start and goal.
  kSwap,
};

/// "circle" / "pairs" / "swap".
const char* to_string(StartLayout layout);
/// Parses "circle" / "pairs" / "swap"; throws ConfigError naming `field` otherwise.
StartLayout parse_start_layout(const std::string& text, const std::string& field);

/// Per-episode random arenas (arena.random; off by default: the fixed
/// arena.obstacles and the circle crossing, bit-identical to before it
/// existed). When enabled, every reset(seed) draws from the seed alone: the
/// layout kind (uniform over `layouts`), then the starts and goals, then the
/// number of cylinders (uniform in [min_obstacles, max_obstacles]) and each
/// cylinder's radius (uniform in [min_obstacle_radius, max_obstacle_radius])
/// and centre, by rejection sampling; arena.obstacles is not used.
///
/// Constraints (every distance between centres, metres; c = clearance_margin):
/// - starts pairwise > danger.agent_distance + c apart, goals too (a swap's
///   two points are both a start and a goal);
/// - a cylinder of radius r is more than max(danger.obstacle_danger_distance(r),
///   r + agents.radius) + c from every start and goal (measured to the jittered
///   positions, so the circle's jitter is included), its surface at least
///   obstacle_gap from every other cylinder's and at least wall_margin from
///   the walls;
/// - pairs/swap starts and goals at least wall_margin from the walls.
/// Bounded tries, never a loop: a start/goal set is drawn point by point, each
/// point up to max_tries draws; a set that fails is redrawn whole, up to
/// max_tries times, after which the episode deterministically falls back to
/// the circle layout. A cylinder that finds no place in max_tries draws is
/// left out (the episode has fewer cylinders). validate() rejects ranges that
/// cannot fit (packing bounds), so with valid configs neither fallback is
/// expected; RandomLayout reports both.
struct RandomArenaConfig {
  /// Draw a new arena every episode.
  bool enabled = false;
  /// Number of cylinders per episode, inclusive range, in [0, 64].
  int min_obstacles = 5;
  int max_obstacles = 7;
  /// Cylinder radius, metres, inclusive range, positive.
  double min_obstacle_radius = 0.06;
  double max_obstacle_radius = 0.14;
  /// Starts, goals (pairs, swap) and cylinder surfaces keep at least this
  /// from the walls, metres; > agents.radius + danger.wall_contact_margin.
  double wall_margin = 0.15;
  /// Smallest gap between two cylinder surfaces, metres, >= 0 (0.12 leaves a
  /// robot room to pass between them outside both danger distances).
  double obstacle_gap = 0.12;
  /// Added to every clearance above, metres, >= 0.
  double clearance_margin = 0.02;
  /// Start and goal layouts drawn from, uniformly per episode; not empty.
  std::vector<StartLayout> layouts = {StartLayout::kCircle};
  /// Pairs and swap: smallest start-goal distance, metres, > 0 and at most
  /// the side of the placement square, 2 (half_size - wall_margin).
  double min_start_goal_distance = 1.0;
  /// Rejection-sampling bound (see above), in [1, 1000000].
  int max_tries = 1000;
  /// Robots per episode, inclusive range (`agents: [min, max]`); 0, 0 (the
  /// default) = all agents.num_agents in every episode. When set,
  /// 1 <= min <= max <= agents.num_agents: with min < max each episode first
  /// draws its count n (uniform), then everything above for n robots. Agents
  /// 0..n-1 take part; the others sit the episode out: no body, zero
  /// observation rows, no transitions (StepResult::active_before 0), not in
  /// the metrics (Arena::episode_agents()).
  int min_agents = 0;
  int max_agents = 0;
};

struct ArenaConfig {
  /// Half the side of the square arena, metres: walls at x, y = +-half_size.
  double half_size = 1.0;
  /// Static cylinders (centre and radius in metres); the arena of every
  /// episode unless random.enabled.
  std::vector<Obstacle> obstacles = default_obstacle_layout();
  /// Per-episode random cylinders and start/goal layouts; off by default.
  RandomArenaConfig random;
};

struct AgentConfig {
  /// Number of robots N (the paper uses 5 or 10), in [1, 64].
  int num_agents = 10;
  /// Robot body radius, metres (E-puck2: diameter 0.08 m).
  double radius = 0.04;
  /// Wheel speed at action +-1, metres per second.
  double v_max = 0.14;
  /// Wheel radius, metres (converts wheel speed to wheel angular speed on robots).
  double wheel_radius = 0.0205;
  /// Distance between the wheels, metres: omega = (v_right - v_left) / axle_length.
  double axle_length = 0.052;
};

struct StartConfig {
  /// Radius of the circle the starts lie on, metres; goals are antipodal.
  double circle_radius = 0.85;
  /// Jitter on (training) or off (evaluation: the symmetric circle crossing).
  bool jitter = true;
  /// Per-agent uniform angular jitter of start and goal (independently), radians.
  double angle_jitter = 0.1;
  /// Per-agent uniform radial jitter of start and goal (independently), metres.
  double radius_jitter = 0.05;
  /// Uniform jitter of the initial heading around the goal direction, radians
  /// (pi = any heading). Without jitter every agent starts facing its goal.
  double heading_jitter = 3.14159265358979323846;
};

struct EpisodeConfig {
  /// Control step, seconds (one action, one physics step).
  double dt = 0.032;
  /// Step limit; reaching it is a truncation, not a terminal.
  int max_steps = 1000;
  /// Goal reached when the centre is closer than this, metres.
  double arrival_radius = 0.03;
  ArrivalMode arrival_mode = ArrivalMode::kStop;
  /// Stop mode only: the arrival step's transition is terminal (else it is the
  /// agent's last transition, not terminal, i.e. a truncation).
  bool arrival_terminal = true;
  /// Free running: the episode never ends (done() stays false, max_steps is
  /// not a limit, no transition is terminal or truncated); requires
  /// arrival_mode continue, so every robot keeps driving at its action
  /// whether or not it has arrived, as real robots do. For programs that
  /// simulate real robots (the lab emulator); not read from scenario files,
  /// off for training and evaluation.
  bool free_running = false;
};

struct DangerConfig {
  /// Danger when the centre distance to another agent is below this, metres.
  double agent_distance = 0.08;
  /// Danger when the centre distance to a cylinder of kReferenceObstacleRadius
  /// (0.10 m) is below this, metres (R_agent + R_col = 0.04 + 0.11: the
  /// cylinder's radius + the robot's + 0.01 m). A cylinder of another radius r
  /// keeps the same clearance: obstacle_danger_distance(r).
  double obstacle_distance = 0.15;
  static constexpr double kReferenceObstacleRadius = 0.10;
  /// The danger distance (to the centre) of a cylinder of radius r, metres:
  /// obstacle_distance + (r - 0.10), exactly obstacle_distance at r = 0.10.
  double obstacle_danger_distance(double radius) const {
    return obstacle_distance + (radius - kReferenceObstacleRadius);
  }
  /// "Touching a wall": the gap between the body and a wall is at most this,
  /// metres (Box2D keeps resting contacts a fraction of a millimetre apart).
  double wall_contact_margin = 0.002;
};

/// Eq. 5: r = w_goal*(|p_{t-1}-g| - |p_t-g|) + r_arrival + c_collision * collisions.
struct RewardConfig {
  /// Weight of the progress term, per metre of progress.
  double w_goal = 100.0;
  /// Paid on a step that ends within arrival_radius of the goal.
  double r_arrival = 0.05;
  /// Added per collision (agent, obstacle or wall in danger range) on a step; <= 0.
  double c_collision = -0.35;
  /// Not in the paper (0 = off, the default): a shaping cost before contact,
  /// c_proximity * sum of clamp((danger distance + proximity_margin - d) /
  /// proximity_margin, 0, 1) over the other agents (danger.agent_distance) and
  /// the obstacles (danger.obstacle_distance) at centre distance d; <= 0.
  double c_proximity = 0.0;
  /// Width of the shaping band outside the danger distances, metres, >= 0;
  /// must be > 0 when c_proximity != 0.
  double proximity_margin = 0.0;
  /// Whether the proximity cost also counts the obstacles (true, the default)
  /// or only the other agents (false). Danger and collisions count both either way.
  bool proximity_obstacles = true;
  /// Not in the paper (0 = off, the default): added to the reward of a
  /// terminal arrival step (stop mode with episode.arrival_terminal), >= 0.
  /// r_arrival * gamma / (1 - gamma) makes arriving worth what continue mode
  /// pays for staying inside the radius (4.95 at gamma 0.99 and r_arrival
  /// 0.05), so stop-mode training (arrived robots parked as static obstacles,
  /// as in evaluation) gives the goal its value instead of the 0.05 that
  /// let the policy hover short of it (docs/RESULTS.md section 1).
  double terminal_arrival_bonus = 0.0;
};

struct ObservationConfig {
  /// Neighbours and obstacles farther than this (centre distance) are not observed, metres.
  double perception_range = 0.4;
  /// K nearest neighbours observed, in [0, 32].
  int max_neighbours = 6;
  /// M nearest obstacles observed, in [0, 32].
  int max_obstacles = 3;
  /// The goal vector is divided by this, metres.
  double goal_scale = 1.0;
  /// The goal distance feature is min(d, goal_distance_clip) / goal_scale, metres.
  double goal_distance_clip = 2.0;
  /// The near-goal feature is min(d, near_goal_radius) / near_goal_radius, metres.
  double near_goal_radius = 0.2;
  /// Each observed cylinder's radius in its slot, cylinders ranked and
  /// perceived by surface distance (ObservationSpec::obstacle_radius): for
  /// arenas whose cylinders differ in size. Off: the paper's observation.
  bool obstacle_radius = false;
};

struct PhysicsConfig {
  /// Box2D velocity constraint iterations per step, in [1, 50].
  int velocity_iterations = 6;
  /// Box2D position constraint iterations per step, in [1, 50].
  int position_iterations = 2;
};

/// The safety filter (common/sim/safety_filter.h): the forward speed of every
/// action is clamped so that no step brings a robot's centre within the danger
/// distance + margin of another robot, a cylinder or a wall.
struct SafetyFilterConfig {
  /// Off by default: the policy's action is executed as it is.
  bool enabled = false;
  /// Metres kept beyond the danger distances, >= 0.
  double margin = 0.005;
  /// Share of the remaining gap (beyond the danger distance + margin) one step
  /// may close, in (0, 1]; towards another moving robot each takes half of it.
  double gain = 0.5;
};

struct ScenarioConfig {
  ArenaConfig arena;
  AgentConfig agents;
  StartConfig starts;
  EpisodeConfig episode;
  DangerConfig danger;
  RewardConfig reward;
  ObservationConfig observation;
  PhysicsConfig physics;
  SafetyFilterConfig safety_filter;

  /// Largest yaw rate, radians per second: 2 v_max / axle_length.
  double omega_max() const { return 2.0 * agents.v_max / agents.axle_length; }
  /// Steps needed to cover `distance` metres at v_max: ceil(distance / (v_max dt)).
  int min_steps_for(double distance) const;

  /// Throws ConfigError naming the field and the value on the first field that
  /// is not finite and in range, including geometric consistency (N fits on the
  /// start circle, obstacles clear of it, starts inside the walls).
  void validate() const;
};

/// One line naming the arena of a scenario, for logs and result files, e.g.
/// "fixed arena: 5 cylinders, circle crossing (jitter)" or "random arenas:
/// 5-7 cylinders of 0.06-0.14 m, layouts pairs+swap".
std::string describe_arena(const ScenarioConfig& config);

/// Reads a scenario YAML strictly: missing keys keep defaults, unknown keys
/// and unreadable values throw ConfigError naming the file and field. Validates.
ScenarioConfig load_scenario_config(const std::string& path);
/// Same, from an already parsed node; `context` names the source in messages.
ScenarioConfig scenario_config_from_yaml(const YAML::Node& node, const std::string& context);

}  // namespace mact::common
