#!/usr/bin/env bash
# The installed package works for a user: install a build into a temporary prefix, then
#  1. configure, build and run tests/consumer (find_package(viscomp) + vc::vc, and a C program
#     with vc::GL) against it;
#  2. compile and run a program with `pkg-config --cflags --libs viscomp`;
#  3. move the installed tree elsewhere and build a C program against the C API with
#     `cc prog.c $(pkg-config --cflags --libs viscomp-gl) -lm` (viscomp-gl.pc is relocatable),
#     and GLUT programs (tests/glut/teapot.c, and planet.c with GLU) that run headless.
#   scripts/check-consumer.sh [BUILD_DIR]     (default build/release, the `make` build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake --preset release >/dev/null
  build=build/release
fi
cmake --build "$build" -j "$(nproc)" >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
echo "consumer: installed $build into $prefix"

cmake -S tests/consumer -B "$tmp/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$tmp/build" >/dev/null
"$tmp/build/app" "$tmp/out.png"
"$tmp/build/gl_app"

libdir=$( (ls -d "$prefix"/lib/pkgconfig "$prefix"/lib*/pkgconfig "$prefix"/lib/*/pkgconfig 2>/dev/null || true) | head -1)
[ -n "$libdir" ] || { echo "consumer: no pkgconfig folder installed" >&2; exit 1; }
export PKG_CONFIG_PATH="$libdir"
# The .pc file was written for the configured prefix; point it at the temporary one.
flags=$(pkg-config --define-variable=prefix="$prefix" --cflags --libs viscomp)
c++ -O1 tests/consumer/pkgconfig_main.cpp $flags -o "$tmp/pkgconfig_app"
"$tmp/pkgconfig_app"

mv "$prefix" "$tmp/moved"
moved_pc=${libdir/#$prefix/$tmp/moved}
cc tests/consumer/gl_main.c $(PKG_CONFIG_PATH="$moved_pc" pkg-config --cflags --libs viscomp-gl) -lm \
  -o "$tmp/gl_app"
"$tmp/gl_app"
# A classic GLUT program from the moved tree, run headless with one scripted key.
cc -std=gnu17 tests/glut/teapot.c $(PKG_CONFIG_PATH="$moved_pc" pkg-config --cflags --libs viscomp-gl) \
  -o "$tmp/glut_app"
printf 'key x\n' > "$tmp/events"
env -u DISPLAY VC_GLUT_EVENTS="$tmp/events" VC_GLUT_CAPTURE="$tmp/glut-%d.ppm" "$tmp/glut_app"
[ -s "$tmp/glut-1.ppm" ] && [ ! -e "$tmp/glut-2.ppm" ] || { echo "consumer: the GLUT program did not draw its two frames" >&2; exit 1; }
# A Red-Book-style GLUT + GLU program, unchanged, with the one command.
cc -std=gnu17 tests/glut/planet.c $(PKG_CONFIG_PATH="$moved_pc" pkg-config --cflags --libs viscomp-gl) -lm \
  -o "$tmp/planet_app"
env -u DISPLAY VC_GLUT_FRAMES=1 VC_GLUT_CAPTURE="$tmp/planet-%d.ppm" "$tmp/planet_app"
[ -s "$tmp/planet-0.ppm" ] || { echo "consumer: the GLU program did not draw its frame" >&2; exit 1; }
echo "consumer: ok"
