#pragma once
// Polygon tessellation as GLU's (gluTess*, OpenGL Utility Library 1.3 spec, chapter 5):
// contours (concave, with holes, self-intersecting) in a plane, a winding rule that says which
// regions are inside, and triangles covering exactly the inside regions. Crossings of edges
// become new vertices, reported with the input vertices they combine (GLU's
// GLU_TESS_COMBINE callback), and so do the points where the decomposition cuts an edge.
// The algorithm (a trapezoidal decomposition of the planar arrangement, not GLU's monotone
// regions) and why: docs/glu-tessellator.md.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "vc/core/pixel.hpp"
#include "vc/math/vec.hpp"

namespace vc::glu {

// Which regions are inside, from the winding number w of a region: the number of times the
// contours wind around it counter-clockwise (seen from the normal) minus clockwise.
enum class WindingRule {
  Odd,        // GLU_TESS_WINDING_ODD: w odd (the default, the even-odd rule)
  NonZero,    // GLU_TESS_WINDING_NONZERO: w != 0
  Positive,   // GLU_TESS_WINDING_POSITIVE: w > 0
  Negative,   // GLU_TESS_WINDING_NEGATIVE: w < 0
  AbsGeqTwo,  // GLU_TESS_WINDING_ABS_GEQ_TWO: |w| >= 2
};
bool winding_inside(WindingRule rule, int winding);

// A vertex made by the tessellator: vertices[vertex] = sum of weights[k] * vertices[sources[k]]
// (weights sum to 1; unused slots have weight 0 and repeat sources[0]).
struct CombinedVertex {
  std::uint32_t vertex = 0;
  std::array<std::uint32_t, 4> sources{};
  std::array<double, 4> weights{};
};

struct Tessellation {
  // The input vertices, contour after contour in the order given, then the new vertices.
  std::vector<math::Vec3d> vertices;
  std::vector<std::uint32_t> triangles;  // 3 per triangle, counter-clockwise about the normal
  std::vector<CombinedVertex> combined;  // one per new vertex, in vertex order
  math::Vec3d normal;                    // the plane normal used (given or computed)
  Index input_vertex_count = 0;
};

struct TessellateOptions {
  WindingRule rule = WindingRule::Odd;
  // The polygon's normal (GLU's gluTessNormal); zero: computed from the contours (Newell's
  // sum, as GLU), and (0, 0, 1) if they have no area. Contours are projected on the plane
  // perpendicular to it; counter-clockwise about it counts +1.
  math::Vec3d normal{0.0};
};

// Tessellates the contours (each a closed loop of >= 1 vertices; loops of fewer than 3 distinct
// points add no area). Coordinates must be finite; the total vertex count is limited to 16384
// (the crossing search is O(E^2) in the worst case, O(E log E + E k) for k edges overlapping
// an edge's height). Throws vc::Error(InvalidArgument) otherwise.
Tessellation tessellate(std::span<const std::vector<math::Vec3d>> contours,
                        const TessellateOptions& options = {});

// The winding number of point p (in the plane of normal n, projected as tessellate does)
// with respect to the contours: the definition the winding rules are applied to.
int winding_number(std::span<const std::vector<math::Vec3d>> contours, const math::Vec3d& p,
                   const math::Vec3d& normal);

// GLU's object-style interface over tessellate(): gluTessBeginPolygon, gluTessBeginContour,
// gluTessVertex, gluTessEndContour, gluTessEndPolygon.
class Tessellator {
 public:
  void set_winding_rule(WindingRule rule) { options_.rule = rule; }
  void set_normal(const math::Vec3d& n) { options_.normal = n; }
  void begin_polygon() { contours_.clear(); }
  void begin_contour() { contours_.emplace_back(); }
  void vertex(const math::Vec3d& p);  // InvalidArgument outside begin_contour
  void end_contour() {}
  Tessellation end_polygon() { return tessellate(contours_, options_); }

 private:
  TessellateOptions options_;
  std::vector<std::vector<math::Vec3d>> contours_;
};

}  // namespace vc::glu
