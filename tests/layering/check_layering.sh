#!/bin/sh
# check_layering.sh ROOT: the processes' folders (actor, learner,
# discriminator, gateway) use common/, never each other, and common/ uses none
# of them (issue 11: dependencies run one way). Checks #include lines in
# *.h / *.cpp and the mact:: libraries each folder's CMakeLists.txt files link.
# Prints every violation and exits 1 if there is one, 0 otherwise.
set -u
root=${1:?usage: check_layering.sh ROOT}
parts="actor learner discriminator gateway"
# the libraries each part defines (what another part must not link)
libs_actor="mact::actor mact::actor_service"
libs_learner="mact::learner mact::local_trainer mact::ppo mact::learner_service"
libs_discriminator="mact::discriminator_service"
libs_gateway="mact::gateway mact::gateway_service"
status=0
# violation MESSAGE KIND PATTERN: report the lines of $root/$from's sources
# (KIND src: *.h, *.cpp) or CMakeLists.txt files (KIND cmake) that match.
violation() {
  if [ "$2" = src ]; then
    hits=$(grep -rn --include='*.h' --include='*.cpp' -E "$3" "$root/$from" || true)
  else
    hits=$(grep -rn --include='CMakeLists.txt' -E "$3" "$root/$from" || true)
  fi
  [ -z "$hits" ] && return
  echo "$1:"
  echo "$hits" | sed 's/^/  /'
  status=1
}
for from in $parts common; do
  [ -d "$root/$from" ] || { echo "check_layering: $root/$from: no such folder" >&2; exit 2; }
  for to in $parts; do
    [ "$from" = "$to" ] && continue
    violation "$from/ includes $to/ (use common/ for what both need)" src \
      "^[[:space:]]*#[[:space:]]*include[[:space:]]*\"$to/"
    eval "to_libs=\$libs_$to"
    for lib in $to_libs; do
      violation "$from/ links $lib (a library of $to/)" cmake "(^|[[:space:]])$lib([[:space:]]|\)|$)"
    done
  done
done
[ $status -eq 0 ] && echo "check_layering: actor, learner, discriminator and gateway use common/ only"
exit $status
