# ROS 2 mirror of mact::msg::TransitionBatch (idl/transitions.idl): same fields, same
# order, ROS 2 types (msg_matches_idl_test checks it). On DDS the ROS 2
# type name is mact::msg::dds_::TransitionBatch_. Change the IDL first, then this.
#
# Topic mact/transitions: the chunks one actor (or the gateway) has ready after
# one step, all its agents in one sample (TransitionChunk.msg: one agent's
# consecutive steps).

TransitionChunk[] chunks        # 1 .. 1024 chunks, of any agents of one writer
