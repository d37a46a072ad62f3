#pragma once
// GLU's quadrics (gluNewQuadric, gluSphere, gluCylinder, gluDisk, gluPartialDisk; OpenGL
// Utility Library 1.3 spec, chapter 6) as meshes: the vertices GLU would send, with its
// orientation, normal and texture-coordinate conventions.
//
// Conventions (as SGI's reference quad.c): angle theta around z is measured from +y towards +x,
// so a vertex at radius r is (r sin theta, r cos theta, z); slice i is at theta = 2 pi i /
// slices (partial disk: start + sweep i / slices, degrees). Sphere stack j is at rho = pi j /
// stacks from +z. Texcoords: sphere (i / slices, 1 - j / stacks), cylinder
// (i / slices, j / stacks), disk ((x / outer + 1) / 2, (y / outer + 1) / 2).

#include "vc/mesh/mesh.hpp"

namespace vc::glu {

enum class QuadricNormals { None, Flat, Smooth };   // GLU_NONE, GLU_FLAT, GLU_SMOOTH
enum class QuadricOrientation { Outside, Inside };  // GLU_OUTSIDE, GLU_INSIDE

// gluQuadricNormals / gluQuadricOrientation / gluQuadricTexture state.
struct Quadric {
  QuadricNormals normals = QuadricNormals::Smooth;
  QuadricOrientation orientation = QuadricOrientation::Outside;
  bool texture = false;
};

// gluSphere: radius > 0, slices >= 2, stacks >= 1 (GLU's minimums; at most 16384 each).
// Texcoords s = i / slices, t = 1 - j / stacks.
mesh::PolygonMesh sphere(const Quadric& q, double radius, int slices, int stacks);
// gluCylinder: from radius base at z = 0 to radius top at z = height (a cone when top = 0), no
// caps; base, top >= 0 (not both 0), height > 0; slices >= 2, stacks >= 1.
mesh::PolygonMesh cylinder(const Quadric& q, double base, double top, double height, int slices,
                           int stacks);
// gluDisk: the annulus inner <= r <= outer in z = 0 (inner >= 0, outer > inner), facing +z
// when outside; slices >= 2, loops >= 1.
mesh::PolygonMesh disk(const Quadric& q, double inner, double outer, int slices, int loops);
// gluPartialDisk: the part of the disk from start_deg through start_deg + sweep_deg (degrees,
// sweep in [-360, 360], clamped as GLU does).
mesh::PolygonMesh partial_disk(const Quadric& q, double inner, double outer, int slices, int loops,
                               double start_deg, double sweep_deg);

}  // namespace vc::glu
