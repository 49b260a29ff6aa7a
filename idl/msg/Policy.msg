# ROS 2 mirror of mact::msg::Policy (idl/policy.idl): same fields, same
# order, ROS 2 types (msg_matches_idl_test checks it). On DDS the ROS 2
# type name is mact::msg::dds_::Policy_. Change the IDL first, then this.
#
# Topic mact/policy: the actor network, versioned, for hot swap in actors and
# gateways (reliable, transient-local, keep-last 1).

uint64 version                  # increases with every publication
uint64 obs_spec_hash            # hash of the observation spec; a mismatch is refused
int32[] layer_sizes             # input, hidden..., output widths
float32[] parameters            # flattened weights and biases (~100k-300k floats)
uint64 training_step            # learner updates done when this was taken
int64 stamp_ns                  # system clock, ns since the Unix epoch
