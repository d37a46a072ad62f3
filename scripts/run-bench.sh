#!/usr/bin/env bash
# Runs every benchmark program of a build (bench/<name>_bench.cpp -> BUILD/bench/<name>_bench),
# one after the other, each printing its own table of ours vs the peer. Run it alone on the
# machine: a benchmark next to a compile measures the compile.
#   scripts/run-bench.sh BUILD_DIR [ARGS passed to every bench...]
set -uo pipefail
build=${1:?usage: run-bench.sh BUILD_DIR [ARGS...]}
shift
shopt -s nullglob
benches=("$build"/bench/*_bench)
if [ ${#benches[@]} -eq 0 ]; then
  echo "run-bench.sh: no benchmarks in $build/bench (build them first: cmake --build $build)" >&2
  exit 1
fi
rc=0
i=0
for b in "${benches[@]}"; do
  [ -x "$b" ] || continue
  i=$((i + 1))
  echo "=== $(basename "$b")"
  # Which program of how many, on the terminal only (the tables on stdout stay clean).
  [ -t 2 ] && printf 'run-bench.sh: [%d/%d] %s\n' "$i" "${#benches[@]}" "$(basename "$b")" >&2
  "$b" "$@" || { echo "run-bench.sh: $(basename "$b") failed" >&2; rc=1; }
  echo
done
exit "$rc"
