#pragma once
// The geometry front end of a draw, after the vertex stage: clip, perspective division and
// viewport, cull, triangle/line/point setup and binning. It does not depend on the program
// (varyings are plain floats here), so it is compiled once, in src/pipeline/front_end.cpp.

#include "vc/pipeline/detail/frame.hpp"
#include "vc/pipeline/primitive_assembly.hpp"
#include "vc/pipeline/state.hpp"

namespace vc::pipeline::detail {

// flat_mask: bit i set = varying float i takes the provoking vertex's value.
void build_frame(const DrawState& state, Index fb_width, Index fb_height,
                 const VertexBuffer& vertices, const AssembledPrimitives& prims,
                 std::uint64_t flat_mask, Frame& frame);

}  // namespace vc::pipeline::detail
