# Helpers for the CLI shell tests (tests/cli/*.sh, run as: bash test.sh VISCOMP DATA_DIR).
# Source it with: source "$(dirname "$0")/testlib.bash"
set -uo pipefail
VISCOMP=${1:?usage: test.sh /path/to/viscomp /path/to/tests/data}
DATA=${2:-}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
failures=0

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# expect_exit CODE ARGS...: runs viscomp ARGS, keeps stdout in $T/out and stderr in $T/err.
expect_exit() {
  local want=$1
  shift
  "$VISCOMP" "$@" >"$T/out" 2>"$T/err"
  local got=$?
  [ "$got" -eq "$want" ] || fail "viscomp $* exited $got, expected $want; stderr: $(head -c 400 "$T/err")"
}

# expect_grep PATTERN FILE: the file has a line matching the (extended) regex.
expect_grep() {
  grep -Eq -- "$1" "$2" || fail "'$1' not found in $2: $(head -c 400 "$2")"
}

# The single clear line on stderr that a failing command must print.
expect_one_error_line() {
  local n
  n=$(grep -c . "$T/err")
  [ "$n" -ge 1 ] && [ "$n" -le 2 ] || fail "expected one error line (plus a usage hint), got $n: $(cat "$T/err")"
  [ -s "$T/out" ] && fail "a failing command wrote to stdout: $(head -c 200 "$T/out")"
  return 0
}

finish() {
  if [ "$failures" -ne 0 ]; then
    echo "$failures check(s) failed" >&2
    exit 1
  fi
  echo "ok"
}
