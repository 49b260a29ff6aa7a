#include "deploy/tools/monitor.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

#include "common/dds/endpoint.h"
#include "common/dds/participant.h"
#include "common/dds/topics.h"
#include "common/util/config_error.h"
#include "idl/betaPubSubTypes.h"
#include "idl/episodePubSubTypes.h"
#include "idl/statsPubSubTypes.h"

namespace mact::launch {

void MonitorState::on_learner(const LearnerView& view, Clock::time_point now) {
  learner_ = view;
  learner_seen_ = now;
}

void MonitorState::on_discriminator(const DiscriminatorView& view, Clock::time_point now) {
  discriminator_ = view;
  discriminator_seen_ = now;
}

void MonitorState::on_actor(const ActorView& view, Clock::time_point now) {
  actors_[view.actor_id] = ActorEntry{view, now};
  steps_by_incarnation_[(static_cast<std::uint64_t>(view.actor_id) << 32) | view.incarnation] = view.env_steps;
}

void MonitorState::on_episode(const EpisodeView& view) { episodes_.push_back(view); }

std::uint64_t MonitorState::total_env_steps() const {
  std::uint64_t total = 0;
  for (const auto& [key, steps] : steps_by_incarnation_) total += steps;
  return total;
}

bool MonitorState::actor_alive(std::uint32_t actor_id, Clock::time_point now) const {
  const auto it = actors_.find(actor_id);
  return it != actors_.end() && now - it->second.seen <= silent_after_;
}

float MonitorState::env_steps_per_second(Clock::time_point now) const {
  float total = 0;
  for (const auto& [id, entry] : actors_)
    if (now - entry.seen <= silent_after_) total += entry.view.env_steps_per_second;
  return total;
}

std::optional<double> MonitorState::recent_success(std::size_t window) const {
  if (episodes_.empty()) return std::nullopt;
  const std::size_t n = std::min(window, episodes_.size());
  std::size_t successes = 0;
  for (std::size_t k = episodes_.size() - n; k < episodes_.size(); ++k) successes += episodes_[k].success ? 1 : 0;
  return static_cast<double>(successes) / static_cast<double>(n);
}

std::string MonitorState::progress_line(Clock::time_point now) const {
  int alive = 0;
  for (const auto& [id, entry] : actors_) alive += now - entry.seen <= silent_after_ ? 1 : 0;
  const std::optional<double> success = recent_success();
  std::string line = fmt::format("env steps {} ({:.0f}/s)", total_env_steps(), env_steps_per_second(now));
  if (learner_) {
    line += fmt::format("  updates {} ({:.0f}/s)", learner_->updates, learner_->updates_per_second);
  } else {
    line += "  learner: no stats yet";
  }
  line += success ? fmt::format("  success {:.0f}% (last {})", 100.0 * *success, std::min<std::size_t>(50, episodes_.size()))
                  : std::string("  success -");
  if (learner_) line += fmt::format("  beta {:.3f}  lag {:.1f}", learner_->beta, learner_->policy_lag);
  if (discriminator_ && discriminator_->steps_due > 0) {
    // Under SCHED_IDLE it takes what CPU time is left (RESULTS 38: 25-39%).
    line += fmt::format("  discriminator {:.0f}% of its steps", discriminator_->percent_of_due());
  }
  line += fmt::format("  actors {}/{}", alive, actors_.size());
  return line;
}

std::string MonitorState::table(Clock::time_point now) const {
  std::string out = fmt::format("{:>6} {:>6} {:>12} {:>12} {:>8} {:>8} {:>9} {:>8} {:>9}\n", "actor", "state",
                                "env steps", "steps/s", "policy", "lag", "episodes", "refused", "waited s");
  for (const auto& [id, entry] : actors_) {
    const ActorView& a = entry.view;
    out += fmt::format("{:>6} {:>6} {:>12} {:>12.0f} {:>8} {:>8.1f} {:>9} {:>8} {:>9.1f}\n", id,
                       now - entry.seen <= silent_after_ ? "alive" : "SILENT", a.env_steps, a.env_steps_per_second,
                       a.policy_version, a.policy_lag, a.episodes, a.policies_refused, a.throttled_seconds);
  }
  if (!learner_) {
    out += "learner: no stats yet\n";
  } else {
    const LearnerView& l = *learner_;
    out += fmt::format(
        "learner{}: policy {}  updates {} ({:.0f}/s, {:.3f} per transition{})  critic {:.3f}  actor {:.3f}  alpha {:.4f}\n"
        "         beta {:.3f} ({})  buffer {}  lag {:.1f}  chunks {}  dropped {}  gaps {}\n",
        now - learner_seen_ <= silent_after_ ? "" : " (SILENT)", l.policy_version, l.updates, l.updates_per_second,
        l.updates_per_transition, l.inserts_waiting ? ", actors wait" : "", l.critic_loss, l.actor_loss, l.alpha, l.beta,
        l.beta_age_seconds < 0 ? std::string("default, no discriminator seen")
                               : fmt::format("{:.0f} s old", l.beta_age_seconds),
        l.buffer_transitions, l.policy_lag, l.chunks_received, l.dropped, l.gaps);
  }
  if (!discriminator_) {
    out += "discriminator: no mact/beta yet\n";
  } else {
    const DiscriminatorView& d = *discriminator_;
    const std::string steps =
        d.steps_due == 0
            ? fmt::format("{} steps (beta fixed or none due yet)", d.steps)
            : fmt::format("{} of {} steps due ({:.0f}%, {} behind)", d.steps, d.steps_due, d.percent_of_due(),
                          d.steps >= d.steps_due ? 0 : d.steps_due - d.steps);
    out += fmt::format("discriminator{}: beta {:.3f}  energy {:.2e}  M {:.2e}  {}\n",
                       now - discriminator_seen_ <= silent_after_ ? "" : " (SILENT)", d.beta, d.energy,
                       d.tolerance, steps);
  }
  const std::optional<double> success = recent_success();
  out += fmt::format("episodes {}  success {} (last 50)\n", episodes_.size(),
                     success ? fmt::format("{:.0f}%", 100.0 * *success) : std::string("-"));
  return out;
}

void MonitorState::write_curve_csv(const std::string& path, std::size_t bucket) const {
  std::ofstream out(path);
  if (!out) throw common::ConfigError(path + ": cannot open for writing");
  out << "env_steps,success_rate,mean_return,episodes\n";
  // Fewer episodes than a bucket: one bucket of all of them.
  if (episodes_.size() < bucket) bucket = std::max<std::size_t>(1, episodes_.size());
  std::uint64_t total_steps = 0;
  std::map<std::uint32_t, std::uint64_t> last_steps;
  for (std::size_t start = 0; start + bucket <= episodes_.size(); start += bucket) {
    double successes = 0, returns = 0;
    for (std::size_t k = start; k < start + bucket; ++k) {
      const EpisodeView& e = episodes_[k];
      successes += e.success ? 1.0 : 0.0;
      returns += e.mean_return;
      last_steps[e.actor_id] = e.env_steps;
    }
    total_steps = 0;
    for (const auto& [id, steps] : last_steps) total_steps += steps;
    out << total_steps << "," << successes / static_cast<double>(bucket) << ","
        << returns / static_cast<double>(bucket) << "," << start + bucket << "\n";
  }
}

struct Monitor::Impl {
  Impl(std::uint32_t domain, const std::string& prefix)
      : participant(domain),
        learner(participant, common::dds::topic_name(prefix, common::dds::kLearnerStatsTopic),
                common::dds::kStatsQos.reader),
        actors(participant, common::dds::topic_name(prefix, common::dds::kActorStatsTopic),
               common::dds::kStatsQos.reader),
        beta(participant, common::dds::topic_name(prefix, common::dds::kBetaTopic), common::dds::kBetaQos.reader),
        episodes(participant, common::dds::topic_name(prefix, common::dds::kEpisodesTopic),
                 common::dds::kEpisodesQos.reader) {}
  common::dds::Participant participant;
  common::dds::Reader<mact::msg::LearnerStatsPubSubType> learner;
  common::dds::Reader<mact::msg::ActorStatsPubSubType> actors;
  common::dds::Reader<mact::msg::BetaPubSubType> beta;
  common::dds::Reader<mact::msg::EpisodePubSubType> episodes;
  MonitorState state;
};

Monitor::Monitor(std::uint32_t domain, const std::string& topic_prefix)
    : impl_(std::make_unique<Impl>(domain, topic_prefix)) {}
Monitor::~Monitor() = default;
MonitorState& Monitor::state() { return impl_->state; }

void Monitor::poll() {
  const auto now = MonitorState::Clock::now();
  mact::msg::LearnerStats l;
  while (impl_->learner.take(l)) {
    LearnerView v;
    v.policy_version = l.policy_version();
    v.updates = l.updates();
    v.updates_per_second = l.updates_per_second();
    v.critic_loss = l.critic_loss();
    v.actor_loss = l.actor_loss();
    v.alpha = l.alpha();
    v.beta = l.beta();
    v.beta_age_seconds = l.beta_age_seconds();
    v.buffer_transitions = l.buffer_transitions();
    v.policy_lag = l.policy_lag();
    v.updates_per_transition = l.updates_per_transition();
    v.inserts_waiting = l.inserts_waiting();
    v.chunks_received = l.chunks_received();
    v.dropped = l.dropped_bad_dims() + l.dropped_bad_size() + l.dropped_non_finite() + l.dropped_bad_terminal() +
                l.dropped_out_of_order() + l.dropped_too_large() + l.dropped_stale() + l.dropped_bad_version();
    v.gaps = l.gaps();
    v.incarnation = l.incarnation();
    impl_->state.on_learner(v, now);
  }
  mact::msg::ActorStats a;
  while (impl_->actors.take(a)) {
    ActorView v;
    v.actor_id = a.actor_id();
    v.incarnation = a.incarnation();
    v.policy_version = a.policy_version();
    v.env_steps = a.env_steps();
    v.env_steps_per_second = a.env_steps_per_second();
    v.policy_lag = a.policy_lag();
    v.episodes = a.episodes();
    v.policies_refused = a.policies_refused();
    v.throttled_seconds = a.throttled_seconds();
    impl_->state.on_actor(v, now);
  }
  mact::msg::Beta b;
  while (impl_->beta.take(b)) {
    impl_->state.on_discriminator(DiscriminatorView{b.version(), b.mixup_beta(), b.measured_energy(), b.tolerance(),
                                                    b.discriminator_step(), b.steps_due()},
                                  now);
  }
  mact::msg::Episode e;
  while (impl_->episodes.take(e)) {
    if (e.evaluation()) continue;
    impl_->state.on_episode(EpisodeView{e.actor_id(), e.env_steps(), e.success(), e.collisions(), e.mean_return()});
  }
}

}  // namespace mact::launch
