#!/usr/bin/env bash
# Runs every example program of a build (examples/*.cpp -> BUILD/examples/<name>) with an
# output folder; each writes <name>.png and <name>.txt (title, caption, command), which
# `viscomp demo` shows in the gallery's Examples section.
#   scripts/run-examples.sh BUILD_DIR OUT_DIR
set -euo pipefail
build=${1:?usage: run-examples.sh BUILD_DIR OUT_DIR}
out=${2:?usage: run-examples.sh BUILD_DIR OUT_DIR}
mkdir -p "$out"
list="$build/examples/examples.txt"
[ -f "$list" ] || { echo "run-examples.sh: no $list (build the 'examples' target first)" >&2; exit 1; }
n=$(wc -l < "$list")
i=0
while read -r name; do
  i=$((i + 1))
  [ -t 2 ] && printf 'examples: [%d/%d] %s\n' "$i" "$n" "$name" >&2
  "$build/examples/$name" "$out" > /dev/null
done < "$list"
