#include "vc/pipeline/binning.hpp"

#include <algorithm>

namespace vc::pipeline {

using detail::kSubPixel;
using detail::kTileSize;

void init_bins(detail::Frame& f, Index w, Index h) {
  f.tiles_x = int((w + kTileSize - 1) / kTileSize);
  f.tiles_y = int((h + kTileSize - 1) / kTileSize);
}

void init_chunk_bins(const detail::Frame& f, detail::FrameChunk& c) {
  // Bins keep their capacity from earlier draws (see DrawScratch): only their count changes.
  c.bins.resize(std::size_t(f.tiles_x * f.tiles_y));
  for (auto& b : c.bins) b.clear();
}

namespace {
// True when some pixel centre of the tile rectangle [x0, x1] × [y0, y1] may be inside all
// edges: each edge is evaluated at the corner where it is largest.
bool tile_may_overlap(const detail::TriangleSetup& t, int x0, int y0, int x1, int y1) {
  for (int i = 0; i < 3; ++i) {
    const std::int64_t px = (t.a[i] >= 0 ? x1 : x0) * kSubPixel + kSubPixel / 2;
    const std::int64_t py = (t.b[i] >= 0 ? y1 : y0) * kSubPixel + kSubPixel / 2;
    if (t.a[i] * px + t.b[i] * py + t.c[i] - t.bias[i] < 0) return false;
  }
  return true;
}
}  // namespace

void bin_primitive(const detail::Frame& f, detail::FrameChunk& chunk, std::uint32_t id,
                   const detail::PixelRect& box, const detail::TriangleSetup* tri) {
  if (box.empty()) return;
  const int tx0 = box.x0 / kTileSize, tx1 = box.x1 / kTileSize;
  const int ty0 = box.y0 / kTileSize, ty1 = box.y1 / kTileSize;
  const bool test = tri && (tx1 > tx0 || ty1 > ty0);
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx) {
      if (test) {
        const int x0 = std::max(box.x0, tx * kTileSize),
                  x1 = std::min(box.x1, tx * kTileSize + kTileSize - 1);
        const int y0 = std::max(box.y0, ty * kTileSize),
                  y1 = std::min(box.y1, ty * kTileSize + kTileSize - 1);
        if (!tile_may_overlap(*tri, x0, y0, x1, y1)) continue;
      }
      chunk.bins[std::size_t(ty * f.tiles_x + tx)].push_back(id);
    }
}

}  // namespace vc::pipeline
