# Sourced by the stand-ins in fake_bin/*/ (tests/deploy/launch_test.cpp): $name
# is set by the caller. Prints its pid and arguments, then sleeps until
# SIGINT/SIGTERM, which it appends ("<name> INT") to $MACT_FAKE_EVENTS.
echo "started pid=$$ args: $*"
stop() {
  [ -n "${MACT_FAKE_EVENTS:-}" ] && echo "$name $1" >> "$MACT_FAKE_EVENTS"
  kill "$sleeper" 2> /dev/null
  exit 0
}
trap 'stop INT' INT
trap 'stop TERM' TERM
sleep 120 &
sleeper=$!
echo "sleeper pid=$sleeper"
echo "ready"
wait "$sleeper"
