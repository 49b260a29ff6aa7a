#!/bin/sh
# Must-show (7): the service across hosts. Two network namespaces joined by a
# veth link stand for two hosts (10.77.<n>.1 and .2); the learner and the
# discriminator run on host A, two actors on host B, over UDP only (no shared
# memory, so every byte crosses the link), discovered through a Fast DDS
# discovery server on host A (`fastdds discovery`). Nothing touches the
# machine's real interfaces. Needs root for `ip netns`; skipped (exit 77)
# where namespaces cannot be made.
# usage: multihost_test.sh BUILD_DIR
set -u
build=$(readlink -f "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
n=$(( $$ % 200 + 20 ))
a=mact_test_${$}_a; b=mact_test_${$}_b
work=$(mktemp -d /tmp/mact_multihost_XXXXXX)
pids=""
. deploy/two_hosts.sh
cleanup() {
  for p in $pids; do kill -9 "$p" 2>/dev/null; done
  two_hosts_down "$a" "$b"
  [ "${keep:-0}" = 1 ] || rm -rf "$work"
}
trap cleanup EXIT INT TERM
two_hosts_up "$a" "$b" 10.77.$n "$work"; rc=$?
[ $rc -eq 1 ] && { echo "multihost_test: SKIPPED: cannot create network namespaces here"; exit 77; }
[ $rc -eq 0 ] || { echo "multihost_test: FAILED: setting up the two namespaces"; exit 1; }
domain=64
cfg=deploy/configs/reference_10.yaml
ip netns exec "$a" fastdds discovery -i 0 -l 10.77.$n.1 -p 11811 > "$work/server.log" 2>&1 & pids="$pids $!"
sleep 1
# The actors make 20000 env steps each (8000 chunks in all): more than every
# queue between them and the learner holds (pending, writer and reader
# histories, staging: about 2100 chunks), so they must wait for the learner
# and take its new policies meanwhile (the hot swap over UDP); with fewer they
# could finish on the first policy before the learner's first update. 0.1
# updates per env step (0.01 per transition) keeps the learner's 40000 env
# steps to a few seconds of updates.
ip netns exec "$a" "$build/learner/mact_learner" -c $cfg --domain $domain -o "$work/out" -n 40000 --updates-per-env-step 0.1 --eval-every 100000000 > "$work/learner.log" 2>&1 & learner=$!; pids="$pids $learner"
ip netns exec "$a" "$build/discriminator/mact_discriminator" -c $cfg --domain $domain > "$work/disc.log" 2>&1 & pids="$pids $!"
ip netns exec "$b" "$build/actor/mact_actor" -c $cfg --domain $domain --actor-id 1 --max-env-steps 20000 > "$work/actor_1.log" 2>&1 & pids="$pids $!"
ip netns exec "$b" "$build/actor/mact_actor" -c $cfg --domain $domain --actor-id 2 --max-env-steps 20000 > "$work/actor_2.log" 2>&1 & pids="$pids $!"
i=0; while kill -0 $learner 2>/dev/null && [ $i -lt 240 ]; do sleep 0.5; i=$((i+1)); done
fail() { echo "multihost_test: FAILED: $*"; for f in learner actor_1 actor_2 disc server; do echo "--- $f"; tail -n 15 "$work/$f.log"; done; exit 1; }
kill -0 $learner 2>/dev/null && fail "the learner did not finish its 40000 env steps in 120 s"
wait $learner; [ $? -eq 0 ] || fail "the learner exited non-zero"
done_line=$(grep "learner: done:" "$work/learner.log") || fail "no final line"
echo "$done_line"
echo "$done_line" | grep -q "done: 40000 env steps" || fail "not 40000 env steps"
accepted=$(echo "$done_line" | sed -n 's/.* \([0-9]*\) chunks accepted of \([0-9]*\) (0 undecodable, 0 refused by the buffer, 0 stale, 0 bad version), 0 gaps.*/\1 \2/p')
[ -n "$accepted" ] || fail "drops or gaps: $done_line"
set -- $accepted
[ "$1" = "$2" ] || fail "accepted $1 of $2"
sleep 3  # the actors finish their exit
published=0; newest=0
for k in 1 2; do
  c=$(sed -n 's/.*stopped after 20000 env steps, \([0-9]*\) chunks.*/\1/p' "$work/actor_$k.log")
  [ -n "$c" ] || fail "actor $k did not stop after 20000 env steps"
  published=$((published + c))
  # Every actor starts on the learner's first policy (it waits for it), so
  # version >= 1 has crossed the link; a fast actor may finish before the next.
  v=$(sed -n 's/.*stopped after.*episodes, policy \([0-9]*\).*/\1/p' "$work/actor_$k.log")
  [ "${v:-0}" -ge 1 ] || fail "actor $k got no policy across the link"
  [ "${v:-0}" -gt "$newest" ] && newest=$v
done
[ "$newest" -gt 1 ] || fail "no actor got a policy beyond the first across the link (hot swap over UDP)"
[ "$published" = "$1" ] || fail "actors published $published chunks, the learner accepted $1"
grep -q "betas applied" "$work/learner.log" || fail "no beta line"
grep -h "publish -> applied" "$work"/actor_*.log | sed "s/.*actor/actor/"
echo "multihost_test: OK: $1 chunks from host B accepted on host A over UDP, policies crossed back"
