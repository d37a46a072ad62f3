#pragma once
// The varyings of the live quads of an 8×8 block in SIMD (src/pipeline/interpolate_block_hwy.cpp,
// Highway with dynamic dispatch), for programs that shade a block's quads in one call
// (fragment_quads). Every float is the rasteriser's scalar interpolation
// (TileRasteriser::interpolate_quad), v0 + p1 · d1 + p2 · d2, by the same float operations in
// the same order (no fused multiply-add): tests/pipeline/fast_path_test.cpp holds the two to
// the same bytes on every Highway target.

#include "vc/pipeline/detail/rasterise_block.hpp"

namespace vc::pipeline::detail {

// Quad slot s (0 <= s < 16) of a block has its lane 0 at block pixel (2 (s % 4), 2 (s / 4)).
// For each slot whose bit is set in `quads`, in slot order (the n-th set bit is quad n):
//   out[(4 n + k) · floats + i] = vv[i] + p1 · vv[floats + i] + p2 · vv[2 floats + i]
// with (p1, p2) = (f.p1, f.p2) at lane k's pixel (lanes as QuadContext). vv holds each
// float's value at vertex 0, then its differences at vertices 1 and 2 (as the rasteriser's
// varying planes); 0 < floats <= kMaxVaryingFloats. out holds 4 · floats floats per set bit.
void interpolate_block_quads(const float* vv, int floats, const BlockFragments& f, unsigned quads,
                             float* out);

}  // namespace vc::pipeline::detail
