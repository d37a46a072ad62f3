#pragma once
// The data that flows between the stages of one draw (internal; shared by the non-template
// front end in src/pipeline and the rasteriser templates).

#include <cstdint>
#include <vector>

#include "vc/core/pixel.hpp"
#include "vc/pipeline/viewport.hpp"

namespace vc::pipeline::detail {

// Shaded vertices: each is [x, y, z, w (clip space), varyings...], `stride` floats.
struct VertexBuffer {
  int varyings = 0;
  int stride = 4;
  std::vector<float> data;
  const float* at(std::size_t i) const { return data.data() + i * std::size_t(stride); }
  float* at(std::size_t i) { return data.data() + i * std::size_t(stride); }
};

// Sub-pixel precision of window coordinates: 8 bits, as GPUs (and D3D10+) use.
inline constexpr int kSubPixelBits = 8;
inline constexpr std::int64_t kSubPixel = std::int64_t(1) << kSubPixelBits;

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive
  bool empty() const { return x1 < x0 || y1 < y0; }
};

// A triangle ready to rasterise. Edge i (opposite vertex i) is
//   E_i(X, Y) = a[i] X + b[i] Y + c[i]
// in fixed-point window coordinates (X = x · 256); E_i > 0 inside (vertices are ordered
// counter-clockwise in window space after setup). A sample is covered when
// E_i - bias[i] >= 0 for all i: bias 0 on edges the top-left (here: left or bottom, y up)
// rule gives to this triangle, 1 elsewhere.
// a = -dy and b = dx are differences of snapped window coordinates, which clipping keeps within
// 2^25 (kMaxFramebufferSide and the guard band), so they are stored in 32 bits; c = dy X - dx Y
// needs 64. The layout is kept small (104 bytes, not 144): a dense mesh's rasteriser time is
// mostly fetching set-ups. Products with a and b are formed in 64 bits (the other operand is).
struct TriangleSetup {
  PixelRect box;
  std::int64_t c[3];
  std::int32_t a[3], b[3];
  std::uint8_t bias[3];
  bool front;
  bool small;              // edge values near the triangle fit in int32 (see rasterise.hpp)
  float inv_area;          // 1 / (E_0 + E_1 + E_2)
  float z0, dz1, dz2;      // window depth at vertex 0 (offset applied), z1 - z0, z2 - z0
  float iw[3];             // 1 / w_clip per vertex
  std::uint32_t varyings;  // offset into Frame::varyings: v0[n], v1 - v0[n], v2 - v0[n]
};

struct LineSetup {
  float x0, y0, z0, iw0, x1, y1, z1, iw1;  // window coordinates of the ends
  int width;
  bool bresenham;
  bool smooth;        // antialiased (DrawState::line_smooth): half_width is its reach
  bool stippled;      // DrawState::line_stipple: the pattern's counter starts at stipple_start
  float half_width;   // smooth lines: hw of DrawState::line_smooth
  int stipple_start;  // the counter of the segment's first fragment (Mesa's (int) counter)
  PixelRect box;
  std::uint32_t varyings;  // v0[n], v1 - v0[n]
};

struct PointSetup {
  PixelRect box;  // the covered square (or, smooth, the disc's box), clamped
  float z, iw;
  bool smooth;  // antialiased: the disc of `radius` around (x, y)
  float x, y, radius;
  std::uint32_t varyings;  // v[n]
};

enum class PrimKind : std::uint8_t { Triangle, Line, Point };
struct PrimRef {
  PrimKind kind;
  std::uint32_t index;
};

inline constexpr int kTileSize = 64;

// A shaded vertex after the per-vertex half of the front end, computed once however many
// primitives share it: its outcode against the clip planes (kNonFinite when a coordinate is
// NaN or infinite) and, when it is inside every plane, its window position and that position
// snapped to fixed point.
inline constexpr unsigned kNonFinite = 1u << 31;
struct ProjectedVertex {
  WindowVertex w;
  std::int64_t X, Y;
  unsigned code;
};

// The primitives of one run of consecutive input primitives, set up and binned by one task of
// the front end; bins hold ids into this chunk's prims, in submission order.
struct FrameChunk {
  std::vector<TriangleSetup> triangles;
  std::vector<LineSetup> lines;
  std::vector<PointSetup> points;
  std::vector<PrimRef> prims;
  std::vector<float> varyings;
  std::vector<std::vector<std::uint32_t>> bins;  // tiles_x · tiles_y
  // Empties the chunk but keeps every buffer's capacity for the next draw.
  void clear() {
    triangles.clear();
    lines.clear();
    points.clear();
    prims.clear();
    varyings.clear();
    for (auto& b : bins) b.clear();
  }
};

// Everything the rasteriser needs for one draw. The front end cuts the primitive list into
// chunks of consecutive primitives (a split that depends on the count only) and sets them up in
// parallel; a tile draws chunk 0's bin, then chunk 1's, ..., which is submission order.
struct Frame {
  int varying_count = 0;
  int tiles_x = 0, tiles_y = 0;
  std::vector<FrameChunk> chunks;
  std::vector<ProjectedVertex> projected;  // one per shaded vertex (triangle draws)
  PixelRect clip;                          // framebuffer ∩ scissor
  bool empty() const {
    for (const FrameChunk& c : chunks)
      if (!c.prims.empty()) return false;
    return true;
  }
};

}  // namespace vc::pipeline::detail
