#include "vc/pipeline/primitive_assembly.hpp"

#include <algorithm>
#include <string>

#include "vc/core/error.hpp"

namespace vc::pipeline {

PrimitiveClass primitive_class(Topology t) {
  switch (t) {
    case Topology::Points:
      return PrimitiveClass::Points;
    case Topology::Lines:
    case Topology::LineStrip:
    case Topology::LineLoop:
      return PrimitiveClass::Lines;
    default:
      return PrimitiveClass::Triangles;
  }
}

namespace {

struct Assembler {
  Topology topology;
  AssembledPrimitives& out;

  void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t provoking,
           std::uint8_t edges = 7) {
    out.indices.push_back(a);
    out.indices.push_back(b);
    out.indices.push_back(c);
    out.indices.push_back(provoking);
    out.edge_flags.push_back(edges);
  }
  // starts: the first segment of a primitive (edge_flags of lines, for the stipple counter).
  void line(std::uint32_t a, std::uint32_t b, bool starts) {
    out.indices.insert(out.indices.end(), {a, b});
    out.edge_flags.push_back(starts ? 1 : 0);
  }

  // One run of vertices between restarts.
  void run(std::span<const std::uint32_t> v) {
    const std::size_t n = v.size();
    switch (topology) {
      case Topology::Points:
        for (auto i : v) out.indices.push_back(i);
        break;
      case Topology::Lines:
        for (std::size_t i = 0; i + 1 < n; i += 2) line(v[i], v[i + 1], true);
        break;
      case Topology::LineStrip:
        for (std::size_t i = 0; i + 1 < n; ++i) line(v[i], v[i + 1], i == 0);
        break;
      case Topology::LineLoop:
        for (std::size_t i = 0; i + 1 < n; ++i) line(v[i], v[i + 1], i == 0);
        if (n >= 2) line(v[n - 1], v[0], false);
        break;
      case Topology::Triangles:
        for (std::size_t i = 0; i + 2 < n; i += 3) tri(v[i], v[i + 1], v[i + 2], v[i + 2]);
        break;
      case Topology::TriangleStrip:
        // Odd triangles swap their first two vertices to keep the winding (GL §10.1.5).
        for (std::size_t i = 0; i + 2 < n; ++i) {
          if (i % 2 == 0)
            tri(v[i], v[i + 1], v[i + 2], v[i + 2]);
          else
            tri(v[i + 1], v[i], v[i + 2], v[i + 2]);
        }
        break;
      case Topology::TriangleFan:
        for (std::size_t i = 1; i + 1 < n; ++i) tri(v[0], v[i], v[i + 1], v[i + 1]);
        break;
      case Topology::Quads:
        // (a, b, d) has edges a-b and d-a on the boundary; (b, c, d) has b-c and c-d.
        for (std::size_t i = 0; i + 3 < n; i += 4) {
          tri(v[i], v[i + 1], v[i + 3], v[i + 3], 1 | 4);
          tri(v[i + 1], v[i + 2], v[i + 3], v[i + 3], 1 | 2);
        }
        break;
      case Topology::QuadStrip:
        // Quad i is (v2i, v2i+1, v2i+3, v2i+2) in boundary order.
        for (std::size_t i = 0; i + 3 < n; i += 2) {
          tri(v[i], v[i + 1], v[i + 2], v[i + 3], 1 | 4);
          tri(v[i + 1], v[i + 3], v[i + 2], v[i + 3], 1 | 2);
        }
        break;
      case Topology::Polygon:
        for (std::size_t i = 1; i + 1 < n; ++i) {
          std::uint8_t e = 2;  // vi - vi+1 is a boundary edge
          if (i == 1) e |= 1;
          if (i + 2 == n) e |= 4;
          tri(v[0], v[i], v[i + 1], v[0], e);
        }
        break;
    }
  }
};

}  // namespace

namespace {
// An upper bound of the index count assemble_primitives writes for n input indices.
std::size_t assembled_size(Topology t, std::size_t n) {
  switch (primitive_class(t)) {
    case PrimitiveClass::Points:
      return n;
    case PrimitiveClass::Lines:
      return 2 * n + 2;
    case PrimitiveClass::Triangles:
      // Strips, fans, quads and polygons write at most 4 indices per input index.
      return t == Topology::Triangles ? 4 * (n / 3) + 4 : 4 * n + 4;
  }
  return 0;
}
}  // namespace

AssembledPrimitives assemble_primitives(Topology topology, std::span<const std::uint32_t> indices,
                                        std::optional<std::uint32_t> restart,
                                        std::size_t vertex_count, const char* op) {
  AssembledPrimitives out;
  assemble_primitives(topology, indices, restart, vertex_count, op, out);
  return out;
}

void assemble_primitives(Topology topology, std::span<const std::uint32_t> indices,
                         std::optional<std::uint32_t> restart, std::size_t vertex_count,
                         const char* op, AssembledPrimitives& out) {
  if (topology == Topology::Triangles && !restart && vertex_count <= 0xffffffffu) {
    // The common case in a straight loop: (a, b, c) -> (a, b, c, c), every edge a boundary
    // edge. The buffers are resized, not cleared first, so kept capacity is not zeroed again.
    const auto limit = std::uint32_t(vertex_count);
    bool in_range = true;
    for (const std::uint32_t v : indices) in_range &= v < limit;
    if (in_range) {
      const std::size_t m = indices.size() / 3;
      out.kind = PrimitiveClass::Triangles;
      out.indices.resize(4 * m);
      out.edge_flags.resize(m);
      std::fill(out.edge_flags.begin(), out.edge_flags.end(), std::uint8_t(7));
      std::uint32_t* d = out.indices.data();
      const std::uint32_t* s = indices.data();
      for (std::size_t k = 0; k < m; ++k) {
        d[4 * k] = s[3 * k];
        d[4 * k + 1] = s[3 * k + 1];
        d[4 * k + 2] = d[4 * k + 3] = s[3 * k + 2];
      }
      return;
    }
  }
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const std::uint32_t v = indices[i];
    if (restart && v == *restart) continue;
    if (v >= vertex_count)
      throw_invalid(op, "indices",
                    "index " + std::to_string(v) + " at position " + std::to_string(i) +
                        " is out of range for " + std::to_string(vertex_count) + " vertices");
  }
  out.kind = primitive_class(topology);
  out.indices.clear();
  out.edge_flags.clear();
  out.indices.reserve(assembled_size(topology, indices.size()));
  out.edge_flags.reserve(out.indices.capacity() / 4);
  Assembler a{topology, out};
  std::size_t start = 0;
  for (std::size_t i = 0; i <= indices.size(); ++i) {
    if (i == indices.size() || (restart && indices[i] == *restart)) {
      a.run(indices.subspan(start, i - start));
      start = i + 1;
    }
  }
}

}  // namespace vc::pipeline
