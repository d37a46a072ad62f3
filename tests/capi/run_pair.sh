#!/usr/bin/env bash
# run_pair.sh OURS MESA COMPARE: runs one C API test program built against viscomp and against
# Mesa's OSMesa, then compares what each recorded (tests/capi/record.h).
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$1" "$tmp/ours.rec"
"$2" "$tmp/mesa.rec"
"$3" "$tmp/ours.rec" "$tmp/mesa.rec"
