#!/usr/bin/env bash
# Every file of the bad corpus (scripts/make-bad-corpus.sh): `viscomp info FILE` exits 1 with
# exactly one line on stderr naming the file, within 10 s; `viscomp convert FILE OUT` writes no
# OUT. Every valid seed: `viscomp info` exits 0.
#   bash bad_files.sh /path/to/viscomp /path/to/tests/data
set -uo pipefail
viscomp="$1"
data="$2"
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
bash "$here/../../scripts/make-bad-corpus.sh" "$work/corpus" 2>/dev/null || { echo "corpus generation failed"; exit 1; }

# `info` is the CLI engineer's; until it exists, `convert` is the probe.
probe=(info)
"$viscomp" info --help > /dev/null 2>&1 || probe=(convert)
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

for f in "$work"/corpus/valid/*; do
  if [ "${probe[0]}" = info ]; then
    "$viscomp" info "$f" > /dev/null 2> "$work/err" || fail "valid $(basename "$f"): $(cat "$work/err")"
  else
    "$viscomp" convert "$f" "$work/ok.png" > /dev/null 2> "$work/err" || fail "valid $(basename "$f"): $(cat "$work/err")"
  fi
done

count=0
for f in "$work"/corpus/bad/*; do
  count=$((count + 1))
  name="$(basename "$f")"
  args=("${probe[@]}" "$f")
  [ "${probe[0]}" = convert ] && args+=("$work/out.png")
  timeout 10 "$viscomp" "${args[@]}" > /dev/null 2> "$work/err"
  rc=$?
  lines=$(wc -l < "$work/err")
  if [ "$rc" -ne 1 ]; then
    fail "$name: exit $rc (want 1): $(head -c 300 "$work/err")"
  elif [ "$lines" -ne 1 ]; then
    fail "$name: $lines lines on stderr (want 1)"
  elif ! grep -qF "$name" "$work/err"; then
    fail "$name: the message does not name the file: $(cat "$work/err")"
  fi
done

# A failed conversion writes nothing.
rm -f "$work/out.png"
"$viscomp" convert "$work/corpus/bad/rgb8_cut100.png" "$work/out.png" > /dev/null 2>&1
rc=$?
[ "$rc" -eq 1 ] || fail "convert of a bad file: exit $rc (want 1)"
[ ! -e "$work/out.png" ] || fail "convert of a bad file wrote an output"
leftovers=$(find "$work" -maxdepth 1 -name '.out.png.tmp*' | wc -l)
[ "$leftovers" -eq 0 ] || fail "temporary files left behind"

echo "bad_files: $count bad files, $failures failures"
[ "$failures" -eq 0 ]
