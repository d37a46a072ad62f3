// The tessellator against GLU's own (libGLU from Mesa: gluNewTess and its callbacks, which work
// without a GL context) and against the definition of the winding rules.
#include <GL/glu.h>

#ifndef CALLBACK
#define CALLBACK  // Windows' calling convention for GLU callbacks; nothing elsewhere
#endif
#include <gtest/gtest.h>

#include <deque>
#include <numbers>

#include "vc/core/error.hpp"
#include "vc/glu/tessellator.hpp"

namespace vc::glu {
namespace {

using math::Vec3d;
using Contours = std::vector<std::vector<Vec3d>>;

// ---- GLU as the oracle: triangles only (an edge-flag callback makes GLU emit GL_TRIANGLES).
struct GluResult {
  std::vector<Vec3d> triangles;  // 3 points per triangle
  std::vector<Vec3d> combined;   // the points of GLU's combine callbacks
  bool error = false;
};

struct GluState {
  GluResult* out;
  std::deque<std::array<double, 3>> storage;
};

void CALLBACK on_begin(GLenum type, void*) {
  EXPECT_EQ(type, GLenum(GL_TRIANGLES));
}
void CALLBACK on_edge_flag(GLboolean, void*) {}
void CALLBACK on_vertex(void* v, void* data) {
  const auto* p = static_cast<const double*>(v);
  static_cast<GluState*>(data)->out->triangles.push_back({p[0], p[1], p[2]});
}
void CALLBACK on_end(void*) {}
void CALLBACK on_combine(GLdouble coords[3], void* [4], GLfloat[4], void** out, void* data) {
  auto* s = static_cast<GluState*>(data);
  s->storage.push_back({coords[0], coords[1], coords[2]});
  s->out->combined.push_back({coords[0], coords[1], coords[2]});
  *out = s->storage.back().data();
}
void CALLBACK on_error(GLenum, void* data) {
  static_cast<GluState*>(data)->out->error = true;
}

GLdouble glu_rule(WindingRule r) {
  switch (r) {
    case WindingRule::Odd:
      return GLU_TESS_WINDING_ODD;
    case WindingRule::NonZero:
      return GLU_TESS_WINDING_NONZERO;
    case WindingRule::Positive:
      return GLU_TESS_WINDING_POSITIVE;
    case WindingRule::Negative:
      return GLU_TESS_WINDING_NEGATIVE;
    case WindingRule::AbsGeqTwo:
      return GLU_TESS_WINDING_ABS_GEQ_TWO;
  }
  return GLU_TESS_WINDING_ODD;
}

GluResult glu_tessellate(const Contours& contours, WindingRule rule) {
  GluResult result;
  GluState state{&result, {}};
  GLUtesselator* t = gluNewTess();
  using Fn = _GLUfuncptr;
  gluTessCallback(t, GLU_TESS_BEGIN_DATA, reinterpret_cast<Fn>(on_begin));
  gluTessCallback(t, GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<Fn>(on_edge_flag));
  gluTessCallback(t, GLU_TESS_VERTEX_DATA, reinterpret_cast<Fn>(on_vertex));
  gluTessCallback(t, GLU_TESS_END_DATA, reinterpret_cast<Fn>(on_end));
  gluTessCallback(t, GLU_TESS_COMBINE_DATA, reinterpret_cast<Fn>(on_combine));
  gluTessCallback(t, GLU_TESS_ERROR_DATA, reinterpret_cast<Fn>(on_error));
  gluTessProperty(t, GLU_TESS_WINDING_RULE, glu_rule(rule));
  gluTessNormal(t, 0, 0, 1);
  gluTessBeginPolygon(t, &state);
  for (const auto& c : contours) {
    gluTessBeginContour(t);
    for (const Vec3d& p : c) {
      state.storage.push_back({p.x, p.y, p.z});
      gluTessVertex(t, state.storage.back().data(), state.storage.back().data());
    }
    gluTessEndContour(t);
  }
  gluTessEndPolygon(t);
  gluDeleteTess(t);
  return result;
}

// ---- Measures.
double signed_area(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}

double area_of(const std::vector<Vec3d>& tri) {
  double s = 0;
  for (std::size_t i = 0; i + 2 < tri.size(); i += 3)
    s += std::abs(signed_area(tri[i], tri[i + 1], tri[i + 2]));
  return s;
}

std::vector<Vec3d> ours_as_points(const Tessellation& t) {
  std::vector<Vec3d> p;
  for (const auto i : t.triangles) p.push_back(t.vertices[i]);
  return p;
}

// ---- Test polygons (z = 0, counter-clockwise unless said).
Contours concave_arrow() {
  return {{{0, 0, 0}, {4, 0, 0}, {4, 3, 0}, {2, 1, 0}, {0, 3, 0}}};
}
Contours comb() {  // a comb of three teeth: many reflex vertices
  return {{{0, 0, 0},
           {7, 0, 0},
           {7, 4, 0},
           {6, 4, 0},
           {6, 1, 0},
           {5, 1, 0},
           {5, 4, 0},
           {4, 4, 0},
           {4, 1, 0},
           {3, 1, 0},
           {3, 4, 0},
           {2, 4, 0},
           {2, 1, 0},
           {1, 1, 0},
           {1, 4, 0},
           {0, 4, 0}}};
}
Contours square_with_hole(bool hole_clockwise) {
  Contours c = {{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}},
                {{3, 3, 0}, {7, 3, 0}, {7.5, 7, 0}, {3, 6, 0}}};
  if (hole_clockwise) std::reverse(c[1].begin(), c[1].end());
  return c;
}
Contours pentagram() {  // self-intersecting: winding 2 in the middle, 1 in the points
  Contours c(1);
  for (int k = 0; k < 5; ++k) {
    const double a = std::numbers::pi / 2 + 2 * std::numbers::pi * (2 * k) / 5;
    c[0].push_back({5 * std::cos(a), 5 * std::sin(a), 0});
  }
  return c;
}
Contours overlapping_squares() {  // two counter-clockwise squares: winding 2 where they overlap
  return {{{0, 0, 0}, {6, 0, 0}, {6, 6, 0}, {0, 6, 0}},
          {{3, 2, 0}, {9, 2, 0}, {9, 8, 0}, {3, 8, 0}}};
}
Contours bowtie() {  // a figure eight: one lobe +1, the other -1
  return {{{0, 0, 0}, {4, 3, 0}, {4, 0, 0}, {0, 3, 0}}};
}
Contours clockwise_square_and_ccw_triangle() {
  return {{{0, 0, 0}, {0, 5, 0}, {5, 5, 0}, {5, 0, 0}}, {{1, 1, 0}, {8, 2, 0}, {2, 4, 0}}};
}

struct Case {
  const char* name;
  Contours contours;
};

std::vector<Case> cases() {
  return {{"concave_arrow", concave_arrow()},
          {"comb", comb()},
          {"hole_clockwise", square_with_hole(true)},
          {"hole_same_way", square_with_hole(false)},
          {"pentagram", pentagram()},
          {"overlapping_squares", overlapping_squares()},
          {"bowtie", bowtie()},
          {"mixed_orientation", clockwise_square_and_ccw_triangle()}};
}

const WindingRule kRules[] = {WindingRule::Odd, WindingRule::NonZero, WindingRule::Positive,
                              WindingRule::Negative, WindingRule::AbsGeqTwo};

class Tess : public ::testing::TestWithParam<std::tuple<Case, WindingRule>> {};

TEST_P(Tess, SameCoveredAreaAsGlu) {
  const auto& [c, rule] = GetParam();
  const GluResult glu = glu_tessellate(c.contours, rule);
  ASSERT_FALSE(glu.error);
  const Tessellation ours = tessellate(c.contours, {.rule = rule, .normal = {0, 0, 1}});
  // Without crossings both are exact decompositions in double precision and differ by
  // rounding only. Where edges cross, GLU places the new vertex through its combine weights,
  // which libtess computes as GLfloat (sweep.c, VertexWeights): the crossing moves by up to
  // 2^-24 of the coordinates' size per weight, and the area by at most that times the length
  // of the edges through it. Ours are exact in double (CrossingsAreExact checks the
  // pentagram's against the closed form), so the bound is GLU's rounding.
  double tol = 1e-9;
  if (!glu.combined.empty()) {
    double perimeter = 0, size = 0;
    for (const auto& contour : c.contours)
      for (std::size_t i = 0; i < contour.size(); ++i) {
        perimeter += math::distance(contour[i], contour[(i + 1) % contour.size()]);
        size = std::max(size, math::length(contour[i]));
      }
    tol = perimeter * size * 4 * std::ldexp(1.0, -24);
  }
  EXPECT_NEAR(area_of(ours_as_points(ours)), area_of(glu.triangles), tol);
}

TEST_P(Tess, EveryTriangleIsInsideAndCounterClockwise) {
  const auto& [c, rule] = GetParam();
  const Tessellation t = tessellate(c.contours, {.rule = rule, .normal = {0, 0, 1}});
  for (std::size_t i = 0; i < t.triangles.size(); i += 3) {
    const Vec3d a = t.vertices[t.triangles[i]], b = t.vertices[t.triangles[i + 1]],
                d = t.vertices[t.triangles[i + 2]];
    EXPECT_GE(signed_area(a, b, d), 0.0);
    if (signed_area(a, b, d) < 1e-12) continue;  // a sliver: its centroid is on an edge
    const Vec3d centroid = (a + b + d) / 3.0;
    EXPECT_TRUE(winding_inside(rule, winding_number(c.contours, centroid, {0, 0, 1})))
        << "triangle " << i / 3 << " centroid (" << centroid.x << ", " << centroid.y << ")";
  }
}

TEST_P(Tess, CoversExactlyThePointsTheRuleCallsInside) {
  // On a grid of sample points (offset irrationally so none lies on an edge): inside a triangle
  // of ours exactly when the winding rule says inside.
  const auto& [c, rule] = GetParam();
  const Tessellation t = tessellate(c.contours, {.rule = rule, .normal = {0, 0, 1}});
  for (double y = -6 + 0.0137 * std::numbers::sqrt2; y < 11; y += 0.23)
    for (double x = -6 + 0.0071 * std::numbers::pi; x < 11; x += 0.19) {
      const Vec3d p{x, y, 0};
      int covered = 0;
      for (std::size_t i = 0; i < t.triangles.size(); i += 3) {
        const Vec3d a = t.vertices[t.triangles[i]], b = t.vertices[t.triangles[i + 1]],
                    d = t.vertices[t.triangles[i + 2]];
        if (signed_area(a, b, p) >= 0 && signed_area(b, d, p) >= 0 && signed_area(d, a, p) >= 0 &&
            signed_area(a, b, d) > 0)
          ++covered;
      }
      const bool inside = winding_inside(rule, winding_number(c.contours, p, {0, 0, 1}));
      EXPECT_EQ(covered, inside ? 1 : 0) << "at (" << x << ", " << y << ")";
    }
}

const char* const kRuleNames[] = {"odd", "nonzero", "positive", "negative", "abs_geq_two"};

std::string case_name(const ::testing::TestParamInfo<std::tuple<Case, WindingRule>>& info) {
  return std::string(std::get<0>(info.param).name) + "_" + kRuleNames[int(std::get<1>(info.param))];
}

INSTANTIATE_TEST_SUITE_P(Glu, Tess,
                         ::testing::Combine(::testing::ValuesIn(cases()),
                                            ::testing::ValuesIn(kRules)),
                         case_name);

TEST(Tessellator, CombinedVerticesAreTheirWeightedSources) {
  const Tessellation t = tessellate(pentagram(), {.rule = WindingRule::NonZero});
  EXPECT_EQ(t.input_vertex_count, 5);
  ASSERT_FALSE(t.combined.empty());
  for (const CombinedVertex& c : t.combined) {
    Vec3d sum{};
    double w = 0;
    for (int k = 0; k < 4; ++k)
      sum += t.vertices[c.sources[std::size_t(k)]] * c.weights[std::size_t(k)],
          w += c.weights[std::size_t(k)];
    EXPECT_NEAR(w, 1.0, 1e-12);
    EXPECT_NEAR(math::distance(sum, t.vertices[c.vertex]), 0.0, 1e-12);
  }
  // GLU's combine points (the five crossings) are all among ours, up to GLU's GLfloat
  // weights (see SameCoveredAreaAsGlu): 2^-24 relative to the coordinates (radius 5), x 4.
  const GluResult glu = glu_tessellate(pentagram(), WindingRule::NonZero);
  EXPECT_EQ(glu.combined.size(), 5u);
  for (const Vec3d& g : glu.combined) {
    double best = 1e9;
    for (const Vec3d& v : t.vertices) best = std::min(best, math::distance(g, v));
    EXPECT_LT(best, 5 * 4 * std::ldexp(1.0, -24));
  }
}

TEST(Tessellator, CrossingsAreExact) {
  // The pentagram's crossings form a pentagon of radius R cos(72°) / cos(36°).
  const Tessellation t = tessellate(pentagram(), {.rule = WindingRule::NonZero});
  const double r = 5 * std::cos(2 * std::numbers::pi / 5) / std::cos(std::numbers::pi / 5);
  int crossings = 0;
  for (const CombinedVertex& c : t.combined)
    if (c.weights[2] != 0) {
      ++crossings;
      EXPECT_NEAR(math::length(t.vertices[c.vertex]), r, 1e-14);
    }
  EXPECT_EQ(crossings, 5);
}

TEST(Tessellator, ComputedNormalMakesTheOuterContourPositive) {
  // A clockwise square in the plane x = 2: the computed normal is -x, and with it the square
  // winds +1, so the positive rule keeps it.
  const Contours c = {{{2, 0, 0}, {2, 0, 1}, {2, 1, 1}, {2, 1, 0}}};
  const Tessellation t = tessellate(c, {.rule = WindingRule::Positive});
  EXPECT_NEAR(std::abs(t.normal.x), 1.0, 1e-12);
  EXPECT_EQ(t.triangles.size(), 6u);
  for (const Vec3d& v : t.vertices) EXPECT_EQ(v.x, 2.0);
}

TEST(Tessellator, GluStyleObjectInterface) {
  Tessellator tess;
  tess.set_winding_rule(WindingRule::Odd);
  tess.begin_polygon();
  for (const auto& contour : square_with_hole(false)) {
    tess.begin_contour();
    for (const Vec3d& p : contour) tess.vertex(p);
    tess.end_contour();
  }
  const Tessellation t = tess.end_polygon();
  EXPECT_NEAR(area_of(ours_as_points(t)), 100.0 - 14.75, 1e-9);  // hole: shoelace area 14.75
  Tessellator bad;
  EXPECT_THROW(bad.vertex({0, 0, 0}), Error);
}

TEST(Tessellator, DegenerateAndBadInput) {
  EXPECT_TRUE(tessellate(Contours{}).triangles.empty());
  EXPECT_TRUE(tessellate(Contours{{{0, 0, 0}, {1, 1, 0}}}).triangles.empty());
  EXPECT_TRUE(tessellate(Contours{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}}).triangles.empty());
  EXPECT_THROW(tessellate(Contours{{{0, std::nan(""), 0}, {1, 0, 0}, {0, 1, 0}}}), Error);
  EXPECT_THROW(tessellate(Contours{std::vector<Vec3d>(20000, Vec3d{})}), Error);
}

}  // namespace
}  // namespace vc::glu
