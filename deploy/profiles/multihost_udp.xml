<?xml version="1.0" encoding="UTF-8" ?>
<!--
  MACT Fast DDS profiles for MULTI-HOST use (actors on several machines).
  NOT used by tests or CI: they use default.xml (shared memory + 127.0.0.1).

  Select it with MACT_PROFILES=deploy/profiles/multihost_udp.xml (or the
  process's profiles option). Same profile names and the same topic QoS as
  default.xml (a unit test checks the QoS sections are identical); only the
  participant differs: UDPv4 on every interface plus shared memory between
  processes of one host, and the standard SPDP multicast discovery
  (239.255.0.1, port 7400 + 250 * domain). Restrict it to the lab network by
  adding that network's address to interfaceWhiteList.

  Networks without multicast: run a discovery server on one host
  (`fastdds discovery -i 0 -l <server ip> -p 11811`) and set
  ROS_DISCOVERY_SERVER=<server ip>:11811 in the environment of every process;
  Fast DDS then makes each participant a client of it.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>mact_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
        <port_queue_capacity>1024</port_queue_capacity>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>mact_udp</transport_id>
        <type>UDPv4</type>
        <!-- 4 MB socket buffers: a transitions sample (~0.24 MB) is 4 datagrams of 64 KB, and at the
             default 208 KB a burst overflows the receiver and waits for a repair (docs/BENCHMARKS.md:
             between two namespaces 1.7M transitions/s at the default, 2.2M at 1 MB, 2.4-2.5M at 4 MB).
             The kernel caps them at net.core.wmem_max / rmem_max (4 MB on the machine measured;
             Linux's default is 208 KB: raise both with sysctl on each host). -->
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <!-- e.g. <interfaceWhiteList><address>192.168.1.10</address></interfaceWhiteList> -->
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="mact_participant" is_default_profile="true">
      <rtps>
        <name>mact</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>mact_shm</transport_id>
          <transport_id>mact_udp</transport_id>
        </userTransports>
        <builtin>
          <!-- A killed process is unmatched within ~3 s (default 20 s). -->
          <discovery_config>
            <leaseDuration><sec>3</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- mact/transitions: reliable, keep-all with bounded resources: nothing is ever dropped. A sample
         is one actor's chunks of one step (TransitionBatch: 20 chunks, ~0.24 MB, for 2 arenas of 10
         agents at chunk length 50; at most 64 chunks). Histories of 16 / 64 samples hold about as
         many chunks as the 256 / 1024 of one chunk per sample did: more slack lets the actors run
         ahead while the learner is busy (its first evaluation), then train on that backlog with a
         policy lag of ~350 versions (docs/BENCHMARKS.md). When the learner stops taking samples (its
         rate limiter) its reader history fills, the writer's history fills behind it and write()
         fails at once (max_blocking_time 0): the actor keeps the sample in its bounded pending
         queue, steps on while there is room and then waits (backpressure, docs/CLUSTER.md). Short
         heartbeat so losses are repaired quickly. -->
    <data_writer profile_name="mact_transitions_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>16</max_samples><max_instances>1</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>0</nanosec></max_blocking_time></reliability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="mact_transitions_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>1</max_instances><max_samples_per_instance>64</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- mact/policy: reliable, transient-local, keep-last 1: a late actor or gateway gets the newest
         policy at once. Samples are ~0.4-1.2 MB: asynchronous publication so write() does not
         wait for the fragments to go out. -->
    <data_writer profile_name="mact_policy_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>1</max_samples><max_instances>1</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>1</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="mact_policy_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>1</max_samples><max_instances>1</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>1</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- mact/beta: reliable, transient-local, keep-last 1. -->
    <data_writer profile_name="mact_beta_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>1</max_samples><max_instances>1</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>1</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="mact_beta_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>1</max_samples><max_instances>1</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>1</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- mact/episodes: reliable (learning curves are drawn from it). -->
    <data_writer profile_name="mact_episodes_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
        <resourceLimitsQos><max_samples>256</max_samples><max_instances>1</max_instances><max_samples_per_instance>256</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="mact_episodes_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1024</depth></historyQos>
        <resourceLimitsQos><max_samples>1024</max_samples><max_instances>1</max_instances><max_samples_per_instance>1024</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- mact/learner_stats, mact/actor_stats: best-effort, for monitors. -->
    <data_writer profile_name="mact_stats_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>16</max_samples><max_instances>1</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="mact_stats_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>16</max_samples><max_instances>1</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- mact/mocap: best-effort, keep-last 1 per body (MocapPose.id is the key). Also used for
         ROS 2 PoseStamped input: a best-effort reader matches ROS 2 writers of any reliability. -->
    <data_writer profile_name="mact_mocap_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>64</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="mact_mocap_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>64</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- mact/wheel_cmd: reliable, keep-last 1 per robot (WheelCmd.robot_id is the key). -->
    <data_writer profile_name="mact_wheel_cmd_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>64</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>20000000</nanosec></max_blocking_time></reliability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="mact_wheel_cmd_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>64</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- mact/wheel_cmd for recorders and tests: every command of every robot (keep-last 64 per
         robot), where the gateway's own reader profile keeps only the newest. -->
    <data_reader profile_name="mact_wheel_cmd_recorder">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>64</max_instances><max_samples_per_instance>64</max_samples_per_instance><allocated_samples>64</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- mact/estop: reliable, transient-local, keep-last 1 per source (EStop.source is the key:
         each source's newest state wins), so a gateway that starts late still sees an active stop. -->
    <data_writer profile_name="mact_estop_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>64</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>4</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="mact_estop_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>64</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>4</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
