#pragma once
// GLUT's solids and wireframes as meshes (Kilgard 1996, "The OpenGL Utility Toolkit (GLUT)
// Programming Interface, API Version 3", section 11; sizes and orientations as freeglut).
//
// Every solid is a PolygonMesh, faces counter-clockwise seen from outside, with unit outward
// normals (per vertex for curved surfaces, per face for flat ones) and, where a
// parametrisation makes them natural, texture coordinates. Curved surfaces repeat the vertices
// of their texture seam (and the poles once per slice) so that (s, t) can run 0..1: weld by
// position to get the closed topology. Flat faces have their own vertices, since GLUT draws
// them with face normals. The wire version of each shape is the set of unique edges of its
// solid's faces, as GLUT's wire shapes draw the same grid of lines.
//
// Counts are int: GLUT's `GLint slices`; each is checked to be at least the minimum for a
// closed shape and at most 1 << 14 (so no call makes more than about 2^28 vertices).

#include "vc/mesh/mesh.hpp"

namespace vc::shapes {

using mesh::LineMesh;
using mesh::PolygonMesh;

// glutSolidSphere: radius > 0, centred at the origin, poles on the z axis; slices >= 3 around
// z (longitude, s = phi / 2 pi), stacks >= 2 from +z to -z (latitude, t = 1 - theta / pi).
PolygonMesh solid_sphere(float radius, int slices, int stacks);
LineMesh wire_sphere(float radius, int slices, int stacks);

// glutSolidCube: an axis-aligned cube of edge `size` > 0 centred at the origin; 6 quads, each
// with its own 4 vertices, face normal and texcoords (0,0)..(1,1).
PolygonMesh solid_cube(float size);
LineMesh wire_cube(float size);

// glutSolidCone: base disk of radius `base` > 0 in z = 0, apex at (0, 0, height > 0); the side
// in `stacks` >= 1 bands, `slices` >= 3 around, and the base closed by a fan of triangles.
PolygonMesh solid_cone(float base, float height, int slices, int stacks);
LineMesh wire_cone(float base, float height, int slices, int stacks);

// glutSolidCylinder (freeglut): radius > 0, from z = 0 to z = height > 0, with both caps.
PolygonMesh solid_cylinder(float radius, float height, int slices, int stacks);
LineMesh wire_cylinder(float radius, float height, int slices, int stacks);

// glutSolidTorus: the tube of radius inner_radius > 0 swept around the z axis at distance
// outer_radius > inner_radius from it; `sides` >= 3 around the tube, `rings` >= 3 around z.
// (GLUT's names: innerRadius is the tube's radius, outerRadius the ring's.)
PolygonMesh solid_torus(float inner_radius, float outer_radius, int sides, int rings);
LineMesh wire_torus(float inner_radius, float outer_radius, int sides, int rings);

// The Platonic solids with GLUT's fixed sizes: tetrahedron and octahedron and icosahedron of
// circumradius 1 (glutSolidTetrahedron's first vertex at (1, 0, 0)... as freeglut), the
// dodecahedron with circumradius sqrt(3) (vertices (±1, ±1, ±1) among them), flat faces.
PolygonMesh solid_tetrahedron();
PolygonMesh solid_octahedron();
PolygonMesh solid_dodecahedron();
PolygonMesh solid_icosahedron();
LineMesh wire_tetrahedron();
LineMesh wire_octahedron();
LineMesh wire_dodecahedron();
LineMesh wire_icosahedron();

// glutSolidTeapot(size): Newell's 32 bicubic Bézier patches, each evaluated on a
// (grid + 1) × (grid + 1) lattice of (u, v) (grid in [1, 256]; GLUT uses 10 for the solid and
// 10 for the wire teapot), as GLUT places it: scaled by size / 2 (size > 0), body bottom at
// y = -0.75 size, lid up +y, spout towards +x. Normals from the patch derivatives
// (∂P/∂u × ∂P/∂v, normalised, outward); texcoords the patch's (u, v). Each patch has its
// own vertices, as GLUT draws them; the teapot is not closed (the lid rests on the rim).
PolygonMesh solid_teapot(float size, int grid = 10);
LineMesh wire_teapot(float size, int grid = 10);

// A shape by GLUT's name without the glutSolid prefix ("teapot", "sphere", "cube", "cone",
// "torus", "cylinder", "tetrahedron", "octahedron", "dodecahedron", "icosahedron"), at sizes
// that fit a unit-radius view (sphere radius 1, 32 x 16; cube 1.5; cone 1 x 2, ...). Throws
// InvalidArgument for other names.
PolygonMesh solid_by_name(std::string_view name);
// The names solid_by_name accepts.
const std::vector<std::string_view>& shape_names();

}  // namespace vc::shapes
