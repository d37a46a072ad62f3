#!/usr/bin/env bash
# Copies the README's pictures from a gallery written by `make demo` (default out/).
#   scripts/readme-images.sh [GALLERY_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
g=${1:-out}
cp "$g/render_still_life.png" docs/images/still_life.png
cp "$g/pipeline_sphere.png" docs/images/pipeline_sphere.png
cp "$g/ip2_canny.png" docs/images/canny.png
cp "$g/examples/glu.png" docs/images/glu.png
