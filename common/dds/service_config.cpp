#include "common/dds/service_config.h"

#include "common/dds/topics.h"
#include "common/util/config_error.h"

namespace mact::common::dds {

void ServiceConfig::validate() const {
  const std::string c = "service";
  require(domain <= 232, c, "domain", domain, "in [0, 232]");
  topic_name(topic_prefix, "x");  // throws ConfigError on a bad prefix
  require(chunk_length >= 1 && chunk_length <= 10000, c, "chunk_length", chunk_length, "in [1, 10000]");
  require(policy_every >= 1, c, "policy_every", policy_every, ">= 1");
  require(checkpoint_every >= 1, c, "checkpoint_every", checkpoint_every, ">= 1");
  require(rate_error_buffer >= 1.0, c, "rate_error_buffer", rate_error_buffer, ">= 1");
  require(staging_high_water >= 1 && staging_high_water <= 100000, c, "staging_high_water", staging_high_water,
          "in [1, 100000]");
  require_non_negative(c, "env_steps_per_policy", env_steps_per_policy);
  require_positive(c, "pace_stall", pace_stall);
  require_positive(c, "stats_period", stats_period);
  require_non_negative(c, "update_count_period", update_count_period);
  require_positive(c, "beta_period", beta_period);
  require_positive(c, "discriminator_steps_per_second", discriminator_steps_per_second);
  require(update_threads >= 0 && update_threads <= 2, c, "update_threads", update_threads, "0 (auto), 1 or 2");
  require_cpu_list(c, "update_helper_cpus", update_helper_cpus);
}

const char* to_string(BackgroundEvaluation mode) {
  switch (mode) {
    case BackgroundEvaluation::kOff:
      return "off";
    case BackgroundEvaluation::kNormal:
      return "normal";
    case BackgroundEvaluation::kIdle:
      return "idle";
  }
  return "?";
}

BackgroundEvaluation parse_background_evaluation(const std::string& text, const std::string& field) {
  if (text == "off") return BackgroundEvaluation::kOff;
  if (text == "normal") return BackgroundEvaluation::kNormal;
  if (text == "idle") return BackgroundEvaluation::kIdle;
  throw ConfigError(field + " = '" + text + "': must be 'idle', 'normal' or 'off'");
}

void mark_trainer_keys(FieldReader& root) {
  for (const char* key : {"algorithm", "scenario", "train_arrival_mode", "seed", "env_steps", "num_arenas",
                          "warmup_env_steps", "updates_per_env_step", "learning_starts", "eval_every",
                          "eval_episodes", "buffer_capacity", "discriminator_every", "progress_seconds",
                          "output_dir", "init_checkpoint", "sac", "mixup", "energy_model", "beta_solver",
                          "select_policy", "service"}) {
    root.raw(key);
  }
}

ServiceConfig read_service_config(FieldReader& parent) {
  ServiceConfig config;
  FieldReader r = parent.child("service");
  r.read("domain", config.domain);
  r.read("topic_prefix", config.topic_prefix);
  r.read("ros2_names", config.ros2_names);
  r.read("chunk_length", config.chunk_length);
  r.read("policy_every", config.policy_every);
  r.read("checkpoint_every", config.checkpoint_every);
  r.read("checkpoint_buffer", config.checkpoint_buffer);
  std::string background = to_string(config.background_evaluation);
  r.read("background_evaluation", background);
  config.background_evaluation = parse_background_evaluation(background, r.context() + ".background_evaluation");
  r.read("max_policy_lag", config.max_policy_lag);
  r.read("rate_error_buffer", config.rate_error_buffer);
  r.read("staging_high_water", config.staging_high_water);
  r.read("env_steps_per_policy", config.env_steps_per_policy);
  r.read("pace_stall", config.pace_stall);
  r.read("stats_period", config.stats_period);
  r.read("update_count_period", config.update_count_period);
  r.read("beta_period", config.beta_period);
  r.read("discriminator_steps_per_second", config.discriminator_steps_per_second);
  r.read("update_threads", config.update_threads);
  r.read("update_helper_cpus", config.update_helper_cpus);
  r.finish();
  config.validate();
  return config;
}

}  // namespace mact::common::dds
