#!/bin/sh
# Runs Cyclone DDS's idlc over every *.idl in a folder, each into a scratch
# output folder, and checks the outcome:
#   idlc_check.sh IDLC IDL_DIR OUT_DIR accepted   every file must be accepted
#   idlc_check.sh IDLC IDL_DIR OUT_DIR refused    every file must be refused
# Exit 0 when every file behaved as expected, 1 otherwise, 2 on a usage error
# (idlc missing, no .idl file). Files are globbed here, at test time, so a new
# IDL file is covered without touching the build.
set -u
if [ "$#" -ne 4 ] || { [ "$4" != accepted ] && [ "$4" != refused ]; }; then
  echo "usage: $0 IDLC IDL_DIR OUT_DIR accepted|refused" >&2
  exit 2
fi
idlc=$1 idl_dir=$2 out_dir=$3 expect=$4
if ! "$idlc" -v > /dev/null 2>&1; then
  echo "idlc_check: '$idlc' does not run" >&2
  exit 2
fi
rm -rf "$out_dir" && mkdir -p "$out_dir" || exit 2
checked=0
bad=0
for idl in "$idl_dir"/*.idl; do
  [ -e "$idl" ] || continue
  checked=$((checked + 1))
  name=$(basename "$idl" .idl)
  mkdir -p "$out_dir/$name"
  if "$idlc" -I "$idl_dir" -o "$out_dir/$name" "$idl" > "$out_dir/$name.log" 2>&1; then
    result=accepted
  else
    result=refused
  fi
  if [ "$result" = "$expect" ]; then
    echo "ok: $idl $result"
  else
    echo "FAIL: $idl $result by idlc (expected $expect):"
    sed 's/^/  /' "$out_dir/$name.log"
    bad=$((bad + 1))
  fi
done
if [ "$checked" -eq 0 ]; then
  echo "idlc_check: no .idl file in '$idl_dir'" >&2
  exit 2
fi
echo "idlc_check: $checked files, $bad not $expect"
[ "$bad" -eq 0 ]
