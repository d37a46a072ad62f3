#!/usr/bin/env bash
# headers.sh INCLUDE_DIR: the C API headers compile, warning-free, with gcc and clang as C89,
# C99, gnu17 and C++ (a program that includes them all; compiled only, not linked).
set -euo pipefail
inc=$1
src=$(dirname "$0")/headers_check.c
status=0
for cc in gcc clang; do
  command -v $cc >/dev/null || { echo "headers: $cc not found"; status=1; continue; }
  for std in -std=c89 -std=c99 -std=gnu17 "-x c++ -std=c++17"; do
    # shellcheck disable=SC2086
    if $cc $std -Wall -Wextra -pedantic -Werror -I"$inc" -c "$src" -o /dev/null; then
      echo "ok   $cc $std"
    else
      echo "FAIL $cc $std"
      status=1
    fi
  done
done
exit $status
