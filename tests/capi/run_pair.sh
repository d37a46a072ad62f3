#!/usr/bin/env bash
# run_pair.sh OURS MESA COMPARE: runs one C API test program built against viscomp and against
# Mesa's OSMesa, then compares what each recorded (tests/capi/record.h).
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$1" "$tmp/ours.rec"
# Under the sanitizers, leak checks are off for the Mesa build: LeakSanitizer reports libOSMesa's
# own allocations (texture objects it keeps past OSMesaDestroyContext), which are not ours.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" "$2" "$tmp/mesa.rec"
"$3" "$tmp/ours.rec" "$tmp/mesa.rec"
