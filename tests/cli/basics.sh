# viscomp --help, --version, exit codes, and a help page with an example for every command.
source "$(dirname "$0")/testlib.bash"

expect_exit 0 --help
for c in info convert demo; do expect_grep "^  $c " "$T/out"; done
expect_exit 0 --version
expect_grep '^viscomp [0-9]+\.[0-9]+\.[0-9]+$' "$T/out"

expect_exit 2                       # no subcommand
expect_exit 2 no-such-command
expect_exit 2 info                  # missing FILE
expect_exit 2 convert a.png         # missing OUT
expect_exit 2 convert a.png b.png --quality 0
expect_exit 2 convert a.png b.png --depth 12
expect_exit 2 convert a.png b.png --threads -1
expect_exit 2 convert a.png b.png --no-such-option

# Every registered subcommand (whoever wrote it) has a help page that ends with an example.
"$VISCOMP" --help | sed -n '/^Subcommands:/,/^$/p' | awk 'NR > 1 && NF { print $1 }' >"$T/commands"
[ "$(wc -l <"$T/commands")" -ge 3 ] || fail "could not list the subcommands"
while read -r c; do
  expect_exit 0 "$c" --help
  expect_grep '^Example:' "$T/out"
  expect_grep "viscomp $c" "$T/out"
done <"$T/commands"

finish
