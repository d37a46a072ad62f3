# viscomp demo: every section runs, index.html lists pictures that exist and decode.
source "$(dirname "$0")/testlib.bash"

expect_exit 0 demo --list
expect_grep '^10	Core: images, conversion and 2D raster$' "$T/out"

expect_exit 0 demo --out "$T/g"
expect_grep '^[0-9]+ sections, [0-9]+ pictures: ' "$T/out"
[ -f "$T/g/index.html" ] || fail "no index.html"
expect_grep '<h2 id="s0">' "$T/g/index.html"
grep -o 'img src="[^"]*"' "$T/g/index.html" | sed 's/img src="//; s/"$//' >"$T/imgs"
[ "$(wc -l <"$T/imgs")" -ge 10 ] || fail "fewer than 10 pictures listed"
while read -r f; do
  [ -f "$T/g/$f" ] || { fail "listed picture $f is missing"; continue; }
  "$VISCOMP" info "$T/g/$f" >/dev/null 2>&1 || fail "picture $f does not decode"
done <"$T/imgs"
for f in core_test_card.png raster_lines.png raster_lines_aa.png raster_circles.png \
  raster_fill_evenodd.png raster_fill_nonzero.png raster_clip_lines.png; do
  grep -q "src=\"$f\"" "$T/g/index.html" || fail "$f not in the gallery"
done
# The u8 -> f32 -> u8 round trip is exact.
expect_grep 'max \|difference\| = 0' "$T/g/index.html"

# --only restricts; an output path that is a file fails cleanly.
expect_exit 0 demo --only Core --out "$T/only"
[ "$(grep -c '<h2' "$T/only/index.html")" -eq 1 ] || fail "--only ran other sections"
echo x >"$T/file"
expect_exit 1 demo --out "$T/file"
expect_one_error_line

finish
