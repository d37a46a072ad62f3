#pragma once
// Newell's teapot control points (see teapot_data.cpp for the origin).

#include <cstdint>

#include "vc/mesh/mesh.hpp"

namespace vc::shapes::detail {

inline constexpr int kTeapotPatchCount = 32;
inline constexpr int kTeapotVertexCount = 290;
extern const std::uint16_t kTeapotPatches[kTeapotPatchCount][16];
extern const float kTeapotVertices[kTeapotVertexCount][3];

// Appends patch `patch` (0..31) as solid_teapot places it: a (grid + 1)^2 lattice, faces
// counter-clockwise outside, normals du × dv. Collapsed corners leave unused vertices.
void append_teapot_patch(mesh::PolygonMesh& m, int patch, float size, int grid);

}  // namespace vc::shapes::detail
