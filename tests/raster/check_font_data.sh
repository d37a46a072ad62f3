#!/usr/bin/env bash
# The committed font tables equal what scripts/gen-fonts.py makes from the Debian font packages.
set -euo pipefail
root=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$root/scripts/gen-fonts.py" "$tmp"
for f in font_hershey_data.cpp font_bitmap_data.cpp; do
  if ! cmp -s "$tmp/$f" "$root/src/raster/$f"; then
    echo "src/raster/$f differs from the output of scripts/gen-fonts.py: run it and commit" >&2
    exit 1
  fi
done
echo "font tables are current"
