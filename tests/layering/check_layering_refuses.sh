#!/bin/sh
# The layering check can fail: a copy of the project's folders with one
# include of actor/ from learner/ and one link of mact::learner from gateway/
# must be refused, naming both.
set -u
root=${1:?usage: check_layering_refuses.sh ROOT}
here=$(dirname "$0")
tmp=$(mktemp -d "${TMPDIR:-/tmp}/mact_layering.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
for d in actor learner discriminator gateway common; do
  mkdir -p "$tmp/$d"
  # only what the check reads
  (cd "$root/$d" && find . \( -name '*.h' -o -name '*.cpp' -o -name CMakeLists.txt \) -print) |
    while read -r f; do mkdir -p "$tmp/$d/$(dirname "$f")"; cp "$root/$d/$f" "$tmp/$d/$f"; done
done
sh "$here/check_layering.sh" "$tmp" > "$tmp/clean.out" 2>&1 || { echo "the unmodified copy is refused:"; cat "$tmp/clean.out"; exit 1; }
printf '#include "actor/evaluation_report.h"\n' > "$tmp/learner/violation.cpp"
printf 'target_link_libraries(x PRIVATE mact::learner)\n' >> "$tmp/gateway/CMakeLists.txt"
if sh "$here/check_layering.sh" "$tmp" > "$tmp/out" 2>&1; then
  echo "the check accepted a copy with two violations:"; cat "$tmp/out"; exit 1
fi
grep -q "learner/ includes actor/" "$tmp/out" || { echo "the include violation is not named:"; cat "$tmp/out"; exit 1; }
grep -q "gateway/ links mact::learner" "$tmp/out" || { echo "the link violation is not named:"; cat "$tmp/out"; exit 1; }
echo "check_layering refuses both violations"
