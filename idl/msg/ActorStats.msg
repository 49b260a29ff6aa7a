# ROS 2 mirror of mact::msg::ActorStats (idl/stats.idl): same fields, same
# order, ROS 2 types (msg_matches_idl_test checks it). On DDS the ROS 2
# type name is mact::msg::dds_::ActorStats_. Change the IDL first, then this.
#
# Topics mact/learner_stats and mact/actor_stats: for monitors (best-effort).

uint32 actor_id
uint64 policy_version           # in use
uint64 env_steps
float32 env_steps_per_second
uint64 episodes
uint64 chunks_published
float32 policy_lag              # versions behind the newest seen
int64 stamp_ns                  # system clock, ns since the Unix epoch
uint32 incarnation              # grows on each restart with the same actor_id
uint32 arenas
uint32 agents                   # all arenas
uint64 policies_refused         # observation-spec hash or shape mismatch
float32 throttled_seconds       # waiting for the learner (reliable history full), total
uint64 episodes_succeeded
