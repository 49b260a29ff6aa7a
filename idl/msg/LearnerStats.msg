# ROS 2 mirror of mact::msg::LearnerStats (idl/stats.idl): same fields, same
# order, ROS 2 types (msg_matches_idl_test checks it). On DDS the ROS 2
# type name is mact::msg::dds_::LearnerStats_. Change the IDL first, then this.
#
# Topics mact/learner_stats and mact/actor_stats: for monitors (best-effort).

uint64 policy_version           # newest published
uint64 updates                  # SAC updates done
float32 updates_per_second
float32 critic_loss
float32 actor_loss
float32 alpha                   # entropy temperature
float32 alpha_loss
float32 beta                    # mixup Beta(beta, beta) in use
uint64 buffer_transitions       # transitions held, all agents
uint32 buffer_agents            # per-agent buffers
uint64 transitions_received
uint64 transitions_dropped      # refused as invalid or stale
float32 policy_lag              # mean versions behind of the transitions received since the last periodic sample
int64 stamp_ns                  # system clock, ns since the Unix epoch
uint32 incarnation              # of the learner (grows on each restart from a checkpoint)
uint64 beta_version             # newest mact/beta applied (0: none yet, the configured default)
float32 beta_age_seconds        # since the last mact/beta sample; < 0 when none was ever received
float32 mean_q
float32 entropy
float32 updates_per_transition  # updates / transitions accepted so far (the rate limiter's ratio is per env step)
bool updates_waiting            # the rate limiter holds updates back (too few new transitions)
bool inserts_waiting            # the rate limiter holds inserts back (actors throttled)
uint64 chunks_received
uint64 dropped_bad_dims         # chunks dropped, by reason
uint64 dropped_bad_size
uint64 dropped_non_finite
uint64 dropped_bad_terminal
uint64 dropped_out_of_order
uint64 dropped_too_large
uint64 dropped_stale            # policy lag above the configured maximum
uint64 dropped_bad_version      # policy version newer than any published
uint64 gaps                     # lost steps detected (new segment started)
uint64 checkpoints_written
