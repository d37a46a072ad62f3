# viscomp --help, --version, exit codes, and a help page with an example for every command.
source "$(dirname "$0")/testlib.bash"

expect_exit 0 --help
for c in info convert demo; do expect_grep "^  $c " "$T/out"; done
expect_exit 0 --version
expect_grep '^viscomp [0-9]+\.[0-9]+\.[0-9]+$' "$T/out"

expect_exit 2                       # no subcommand
expect_exit 2 no-such-command
expect_grep "^viscomp: unknown command 'no-such-command'$" "$T/err"
expect_exit 2 rendr                 # a typo: the nearest names are suggested
expect_grep "^viscomp: unknown command 'rendr'; did you mean 'render'\?$" "$T/err"
expect_exit 2 negat x.png y.png
expect_grep "did you mean 'negate'" "$T/err"
expect_exit 2 info                  # missing FILE
expect_exit 2 convert a.png         # missing OUT
expect_exit 2 convert a.png b.png --quality 0
expect_exit 2 convert a.png b.png --depth 12
expect_exit 2 convert a.png b.png --threads -1
expect_exit 2 convert a.png b.png --no-such-option

# --help lists the commands by chapter, each chapter's alphabetically, Files first.
"$VISCOMP" --help >"$T/help"
awk '/^[A-Z][^:]*:$/ { chapter = $0 } /^  [a-z]/ && chapter != "Options:" { print chapter "\t" $1 }' \
  "$T/help" >"$T/listed"
[ "$(head -1 "$T/listed" | cut -f1)" = "Files:" ] || fail "the first chapter is not Files"
awk -F'\t' '$1 == c && $2 < last { print "not alphabetical: " last " before " $2 } { c = $1; last = $2 }' \
  "$T/listed" | grep . && fail "a chapter is not in alphabetical order"
[ "$(cut -f1 "$T/listed" | uniq | sort | uniq -d | wc -l)" -eq 0 ] || fail "a chapter appears twice"
# Every registered subcommand (whoever wrote it) has a help page that ends with an example.
cut -f2 "$T/listed" >"$T/commands"
[ "$(wc -l <"$T/commands")" -ge 3 ] || fail "could not list the subcommands"
while read -r c; do
  expect_exit 0 "$c" --help
  expect_grep '^Example:' "$T/out"
  expect_grep "viscomp $c" "$T/out"
done <"$T/commands"

finish
