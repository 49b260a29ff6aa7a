#include "gateway/gateway_core.h"

#include <cmath>
#include <limits>

#include "common/sim/observation.h"

namespace mact::gateway {

GatewayCore::GatewayCore(const GatewayConfig& config)
    : config_(config),
      spec_(common::make_observation_spec(config.scenario)),
      robots_(config.robots.size(), Robot{VelocityEstimator(config.mocap.estimator)}),
      safety_(config.safety, static_cast<int>(config.robots.size())) {
  const std::size_t n = robots_.size();
  neighbours_.reserve(n);
  acting_.reserve(n);
  known_index_.assign(n, -1);
  obs_row_.assign(n, -1);
  commands_.resize(n);
  obs_.resize(static_cast<Eigen::Index>(n), spec_.dim());
  actions_.resize(static_cast<Eigen::Index>(n), 2);
  safety_robots_.reserve(n);
  filtered_actions_.reserve(2 * n);
}

std::optional<int> GatewayCore::robot_by_id(std::uint32_t id) const {
  for (std::size_t i = 0; i < config_.robots.size(); ++i) {
    if (config_.robots[i].id == id) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> GatewayCore::robot_by_body(const std::string& body) const {
  for (std::size_t i = 0; i < config_.robots.size(); ++i) {
    if (config_.robots[i].body == body) return static_cast<int>(i);
  }
  return std::nullopt;
}

bool GatewayCore::on_pose(int robot, double capture_time, double x, double y, double yaw, double received) {
  if (robot < 0 || robot >= num_robots()) {
    ++counters_.poses_ignored;
    return false;
  }
  const MocapFrameTransform& frame = config_.mocap.frame;
  const common::Vec2 p = to_arena(frame, x, y);
  Robot& r = robots_[static_cast<std::size_t>(robot)];
  if (!r.estimator.add(PoseSample{capture_time, p.x, p.y, yaw_to_arena(frame, yaw)})) {
    ++counters_.poses_ignored;
    return false;
  }
  r.received = received;
  ++counters_.poses;
  return true;
}

void GatewayCore::on_estop(const std::string& source, bool active) { estop_.apply(source, active); }

bool GatewayCore::set_policy(std::unique_ptr<common::Policy> policy, std::uint64_t version, std::string& why) {
  if (!policy) {
    why = "no policy";
    ++counters_.policies_refused;
    return false;
  }
  const std::uint64_t hash = policy->obs_spec_hash();
  if (hash != 0 && hash != spec_.hash()) {
    why = "observation-spec hash " + std::to_string(hash) + " is not the lab's " + std::to_string(spec_.hash());
    ++counters_.policies_refused;
    return false;
  }
  policy_ = std::move(policy);
  policy_version_ = version;
  ++counters_.policies_applied;
  return true;
}

std::string GatewayCore::policy_name() const { return policy_ ? policy_->name() : "none"; }

std::optional<common::AgentKinematics> GatewayCore::kinematics(int robot) const {
  return robots_[static_cast<std::size_t>(robot)].estimator.estimate();
}

double GatewayCore::last_pose_received(int robot) const {
  return robots_[static_cast<std::size_t>(robot)].received;
}

const std::vector<RobotCommand>& GatewayCore::step(double now) {
  ++counters_.steps;
  const int n = num_robots();
  const double timeout = config_.safety.stale_pose_timeout;
  // Every robot ever seen is a neighbour (a stale one where it was last seen,
  // standing: the safety layer stopped it); fresh ones act.
  neighbours_.clear();
  acting_.clear();
  std::vector<int>& acting = acting_;
  std::vector<int>& known_index = known_index_;
  for (int i = 0; i < n; ++i) {
    known_index[static_cast<std::size_t>(i)] = -1;
    obs_row_[static_cast<std::size_t>(i)] = -1;
    const Robot& r = robots_[static_cast<std::size_t>(i)];
    std::optional<common::AgentKinematics> k = r.estimator.estimate();
    if (!k) continue;
    const bool fresh = now - r.received <= timeout;
    if (!fresh) k->v = k->omega = k->vx = k->vy = 0.0;
    known_index[static_cast<std::size_t>(i)] = static_cast<int>(neighbours_.size());
    neighbours_.push_back(common::NeighbourState{*k, safety_.arrived(i)});
    if (fresh && policy_) acting.push_back(i);
  }
  if (!acting.empty()) {
    obs_.resize(static_cast<Eigen::Index>(acting.size()), spec_.dim());
    for (std::size_t a = 0; a < acting.size(); ++a) {
      const int i = acting[a];
      const int known = known_index[static_cast<std::size_t>(i)];
      obs_row_[static_cast<std::size_t>(i)] = static_cast<int>(a);
      common::ObservationInput input;
      input.self = neighbours_[static_cast<std::size_t>(known)].kinematics;
      input.goal = config_.robots[static_cast<std::size_t>(i)].goal;
      input.agents = neighbours_;
      input.self_index = known;
      input.obstacles = config_.scenario.arena.obstacles;
      input.arena_half_size = config_.scenario.arena.half_size;
      common::build_observation(spec_, input, obs_.row(static_cast<Eigen::Index>(a)).data());
    }
    policy_->act(obs_, actions_);
    if (config_.scenario.safety_filter.enabled) apply_safety_filter(acting);
  }
  std::size_t a = 0;
  for (int i = 0; i < n; ++i) {
    Robot& r = robots_[static_cast<std::size_t>(i)];
    SafetyInput in;
    in.now = now;
    in.pose_time = r.received;
    if (const int known = known_index[static_cast<std::size_t>(i)]; known >= 0) {
      const common::AgentKinematics& k = neighbours_[static_cast<std::size_t>(known)].kinematics;
      in.position = {k.x, k.y};
    }
    in.goal = config_.robots[static_cast<std::size_t>(i)].goal;
    in.have_policy = policy_ != nullptr;
    in.estop = estop_.active();
    if (a < acting.size() && acting[a] == i) {
      const float* action = config_.scenario.safety_filter.enabled
                                ? filtered_actions_.data() + 2 * known_index[static_cast<std::size_t>(i)]
                                : actions_.row(static_cast<Eigen::Index>(a)).data();
      in.desired = common::action_to_wheel_speeds(action, config_.scenario.agents.v_max);
      ++a;
    }
    const double dt = r.last_command_time > -1e299 ? now - r.last_command_time : config_.period();
    r.last_command_time = now;
    const SafetyOutput out = safety_.filter(i, in, dt);
    RobotCommand& c = commands_[static_cast<std::size_t>(i)];
    c.robot_id = config_.robots[static_cast<std::size_t>(i)].id;
    c.speeds = out.speeds;
    c.reasons = out.reasons;
    c.policy_version = policy_version_;
    c.step = counters_.steps;
  }
  return commands_;
}

void GatewayCore::apply_safety_filter(const std::vector<int>& acting) {
  // Every tracked robot is in the filter's scene; those that act this step
  // (fresh pose, not arrived) move, the others stand. actions_ keeps the
  // policy's actions (lab transitions record those, as the simulator's do).
  const std::size_t known = neighbours_.size();
  safety_robots_.resize(known);
  filtered_actions_.assign(2 * known, 0.0F);
  for (std::size_t k = 0; k < known; ++k) {
    const common::AgentKinematics& kin = neighbours_[k].kinematics;
    safety_robots_[k] = {kin.x, kin.y, kin.heading, false};
  }
  for (std::size_t a = 0; a < acting.size(); ++a) {
    const int i = acting[a];
    const auto k = static_cast<std::size_t>(known_index_[static_cast<std::size_t>(i)]);
    safety_robots_[k].moving = !safety_.arrived(i);
    filtered_actions_[2 * k] = actions_(static_cast<Eigen::Index>(a), 0);
    filtered_actions_[2 * k + 1] = actions_(static_cast<Eigen::Index>(a), 1);
  }
  const common::SafetyScene scene{safety_robots_, config_.scenario.arena.obstacles,
                                  config_.scenario.arena.half_size, config_.period()};
  counters_.actions_filtered +=
      static_cast<std::uint64_t>(common::filter_actions(config_.scenario, scene, filtered_actions_.data()));
}

const std::vector<RobotCommand>& GatewayCore::stop_all() {
  ++counters_.steps;
  for (int i = 0; i < num_robots(); ++i) {
    RobotCommand& c = commands_[static_cast<std::size_t>(i)];
    c.robot_id = config_.robots[static_cast<std::size_t>(i)].id;
    c.speeds = {};
    c.reasons = kStopShutdown;
    c.policy_version = policy_version_;
    c.step = counters_.steps;
    obs_row_[static_cast<std::size_t>(i)] = -1;
  }
  return commands_;
}

std::span<const float> GatewayCore::observation(int robot) const {
  const int row = obs_row_[static_cast<std::size_t>(robot)];
  if (row < 0) return {};
  return {obs_.row(row).data(), static_cast<std::size_t>(spec_.dim())};
}

void GatewayCore::lab_steps(std::vector<LabRobotStep>& out) const {
  out.resize(robots_.size());
  for (int i = 0; i < num_robots(); ++i) {
    LabRobotStep& s = out[static_cast<std::size_t>(i)];
    const RobotCommand& c = commands_[static_cast<std::size_t>(i)];
    s.obs = observation(i);
    // The position step() used: known_index_ and neighbours_ are still this step's.
    const int known = known_index_[static_cast<std::size_t>(i)];
    s.has_position = known >= 0;
    if (s.has_position) {
      const common::AgentKinematics& k = neighbours_[static_cast<std::size_t>(known)].kinematics;
      s.position = {k.x, k.y};
    }
    s.goal = config_.robots[static_cast<std::size_t>(i)].goal;
    s.reasons = c.reasons;
    s.speeds = c.speeds;
    s.policy_version = c.policy_version;
  }
}

}  // namespace mact::gateway
