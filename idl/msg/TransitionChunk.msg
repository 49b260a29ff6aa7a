# ROS 2 mirror of mact::msg::TransitionChunk (idl/transitions.idl): same fields, same
# order, ROS 2 types (msg_matches_idl_test checks it). On DDS the ROS 2
# type name is mact::msg::dds_::TransitionChunk_. Change the IDL first, then this.
#
# One chunk of topic mact/transitions (whose samples are TransitionBatch.msg):
# consecutive steps of ONE agent in ONE episode.
# Chunked because Fast DDS carries far fewer small reliable samples per second
# than the actors produce. Steps first_step .. first_step + n - 1, where
# n = rewards.length(); obs_t+1 of step i is observations[i+1] for i < n-1 and
# last_next_observation for i = n-1.

uint32 actor_id                 # the actor process (configured, unique on the domain)
uint32 incarnation              # grows each time an actor with this id starts; a new one is a new sequence
uint32 agent_id                 # unique within the actor: arena * agents_per_arena + agent
uint64 episode_id               # unique per (actor, incarnation), grows
uint32 first_step               # step index in the episode of the chunk's first step
uint32 obs_dim
uint32 act_dim
uint64 policy_version           # version of the policy that chose the actions
float32[] observations          # n * obs_dim, step-major
float32[] actions               # n * act_dim, step-major, in [-1, 1]
float32[] rewards               # n
uint8[] terminals               # n, 0 or 1 (a time-out is not a terminal)
bool truncated                  # the episode was cut (time-out) after the last step
float32[] last_next_observation # obs_dim: next observation of the last step
