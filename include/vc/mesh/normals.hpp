#pragma once
// Surface normals of polygon meshes.

#include <span>
#include <vector>

#include "vc/mesh/mesh.hpp"

namespace vc::mesh {

// The unit normal of a planar polygon given by its vertices in counter-clockwise order, as
// the course defines it: take two sequential edges, invert the first so both emanate from
// their shared vertex V, and normalise their cross product:
//   n = normalize((V_next - V) x (V_prev - V)).
// A triangle uses its middle vertex. For a polygon of more vertices the shared vertex is the
// one with the longest cross product whose direction agrees with the polygon's area vector
// (Newell's sum), so a reflex vertex of a concave polygon or three collinear vertices
// cannot flip or zero the result. Returns the zero vector for a degenerate polygon.
Vec3 face_normal(std::span<const Vec3> polygon);
// Twice the vector area of a polygon (Newell's method): sum of cross(V_i, V_{i+1}); its
// length is twice the area of a planar polygon and its direction the normal.
Vec3 newell_area_vector(std::span<const Vec3> polygon);

// face_normal of every face, in face order.
std::vector<Vec3> face_normals(const PolygonMesh& mesh);

// Smooth vertex normals: at each corner of each face, the average of the normals of the faces
// around that vertex whose normal is within crease_angle_rad of this face's normal, each
// weighted by the face's interior angle at the vertex (Thürmer & Wüthrich 1998). A vertex
// where faces meet at a crease sharper than the angle gets one normal per smooth side, so the
// result may have more vertices than the input (other attributes are copied). crease_angle_rad
// in [0, pi]: 0 gives flat faces, pi fully smooth vertices. Faces share a vertex when they use
// the same index: weld a polygon soup first. Returns a new mesh; the input is unchanged.
PolygonMesh with_smooth_normals(const PolygonMesh& mesh, float crease_angle_rad);
// The smooth normal of with_smooth_normals at every corner (one per entry of mesh.indices),
// without building the split mesh: for readers that key vertices by their own attributes.
std::vector<Vec3> corner_normals(const PolygonMesh& mesh, float crease_angle_rad);
// Flat shading: every face gets its own vertices carrying its face normal.
PolygonMesh with_flat_normals(const PolygonMesh& mesh);

}  // namespace vc::mesh
