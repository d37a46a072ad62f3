#pragma once
// Polygon soup -> indexed mesh: vertices closer than a tolerance become one.

#include "vc/mesh/mesh.hpp"

namespace vc::mesh {

struct WeldOptions {
  // Positions within this Euclidean distance (same units as the positions, >= 0) are merged.
  float tolerance = 0.0f;
  // Also require equal normals, texcoords and colours (within tolerance), so seams where
  // attributes differ stay split. False merges by position alone, keeping the first vertex's
  // attributes.
  bool compare_attributes = false;
};

struct WeldResult {
  PolygonMesh mesh;
  Index merged_vertices = 0;         // input vertices that were replaced by an earlier one
  Index removed_faces = 0;           // faces left with fewer than 3 distinct corners
  std::vector<std::uint32_t> remap;  // input vertex -> output vertex
};

// Welds the vertices of `soup` (e.g. a mesh whose faces share no vertices, as STL or an
// exported polygon list gives). Vertices are visited in order and each joins the first
// earlier representative within tolerance, found through a spatial hash of cubic cells of
// edge max(tolerance, tiny) (O(n) expected, not O(n²)); so the result is deterministic.
// Consecutive repeated corners left by the merge are dropped, faces with < 3 corners removed.
// Merging is not transitive across chains: a vertex joins a representative, never a chain.
WeldResult weld(const PolygonMesh& soup, const WeldOptions& options = {});

}  // namespace vc::mesh
