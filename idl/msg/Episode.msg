# ROS 2 mirror of mact::msg::Episode (idl/episode.idl): same fields, same
# order, ROS 2 types (msg_matches_idl_test checks it). On DDS the ROS 2
# type name is mact::msg::dds_::Episode_. Change the IDL first, then this.
#
# Topic mact/episodes: one result per finished episode; learning curves are
# drawn from these.

uint32 actor_id
uint32 incarnation              # of the actor (grows on each restart)
uint64 episode_id
uint64 policy_version           # policy that ran (the newest one at the end)
bool evaluation                 # deterministic policy on an evaluation seed
uint64 seed                     # scenario seed
uint32 agents                   # number of agents
uint32 arrived                  # agents that reached their goal
bool success                    # every agent arrived within the step limit
uint32 collisions               # entries into a danger state, all agents
uint32 steps                    # steps run
float32 mean_return             # mean episode return per agent
float32 mean_path_length        # metres, mean per agent
uint64 env_steps                # actor's env steps so far (x axis of curves)
int64 stamp_ns                  # system clock, ns since the Unix epoch
