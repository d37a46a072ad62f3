#pragma once
// Counts and measures of a mesh, for `viscomp mesh info` and tests.

#include "vc/mesh/bounds.hpp"
#include "vc/mesh/mesh.hpp"

namespace vc::mesh {

struct MeshStatistics {
  Index vertices = 0, faces = 0, triangles = 0;  // triangles after fan triangulation
  Index edges = 0, boundary_edges = 0, non_manifold_edges = 0, non_manifold_vertices = 0;
  Index isolated_vertices = 0, components = 0, euler_characteristic = 0;
  bool manifold = false, closed = false, oriented = false;
  double area = 0.0;    // sum of face areas (|Newell vector| / 2), in position units squared
  double volume = 0.0;  // signed enclosed volume (divergence theorem); meaningful when closed
  Aabb bounds;
};

// Topology is taken over the indices as given: weld a soup (or an OBJ whose vertices are
// split by texcoords/normals) by position first to count shared edges.
MeshStatistics statistics(const PolygonMesh& mesh);

// Sum of face areas and signed volume of the surface as a closed shell (1/6 sum of
// a · (b × c) over fan triangles; positive when faces wind counter-clockwise seen from out).
double surface_area(const PolygonMesh& mesh);
double signed_volume(const PolygonMesh& mesh);

}  // namespace vc::mesh
