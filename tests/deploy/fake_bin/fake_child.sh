# Sourced by the stand-ins in fake_bin/*/ after ../fake_start.sh. Sleeps until
# SIGINT/SIGTERM, which it appends ("<name> INT") to $MACT_FAKE_EVENTS; appends
# "<name> ready" once its traps are set.
stop() {
  event "$name $1"
  kill "$sleeper" 2> /dev/null
  exit 0
}
trap 'stop INT' INT
trap 'stop TERM' TERM
sleep 120 &
sleeper=$!
echo "sleeper pid=$sleeper"
echo "ready"
event "$name ready"
wait "$sleeper"
exit 0
