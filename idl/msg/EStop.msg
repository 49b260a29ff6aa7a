# ROS 2 mirror of mact::msg::EStop (idl/estop.idl): same fields, same
# order, ROS 2 types (msg_matches_idl_test checks it). On DDS the ROS 2
# type name is mact::msg::dds_::EStop_. Change the IDL first, then this.
#
# Topic mact/estop: stops every robot at once (reliable, transient-local, so a
# gateway that starts late still sees an active stop).

bool active                     # true: stop everything; false: release
string source                   # who raised it (host/process)
string reason
int64 stamp_ns                  # system clock, ns since the Unix epoch
