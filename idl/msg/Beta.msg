# ROS 2 mirror of mact::msg::Beta (idl/beta.idl): same fields, same
# order, ROS 2 types (msg_matches_idl_test checks it). On DDS the ROS 2
# type name is mact::msg::dds_::Beta_. Change the IDL first, then this.
#
# Topic mact/beta: the mixup parameter from the discriminator's solver,
# max beta s.t. E[energy] <= M, 0 < beta <= 1.

uint64 version                  # increases with every publication
float64 mixup_beta              # in (0, 1]: eps ~ Beta(mixup_beta, mixup_beta)
float64 measured_energy         # E[energy] of mixed samples at this beta
float64 tolerance               # M
uint64 discriminator_step       # discriminator updates done
int64 stamp_ns                  # system clock, ns since the Unix epoch
uint64 steps_due                # steps the learner's updates call for so far (one per discriminator_every
                                # updates); steps_due - discriminator_step: how far behind it is
