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

# Every picture's caption gives the command that makes it: each real subcommand among them
# (run in a copy of the gallery, on the gallery's own pictures) writes exactly that picture.
[ -f "$T/g/commands.txt" ] || fail "no commands.txt"
[ "$(wc -l <"$T/g/commands.txt")" -eq "$(wc -l <"$T/imgs")" ] || fail "a picture without a command"
ran=0
while IFS=$'\t' read -r file command; do
  case "$command" in
    "viscomp demo "*) continue ;;
    "viscomp "*) ;;
    *) fail "$file: '$command' is not a viscomp command"; continue ;;
  esac
  rm -rf "$T/run" && cp -r "$T/g" "$T/run" && rm "$T/run/$file"
  (cd "$T/run" && eval "\"$VISCOMP\" ${command#viscomp }") >"$T/cmd.out" 2>&1 ||
    { fail "$file: '$command' failed: $(head -1 "$T/cmd.out")"; continue; }
  cmp -s "$T/g/$file" "$T/run/$file" || fail "$file: '$command' wrote a different picture"
  ran=$((ran + 1))
done <"$T/g/commands.txt"
[ "$ran" -ge 20 ] || fail "only $ran pictures have a command of their own"

# The example programs' pictures (make demo runs them into OUT/examples) join the gallery with
# their title, caption and command.
mkdir -p "$T/ex/examples"
cp "$T/g/core_test_card.png" "$T/ex/examples/thresholds.png"
printf 'Thresholds\nOtsu and adaptive\nthresholds OUT_DIR [IMAGE]\n' >"$T/ex/examples/thresholds.txt"
expect_exit 0 demo --only Examples --out "$T/ex"
expect_grep 'src="examples/thresholds.png"' "$T/ex/index.html"
expect_grep '<b>Thresholds</b>. Otsu and adaptive' "$T/ex/index.html"
expect_grep '<code>thresholds OUT_DIR \[IMAGE\]</code>' "$T/ex/index.html"

# --only restricts; an output path that is a file fails cleanly.
expect_exit 0 demo --only Core --out "$T/only"
[ "$(grep -c '<h2' "$T/only/index.html")" -eq 1 ] || fail "--only ran other sections"
echo x >"$T/file"
expect_exit 1 demo --out "$T/file"
expect_one_error_line

finish
