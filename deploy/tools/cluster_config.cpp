#include "deploy/tools/cluster_config.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "common/process/child_process.h"
#include "common/util/config_error.h"
#include "common/util/yaml_fields.h"

namespace mact::launch {
namespace {

constexpr double kMaxSeconds = 3600.0;

void read_role(common::FieldReader& parent, const std::string& key, RoleConfig& role,
               bool* enabled) {
  common::FieldReader reader = parent.child(key);
  reader.read("config", role.config);
  reader.read("program", role.program);
  reader.read("extra_args", role.extra_args);
  reader.read("stop_grace_seconds", role.stop_grace_seconds);
  reader.read("cpus", role.cpus);
  reader.read("idle_priority", role.idle_priority);
  if (enabled) reader.read("enabled", *enabled);
  reader.finish();
}

std::string text_field(const std::string& context, const std::string& field,
                       const std::string& value) {
  return context + "." + field + " = '" + value + "'";
}

void validate_role(const std::string& context, const RoleConfig& role, bool needs_config) {
  if (needs_config) {
    if (role.config.empty()) throw common::ConfigError(context + ".config: required");
    if (!std::filesystem::is_regular_file(role.config)) {
      throw common::ConfigError(text_field(context, "config", role.config) +
                                ": no such file (relative paths are from the folder mact_launch "
                                "runs in)");
    }
  }
  if (role.program.empty()) throw common::ConfigError(context + ".program: must not be empty");
  common::require_in_range(context, "stop_grace_seconds", role.stop_grace_seconds, 0.0, kMaxSeconds);
  common::require_cpu_list(context, "cpus", role.cpus);
}

std::chrono::milliseconds to_milliseconds(double seconds) {
  return std::chrono::milliseconds(std::llround(seconds * 1000.0));
}

std::string program_path(const std::string& bin_dir, const std::string& program) {
  const std::filesystem::path path(program);
  if (path.is_absolute() || bin_dir.empty()) return program;
  return (std::filesystem::path(bin_dir) / path).string();
}

void add_flag(std::vector<std::string>& argv, const std::string& flag, const std::string& value) {
  if (flag.empty()) return;
  argv.push_back(flag);
  argv.push_back(value);
}

ChildPlan make_plan(const ClusterConfig& c, const std::string& name, const RoleConfig& role,
                    int stop_order) {
  ChildPlan plan;
  plan.spec.name = name;
  plan.spec.log_path = (std::filesystem::path(c.output_dir) / "logs" / (name + ".log")).string();
  plan.spec.argv = {program_path(c.bin_dir, role.program)};
  plan.spec.cpus = role.cpus;
  plan.spec.idle_priority = role.idle_priority;
  add_flag(plan.spec.argv, c.flags.config, role.config);
  add_flag(plan.spec.argv, c.flags.domain, std::to_string(c.domain));
  if (c.seed >= 0) add_flag(plan.spec.argv, c.flags.seed, std::to_string(c.seed));
  plan.options.restart.policy = c.restart_policy;
  plan.options.restart.max_restarts = c.max_restarts;
  plan.options.restart.backoff = to_milliseconds(c.backoff_seconds);
  plan.options.restart.max_backoff = to_milliseconds(c.max_backoff_seconds);
  plan.options.stop_order = stop_order;
  plan.options.stop_grace = to_milliseconds(role.stop_grace_seconds);
  plan.options.terminate_grace = to_milliseconds(c.terminate_grace_seconds);
  return plan;
}

void append(std::vector<std::string>& argv, const std::vector<std::string>& extra) {
  argv.insert(argv.end(), extra.begin(), extra.end());
}

}  // namespace

void ClusterConfig::validate() const {
  const std::string c = source.empty() ? std::string("cluster") : source;
  if (output_dir.empty()) throw common::ConfigError(c + ".output_dir: must not be empty");
  common::require(domain >= 0 && domain <= 232, c, "domain", domain, "an integer in [0, 232]");
  common::require(seed >= -1, c, "seed", seed, "an integer >= 0 (or -1: each config's own)");
  const bool needs_config = !flags.config.empty();
  validate_role(c + ".learner", learner, needs_config);
  if (discriminator_enabled) validate_role(c + ".discriminator", discriminator, needs_config);
  validate_role(c + ".actors", actor, needs_config && actor_count > 0);
  common::require(actor_count >= 0 && actor_count <= 256, c + ".actors", "count", actor_count,
                  "an integer in [0, 256]");
  common::require(max_restarts >= 0, c + ".restart", "max_restarts", max_restarts, ">= 0");
  common::require_in_range(c + ".restart", "backoff_seconds", backoff_seconds, 0.0, kMaxSeconds);
  common::require_in_range(c + ".restart", "max_backoff_seconds", max_backoff_seconds,
                           backoff_seconds, kMaxSeconds);
  common::require_in_range(c, "terminate_grace_seconds", terminate_grace_seconds, 0.0, kMaxSeconds);
}

ClusterConfig load_cluster_config(const std::string& path) {
  ClusterConfig config;
  config.source = path;
  const YAML::Node root = common::load_yaml_file(path);
  common::FieldReader reader(root, path);
  reader.read("bin_dir", config.bin_dir);
  reader.read("output_dir", config.output_dir);
  reader.read("domain", config.domain);
  reader.read("seed", config.seed);
  reader.read("terminate_grace_seconds", config.terminate_grace_seconds);
  reader.read("pin_learner", config.pin_learner);
  read_role(reader, "learner", config.learner, nullptr);
  read_role(reader, "discriminator", config.discriminator, &config.discriminator_enabled);

  common::FieldReader actors = reader.child("actors");
  actors.read("count", config.actor_count);
  actors.read("config", config.actor.config);
  actors.read("program", config.actor.program);
  actors.read("extra_args", config.actor.extra_args);
  actors.read("stop_grace_seconds", config.actor.stop_grace_seconds);
  actors.read("cpus", config.actor.cpus);
  actors.read("idle_priority", config.actor.idle_priority);
  actors.finish();

  common::FieldReader restart = reader.child("restart");
  std::string policy = process::to_string(config.restart_policy);
  restart.read("policy", policy);
  try {
    config.restart_policy = process::parse_restart_policy(policy, restart.context() + ".policy");
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(e.what());
  }
  restart.read("max_restarts", config.max_restarts);
  restart.read("backoff_seconds", config.backoff_seconds);
  restart.read("max_backoff_seconds", config.max_backoff_seconds);
  restart.finish();

  common::FieldReader flags = reader.child("flags");
  flags.read("config", config.flags.config);
  flags.read("domain", config.flags.domain);
  flags.read("output_dir", config.flags.output_dir);
  flags.read("actor_id", config.flags.actor_id);
  flags.read("seed", config.flags.seed);
  flags.read("helper_cpus", config.flags.helper_cpus);
  flags.finish();

  reader.finish();
  config.validate();
  return config;
}

std::vector<ChildPlan> plan_children(const ClusterConfig& c) { return plan_children(c, allowed_cpus()); }

std::vector<ChildPlan> plan_children(const ClusterConfig& config, const std::vector<int>& cpus) {
  ClusterConfig c = config;
  std::vector<int> helper_cpus;  // the learner's update helper thread (pin_learner)
  if (c.pin_learner && cpus.size() >= 2) {
    const std::vector<int> rest(cpus.begin(), cpus.end() - 1);
    if (c.learner.cpus.empty()) {
      c.learner.cpus = {cpus.back()};
      helper_cpus = rest;
    }
    if (c.discriminator.cpus.empty()) c.discriminator.cpus = rest;
    if (c.actor.cpus.empty()) c.actor.cpus = rest;
  }
  std::vector<ChildPlan> plans;
  // Stop order: actors (0) first, so no new transitions arrive while the
  // learner writes its checkpoint; the learner (2) last.
  ChildPlan learner = make_plan(c, "learner", c.learner, 2);
  add_flag(learner.spec.argv, c.flags.output_dir, c.output_dir);
  if (!helper_cpus.empty()) add_flag(learner.spec.argv, c.flags.helper_cpus, process::cpu_list(helper_cpus));
  append(learner.spec.argv, c.learner.extra_args);
  plans.push_back(std::move(learner));
  if (c.discriminator_enabled) {
    ChildPlan discriminator = make_plan(c, "discriminator", c.discriminator, 1);
    append(discriminator.spec.argv, c.discriminator.extra_args);
    plans.push_back(std::move(discriminator));
  }
  for (int k = 1; k <= c.actor_count; ++k) {
    ChildPlan actor = make_plan(c, "actor_" + std::to_string(k), c.actor, 0);
    add_flag(actor.spec.argv, c.flags.actor_id, std::to_string(k));
    append(actor.spec.argv, c.actor.extra_args);
    plans.push_back(std::move(actor));
  }
  return plans;
}

}  // namespace mact::launch
