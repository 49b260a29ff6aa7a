# Sourced first by the stand-ins in fake_bin/*/ (tests/deploy/launch_test.cpp):
# $name is set by the caller. event() appends a line to $MACT_FAKE_EVENTS (when
# set): the timeline of every stand-in of a test. Prints the pid and arguments
# and appends "<name> start <args>".
event() {
  if [ -n "${MACT_FAKE_EVENTS:-}" ]; then echo "$*" >> "$MACT_FAKE_EVENTS"; fi
}
echo "started pid=$$ args: $*"
event "$name start $*"
