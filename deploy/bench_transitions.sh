#!/usr/bin/env bash
# Transitions/s delivered actor -> learner, lossless, through the real
# processes: A synthetic actors (mact_actor --synthetic: pre-built chunks,
# no simulation) feed mact_learner (ingest into its buffers; updates all but
# off: --updates-per-env-step 0.0001). shm: one network namespace of its own
# (lo only), default profile (shared memory + 127.0.0.1). udp: two network
# namespaces joined by a veth link (two "hosts"), learner on one, actors on
# the other, UDP only (multihost_udp.xml without shared memory) with a
# discovery server. Prints the learner's ingest line and the actors' policy
# publish -> applied latencies, and checks that every chunk sent was accepted.
# usage: deploy/bench_transitions.sh [ACTORS=1] [TRANSITIONS_PER_ACTOR=10000000] [CHUNK_LENGTH=50] [shm|udp]
case "${1:-}" in -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
set -eu
actors=${1:-1}; per_actor=${2:-10000000}; chunk=${3:-50}; transport=${4:-shm}
cd "$(dirname "$0")/.."
if [ -z "${MACT_BENCH_IN_NS:-}" ]; then
  export MACT_BENCH_IN_NS=1
  if unshare -n true 2>/dev/null; then u=-n; else u=-rn; fi
  exec unshare $u bash -c 'ip link set lo up; exec "$@"' ns "$0" "$@"
fi
B=${MACT_BUILD_DIR:-build}
w=$(mktemp -d /tmp/mact_bench_XXXXXX)
agents=10
env_per_actor=$(( per_actor / agents ))
budget=$(( env_per_actor * actors ))
on_a=(); on_b=(); pids=""
if [ "$transport" = udp ]; then
  a=mact_bench_$$_a; b=mact_bench_$$_b
  . deploy/two_hosts.sh
  two_hosts_up $a $b 10.78.0 "$w"
  on_a=(ip netns exec $a); on_b=(ip netns exec $b)
  "${on_a[@]}" fastdds discovery -i 0 -l 10.78.0.1 -p 11811 > "$w/server.log" 2>&1 & pids="$pids $!"
  sleep 1
fi
cleanup() { kill -9 $pids 2>/dev/null; [ "$transport" = udp ] && two_hosts_down $a $b; rm -rf "$w"; }
trap cleanup EXIT
"${on_a[@]}" "$B/learner/mact_learner" -c deploy/configs/reference_10.yaml --domain 71 -o "$w/out" -n "$budget" \
  --updates-per-env-step 0.0001 --eval-every 1000000000000 > "$w/learner.log" 2>&1 & L=$!
pids="$pids $L"
for k in $(seq 1 "$actors"); do
  "${on_b[@]}" "$B/actor/mact_actor" -c deploy/configs/reference_10.yaml --domain 71 --actor-id "$k" --synthetic \
    --chunk-length "$chunk" --max-env-steps "$env_per_actor" > "$w/actor_$k.log" 2>&1 & pids="$pids $!"
done
wait $L
sleep 2
grep -h "ingest:" "$w/learner.log" | sed 's/.*learner: //'
grep -h "publish -> applied" "$w"/actor_*.log | sed 's/.*actor/actor/'
grep -h "learner: done:" "$w/learner.log" | sed 's/.*learner: done: //; s/; wrote.*//'
sent=0
for k in $(seq 1 "$actors"); do
  c=$(sed -n 's/.*stopped after [0-9]* env steps, \([0-9]*\) chunks.*/\1/p' "$w/actor_$k.log"); sent=$((sent + ${c:-0}))
done
accepted=$(sed -n 's/.*, \([0-9]*\) chunks accepted of.*/\1/p' "$w/learner.log")
echo "$transport, actors $actors, chunk length $chunk: sent $sent chunks, accepted $accepted"
[ "$sent" = "$accepted" ]
