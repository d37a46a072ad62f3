#pragma once
// Linked primitives (the course's "meshes"): triangle strips and fans, where N triangles need
// N + 2 vertices instead of 3N, and quad strips, where N × M quads need (N + 1)(M + 1)
// vertices instead of 4NM; and a stripifier that turns a triangle list into strips.

#include <cstdint>
#include <span>
#include <vector>

#include "vc/mesh/mesh.hpp"

namespace vc::mesh {

// The triangles of a GL_TRIANGLE_STRIP: triangle i is (s_i, s_i+1, s_i+2) for even i and
// (s_i+1, s_i, s_i+2) for odd i, so all keep the winding of the first (OpenGL 1.x spec 2.6.1).
// N + 2 indices give N triangles (3N indices); fewer than 3 give none.
std::vector<std::uint32_t> triangles_from_strip(std::span<const std::uint32_t> strip);
// The triangles of a GL_TRIANGLE_FAN: triangle i is (s_0, s_i+1, s_i+2).
std::vector<std::uint32_t> triangles_from_fan(std::span<const std::uint32_t> fan);
// The quads of a GL_QUAD_STRIP: quad i is (s_2i, s_2i+1, s_2i+3, s_2i+2), counter-clockwise
// when the pairs run along the strip; 2N + 2 indices give N quads as a polygon mesh face list
// (4 indices per quad). An odd last index is ignored, as GL does.
std::vector<std::uint32_t> quads_from_quad_strip(std::span<const std::uint32_t> strip);
// A grid of (columns + 1) × (rows + 1) vertices, vertex (i, j) at index j (columns + 1) + i,
// as rows quad strips: the polygon mesh of columns × rows quads, each (i,j), (i+1,j),
// (i+1,j+1), (i,j+1). Vertex positions are left to the caller (`positions` is empty).
PolygonMesh quad_grid(Index columns, Index rows);

struct Stripification {
  std::vector<std::vector<std::uint32_t>> strips;  // each a GL_TRIANGLE_STRIP, >= 3 indices
  Index vertices_before = 0;  // 3 × triangles: the vertices sent as a triangle list
  Index vertices_after = 0;   // total strip length: the vertices sent as strips
};

// Greedy stripification (after SGI's tomesh and Evans, Skiena & Varshney 1996): start at the
// first unused triangle, try its three rotations, walk across shared edges while the next
// triangle keeps the strip's alternating winding and is unused, keep the longest. Every
// triangle lands in exactly one strip with its winding preserved; degenerate triangles
// (repeated index) become strips of their own. O(T) expected.
Stripification stripify(const TriangleMesh& mesh);

}  // namespace vc::mesh
