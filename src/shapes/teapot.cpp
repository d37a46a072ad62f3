// glutSolidTeapot / glutWireTeapot: Newell's Bézier patches evaluated on a grid.
#include <algorithm>
#include <cmath>

#include "surface_grid.hpp"
#include "teapot_data.hpp"
#include "vc/mesh/weld.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::shapes {

namespace {

using math::Vec3d;

// Cubic Bernstein polynomials B_k(t) and their derivatives (Bézier 1968, de Casteljau 1959).
void bernstein(double t, double b[4], double db[4]) {
  const double s = 1.0 - t;
  b[0] = s * s * s;
  b[1] = 3.0 * t * s * s;
  b[2] = 3.0 * t * t * s;
  b[3] = t * t * t;
  db[0] = -3.0 * s * s;
  db[1] = 3.0 * s * s - 6.0 * t * s;
  db[2] = 6.0 * t * s - 3.0 * t * t;
  db[3] = 3.0 * t * t;
}

Vec3d control(int patch, int row, int col) {
  const float* p = detail::kTeapotVertices[detail::kTeapotPatches[patch][4 * row + col]];
  return {double(p[0]), double(p[1]), double(p[2])};
}

struct PatchSample {
  Vec3d p, du, dv;
};

// P(u, v) = sum_r sum_c B_r(v) B_c(u) P[r][c]: u runs along a row of control points, v across.
PatchSample evaluate(int patch, double u, double v) {
  double bu[4], dbu[4], bv[4], dbv[4];
  bernstein(u, bu, dbu);
  bernstein(v, bv, dbv);
  PatchSample s{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      const Vec3d q = control(patch, r, c);
      s.p += q * (bv[r] * bu[c]);
      s.du += q * (bv[r] * dbu[c]);
      s.dv += q * (dbv[r] * bu[c]);
    }
  return s;
}

// The outward unit normal du × dv. Where a patch edge collapses to a point (the lid's knob and
// the bottom's centre) du vanishes, so the normal is taken just inside the patch, where it
// tends to the limit normal.
Vec3d patch_normal(int patch, double u, double v) {
  for (double nudge = 0.0; nudge <= 1e-2; nudge = nudge == 0.0 ? 1e-6 : nudge * 10.0) {
    const double uu = u < 0.5 ? u + nudge : u - nudge, vv = v < 0.5 ? v + nudge : v - nudge;
    const PatchSample s = evaluate(patch, uu, vv);
    const Vec3d n = math::cross(s.du, s.dv);
    if (math::length(n) > 1e-12) return math::normalize(n);
  }
  return {};
}

}  // namespace

namespace detail {

void append_teapot_patch(PolygonMesh& m, int patch, float size, int grid) {
  // GLUT's placement: rotate Newell's z-up data to y-up, lower by 1.5, scale by size / 2.
  const double k = 0.5 * double(size);
  auto place = [&](const Vec3d& p) {
    return math::Vec3(float(k * p.x), float(k * (p.z - 1.5)), float(-k * p.y));
  };
  auto turn = [](const Vec3d& n) { return math::Vec3(float(n.x), float(n.z), float(-n.y)); };
  const std::size_t first_face = std::size_t(m.face_count());
  append_grid(m, grid, grid, [&](int j, int i) {
    const double u = double(j) / grid, v = double(i) / grid;
    return SurfacePoint{place(evaluate(patch, u, v).p), turn(patch_normal(patch, u, v))};
  });
  // append_grid winds counter-clockwise about dv × du; the outward normal is du × dv, so
  // reverse this patch's faces.
  for (std::size_t f = first_face; f < std::size_t(m.face_count()); ++f)
    std::reverse(m.indices.begin() + m.face_starts[f], m.indices.begin() + m.face_starts[f + 1]);
}

}  // namespace detail

PolygonMesh solid_teapot(float size, int grid) {
  detail::check_size("solid_teapot", "size", size);
  check_arg(grid >= 1 && grid <= 256, "solid_teapot", "grid", "must be in [1, 256]");
  PolygonMesh m;
  for (int patch = 0; patch < detail::kTeapotPatchCount; ++patch)
    detail::append_teapot_patch(m, patch, size, grid);
  detail::compact_vertices(m);
  return m;
}

LineMesh wire_teapot(float size, int grid) {
  // Patches meet along shared control points, so their edge vertices agree to rounding:
  // weld within a millionth of the size to draw each shared line once.
  return mesh::edges_as_lines(
      mesh::weld(solid_teapot(size, grid), {.tolerance = 1e-6f * size}).mesh);
}

}  // namespace vc::shapes
