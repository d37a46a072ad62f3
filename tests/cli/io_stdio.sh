#!/usr/bin/env bash
# "-" is stdin and stdout: converting through pipes gives the same bytes as through files,
# the format of stdin is found from its magic bytes, and a failed write leaves the old file.
#   bash io_stdio.sh /path/to/viscomp /path/to/tests/data
set -euo pipefail
viscomp="$1"
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
bash "$here/../../scripts/make-bad-corpus.sh" "$work/corpus" 2>/dev/null

"$viscomp" convert "$work/corpus/valid/rgb8.png" "$work/a.bmp"
"$viscomp" convert - - < "$work/corpus/valid/rgb8.png" > "$work/b.png"  # stdout: PNG
"$viscomp" convert - "$work/c.bmp" < "$work/b.png"
cmp "$work/a.bmp" "$work/c.bmp"
"$viscomp" info - < "$work/corpus/valid/p6.ppm" | grep -q "pnm"

# A failed conversion over an existing file: exit 1, old bytes kept, no temporary left.
cp "$work/a.bmp" "$work/keep.bmp"
if "$viscomp" convert "$work/corpus/bad/rgb8_cut100.png" "$work/keep.bmp" 2> /dev/null; then
  echo "FAIL: converting a bad file succeeded"
  exit 1
fi
cmp "$work/a.bmp" "$work/keep.bmp"
[ -z "$(find "$work" -maxdepth 1 -name '.keep.bmp.tmp*')" ]
echo "io_stdio: ok"
