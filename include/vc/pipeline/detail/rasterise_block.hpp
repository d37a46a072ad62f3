#pragma once
// The per-pixel half of triangle rasterisation for one 8×8 block of pixels, in SIMD
// (src/pipeline/rasterise_block_hwy.cpp, Highway with dynamic dispatch): coverage, depth,
// the early depth test and the perspective weights of all 64 pixels at once, and the write of
// the block's shaded colours to an RGBA8 buffer. What stays per fragment in the rasteriser
// template is the program's own work: interpolating its varyings and calling fragment().
//
// Every value is the one the scalar loops in rasterise.hpp compute, by the same float
// operations in the same order (tests/pipeline/fast_path_test.cpp holds the two to the same
// bytes on every Highway target). Edge values are formed in double: they are integers below
// 2^53 (clipping keeps snapped coordinates within 2^25, see frame.hpp), so every sum is exact,
// and their conversion to float rounds once, as the scalar float(int64) does.

#include <cstdint>

#include "vc/core/pixel.hpp"
#include "vc/pipeline/state.hpp"

namespace vc::pipeline::detail {

inline constexpr int kBlockSize = 8;  // pixels per block side; 64-bit masks, bit y · 8 + x

struct BlockEdges {
  double e[3];                  // E_i at the centre of the block's pixel (0, 0)
  double step_x[3], step_y[3];  // E_i(x + 1, y) - E_i(x, y) and E_i(x, y + 1) - E_i(x, y)
  double bias[3];               // covered when E_i >= bias_i for every i
  int x_lo, x_hi, y_lo, y_hi;   // the pixels of the block that may be drawn (inclusive)
  bool inside = false;          // every pixel of the block is inside the three edges
  float inv_area, z0, dz1, dz2, z_lo, z_hi;
  float iw[3];
};

// The early depth test of the block, run when `depth` is set: compares each covered pixel's
// z with the stored value by `func`, drops the pixels that fail and, when `write`, stores z
// for those that pass. The block must lie inside the depth buffer.
struct BlockDepthTest {
  float* depth = nullptr;  // the block's pixel (0, 0)
  Index stride = 0;        // floats per row
  CompareFunc func = CompareFunc::Always;
  bool write = false;
};

// Per pixel of the block (index y · 8 + x): window depth clamped to the depth range, 1/w
// (interpolated), and the perspective-correct weights p1, p2 of vertices 1 and 2. Computed for
// every pixel, covered or not: a quad's helper pixels need their varyings for derivatives.
struct BlockFragments {
  std::uint64_t mask = 0;  // covered, inside the drawable rectangle, passing the early test
  alignas(64) float z[64];
  alignas(64) float iw[64];
  alignas(64) float p1[64];
  alignas(64) float p2[64];
};

void rasterise_block(const BlockEdges& edges, const BlockDepthTest& depth, BlockFragments& out);

// Writes the RGBA colours colour[4 k .. 4 k + 3] of each pixel k whose bit is set in `mask`
// to the RGBA8 block at dst (row r at dst + r · row_bytes), as unorm8_from_float; with
// `blend_src_alpha`, blended over the stored colour first with SrcAlpha, OneMinusSrcAlpha,
// Add for colour and alpha (the source clamped to [0, 1], GL §17.3.6).
void write_block_rgba8(const float* colour, std::uint64_t mask, u8* dst, Index row_bytes,
                       bool blend_src_alpha);

// write_block_rgba8 of colours held per 2×2 quad, as a batch program leaves them: the quad
// slot s (0 <= s < 16) with lane 0 at block pixel (2 (s % 4), 2 (s / 4)) has the colours of
// its lanes k (as QuadContext) at quad_colour[s][4 k .. 4 k + 3]. A slot without a pixel in
// `mask` may point at any 16 readable floats.
void write_block_quads_rgba8(const float* const* quad_colour, std::uint64_t mask, u8* dst,
                             Index row_bytes, bool blend_src_alpha);

// write_block_rgba8 of colours interpolated over the block, for programs whose fragment colour
// is a varying unchanged (Gouraud shading): channel c of pixel k is
// v0[c] + f.p1[k] · d1[c] + f.p2[k] · d2[c], as the rasteriser interpolates a varying, with
// v0 the value at vertex 0 and d1, d2 the differences at vertices 1 and 2.
void write_block_interpolated_rgba8(const BlockFragments& f, std::uint64_t mask, const float* v0,
                                    const float* d1, const float* d2, u8* dst, Index row_bytes,
                                    bool blend_src_alpha);

}  // namespace vc::pipeline::detail
