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

# The bad files are checked in one shard per core (under ASan each start of viscomp costs a
# few tenths of a second, and there are two thousand files); each shard logs its failures.
# VC_BAD_FILES_EVERY=N checks every Nth file only: the sanitizer build sets it, since the
# library's BadCorpus test already reads every file there and the release build runs them all
# through the CLI; what the CLI adds (exit code, one line naming the file) is the same code for
# every file.
every="${VC_BAD_FILES_EVERY:-1}"
check_bad() {  # check_bad SHARD NSHARDS: the files whose position % NSHARDS == SHARD
  local shard="$1" nshards="$2" i=0 f name rc lines err="$work/err.$1"
  for f in "$work"/corpus/bad/*; do
    i=$((i + 1))
    [ $((i % nshards)) -eq "$shard" ] || continue
    [ $((i / nshards % every)) -eq 0 ] || continue
    name="$(basename "$f")"
    local args=("${probe[@]}" "$f")
    [ "${probe[0]}" = convert ] && args+=("$work/out.$shard.png")
    timeout 10 "$viscomp" "${args[@]}" > /dev/null 2> "$err"
    rc=$?
    lines=$(wc -l < "$err")
    if [ "$rc" -ne 1 ]; then
      echo "FAIL: $name: exit $rc (want 1): $(head -c 300 "$err")"
    elif [ "$lines" -ne 1 ]; then
      echo "FAIL: $name: $lines lines on stderr (want 1)"
    elif ! grep -qF "$name" "$err"; then
      echo "FAIL: $name: the message does not name the file: $(cat "$err")"
    fi
  done > "$work/failures.$shard"
}
nshards=$(nproc 2>/dev/null || echo 2)
for ((s = 0; s < nshards; s++)); do check_bad "$s" "$nshards" & done
wait
count=$(find "$work"/corpus/bad -maxdepth 1 -type f | wc -l)
for ((s = 0; s < nshards; s++)); do
  while IFS= read -r line; do fail "${line#FAIL: }"; done < "$work/failures.$s"
done

# A failed conversion writes nothing.
rm -f "$work/out.png"
"$viscomp" convert "$work/corpus/bad/rgb8_cut100.png" "$work/out.png" > /dev/null 2>&1
rc=$?
[ "$rc" -eq 1 ] || fail "convert of a bad file: exit $rc (want 1)"
[ ! -e "$work/out.png" ] || fail "convert of a bad file wrote an output"
leftovers=$(find "$work" -maxdepth 1 -name '.out.png.tmp*' | wc -l)
[ "$leftovers" -eq 0 ] || fail "temporary files left behind"

echo "bad_files: $count bad files (1 in ${every} checked), $failures failures"
[ "$failures" -eq 0 ]
