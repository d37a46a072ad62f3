#!/usr/bin/env bash
# calls.sh OURS MESA: runs the two builds of a call recorder (quadric_calls.c) and requires the
# GL call streams they write to be identical.
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$1" "$tmp/ours.txt"
"$2" "$tmp/mesa.txt"
if ! cmp -s "$tmp/ours.txt" "$tmp/mesa.txt"; then
  echo "calls: the GL calls differ from Mesa's libGLU (< ours, > Mesa):" >&2
  diff "$tmp/ours.txt" "$tmp/mesa.txt" | head -40 >&2
  exit 1
fi
echo "calls: $(wc -l < "$tmp/ours.txt") GL calls, the same as Mesa's libGLU"
