# Two "hosts" on one machine, for the multi-host test and benchmark: network
# namespaces A and B joined by a veth link (SUBNET.1 on A, SUBNET.2 on B),
# each with lo up, and the UDP-only profile (deploy/profiles/multihost_udp.xml
# without shared memory, so every byte crosses the link) in WORK/udp_only.xml,
# exported as MACT_PROFILES with ROS_DISCOVERY_SERVER=SUBNET.1:11811 (start
# `fastdds discovery -i 0 -l SUBNET.1 -p 11811` on A). Never touches a real
# interface. Source it from the repository root (POSIX sh); needs root.
#   two_hosts_up NS_A NS_B SUBNET WORK   (returns 1, making nothing, if namespaces are refused; 2 if a later step fails)
#   two_hosts_down NS_A NS_B
two_hosts_up() {
  ip netns add "$1" 2>/dev/null || return 1
  ip netns add "$2" || return 2
  ip link add veth_a netns "$1" type veth peer name veth_b netns "$2" || return 2
  ip -n "$1" addr add "$3.1/24" dev veth_a && ip -n "$2" addr add "$3.2/24" dev veth_b || return 2
  for ns in "$1" "$2"; do ip -n "$ns" link set lo up || return 2; done
  ip -n "$1" link set veth_a up && ip -n "$2" link set veth_b up || return 2
  sed -e '/<userTransports>/,/<\/userTransports>/{/mact_shm/d}' deploy/profiles/multihost_udp.xml > "$4/udp_only.xml"
  export MACT_PROFILES="$4/udp_only.xml" ROS_DISCOVERY_SERVER="$3.1:11811"
}
two_hosts_down() {
  ip netns del "$1" 2>/dev/null
  ip netns del "$2" 2>/dev/null
  return 0
}
