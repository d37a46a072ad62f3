#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`, clang) and runs each decoder's fuzzer for
# SECONDS (default 60), seeded with the valid files of scripts/make-bad-corpus.sh. The corpus
# grows in build/fuzz/corpus/<format>; crashes land in build/fuzz/artifacts/. Fails (exit 1)
# when any fuzzer finds a crash, leak, timeout or out-of-memory.
#   scripts/run-fuzzers.sh [SECONDS]
set -euo pipefail
seconds="${1:-60}"
cd "$(dirname "$0")/.."
build=build/fuzz
cmake --preset fuzz > /dev/null
cmake --build "$build" -j "$(nproc)" --target fuzz_png fuzz_jpeg fuzz_pnm fuzz_bmp
bash scripts/make-bad-corpus.sh "$build/seeds" 2> /dev/null
mkdir -p "$build/artifacts"
status=0
for format in png jpeg pnm bmp; do
  case "$format" in
    png) exts="png" ;;
    jpeg) exts="jpg" ;;
    pnm) exts="pbm pgm ppm" ;;
    bmp) exts="bmp" ;;
  esac
  seeds="$build/seeds/$format"
  mkdir -p "$seeds" "$build/corpus/$format"
  for e in $exts; do cp "$build"/seeds/valid/*."$e" "$seeds"/ 2> /dev/null || true; done
  echo "fuzz_$format: ${seconds} s"
  if ! "$build/fuzz_$format" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$build/artifacts/${format}-" \
      "$build/corpus/$format" "$seeds" > "$build/fuzz_$format.log" 2>&1; then
    echo "fuzz_$format: FOUND A PROBLEM (see $build/fuzz_$format.log and $build/artifacts/)"
    tail -40 "$build/fuzz_$format.log"
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "$build/fuzz_$format.log" | tail -2 || true
  fi
done
exit "$status"
