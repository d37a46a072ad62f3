#pragma once
// Primitive assembly: turns a vertex sequence (an index list) and a topology into points,
// lines and triangles, GL's way (OpenGL 4.5 §10.1, and 2.1 §2.6.1 for quads and polygons).
//
// Provoking vertex (whose flat varyings a primitive takes), as GL's default
// GL_LAST_VERTEX_CONVENTION: the last vertex of each line or triangle; for quads the 4th, for a
// quad strip the last of each quad (vertex 2i+3), for a polygon the first vertex.
// A quad (a, b, c, d) is split into (a, b, d) and (b, c, d); a polygon (v0..vn) into the fan
// (v0, vi, vi+1). Strips and fans restart at `restart` (primitive restart index); incomplete
// primitives are dropped.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "vc/pipeline/state.hpp"

namespace vc::pipeline {

enum class PrimitiveClass { Points, Lines, Triangles };

PrimitiveClass primitive_class(Topology t);

struct AssembledPrimitives {
  PrimitiveClass kind = PrimitiveClass::Triangles;
  // Points: 1 index each; lines: (a, b); triangles: (a, b, c, provoking). Indices into the
  // vertex array. For lines the provoking vertex is always b.
  std::vector<std::uint32_t> indices;
  // For triangles: which edges are polygon boundary edges (bit 0: a-b, 1: b-c, 2: c-a), so a
  // line-mode polygon does not draw the diagonals of quads and polygons (GL's edge flags).
  // For lines: 1 where the segment starts a primitive (GL_LINES: every one), which resets the
  // line stipple.
  std::vector<std::uint8_t> edge_flags;
};

// `indices` lists the vertex sequence (restart values included); every other value must be
// < vertex_count, else vc::Error (InvalidArgument) naming `op`.
AssembledPrimitives assemble_primitives(Topology topology, std::span<const std::uint32_t> indices,
                                        std::optional<std::uint32_t> restart,
                                        std::size_t vertex_count, const char* op);
// The same into `out`, whose buffers are reused (a draw keeps them from one call to the next).
void assemble_primitives(Topology topology, std::span<const std::uint32_t> indices,
                         std::optional<std::uint32_t> restart, std::size_t vertex_count,
                         const char* op, AssembledPrimitives& out);

}  // namespace vc::pipeline
