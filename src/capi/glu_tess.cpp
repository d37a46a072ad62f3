// GLU's polygon tessellator as a C object (GLU 1.3 spec, chapter 5) on vc::glu::tessellate: the
// contours a program gives (gluTessBeginPolygon ... gluTessEndPolygon, or GLU 1.0's
// gluBeginPolygon / gluNextContour / gluEndPolygon), the winding rule, boundary-only mode and
// normal as properties, and the result reported through the program's callbacks as GLU reports
// it: GLU_TESS_COMBINE(_DATA) for every vertex the tessellation makes (before any output),
// then GL_TRIANGLES between GLU_TESS_BEGIN and GLU_TESS_END — with GLU_TESS_EDGE_FLAG(_DATA)
// before a vertex whenever the boundary flag of the edge it starts changes, when that callback
// is set — or, in boundary-only mode, one GL_LINE_LOOP per boundary contour, inside to the
// left. Errors go to GLU_TESS_ERROR(_DATA) with GLU's recovery (a missing begin or end is
// supplied); nothing throws across the C boundary.
//
// vc::glu::tessellate decomposes into trapezoids and so cuts contour edges at new points; the
// points a program did not ask for are removed again here (the triangles around one are
// replaced by an ear-clipped triangulation of their outline), so that a polygon without
// crossings needs no combine callback, as with GLU. Where one cannot be removed (an outline
// that is not a simple polygon), it is combined like a crossing.
#include <GL/glu.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <new>
#include <set>
#include <tuple>
#include <vector>

#include "vc/glu/tessellator.hpp"

namespace {

using vc::math::Vec3d;

enum class TessState { Dormant, InPolygon, InContour };

// The largest coordinate taken; beyond it GLU_TESS_COORD_TOO_LARGE, and the coordinate clamped.
// GLU's GLU_TESS_MAX_COORD is 1e150; here 1e100, so that the plane's normal (a sum of products
// of three coordinates) and the projections stay finite.
constexpr double kMaxCoord = 1e100;

struct InputVertex {
  Vec3d position;
  void* data;
};

}  // namespace

class GLUtesselator {
 public:
  TessState state = TessState::Dormant;
  GLenum winding_rule = GLU_TESS_WINDING_ODD;
  bool boundary_only = false;
  double tolerance = 0.0;
  Vec3d normal{0.0};
  void* polygon_data = nullptr;
  std::vector<std::vector<InputVertex>> contours;

  void(GLAPIENTRYP begin)(GLenum) = nullptr;
  void(GLAPIENTRYP begin_data)(GLenum, void*) = nullptr;
  void(GLAPIENTRYP edge_flag)(GLboolean) = nullptr;
  void(GLAPIENTRYP edge_flag_data)(GLboolean, void*) = nullptr;
  void(GLAPIENTRYP vertex)(void*) = nullptr;
  void(GLAPIENTRYP vertex_data)(void*, void*) = nullptr;
  void(GLAPIENTRYP end)(void) = nullptr;
  void(GLAPIENTRYP end_data)(void*) = nullptr;
  void(GLAPIENTRYP error)(GLenum) = nullptr;
  void(GLAPIENTRYP error_data)(GLenum, void*) = nullptr;
  void(GLAPIENTRYP combine)(GLdouble[3], void* [4], GLfloat[4], void**) = nullptr;
  void(GLAPIENTRYP combine_data)(GLdouble[3], void* [4], GLfloat[4], void**, void*) = nullptr;

  // The _DATA form, when set, is called instead of the plain one (GLU 1.3 §5.3).
  void call_error(GLenum e) {
    if (error_data)
      error_data(e, polygon_data);
    else if (error)
      error(e);
  }
  void call_begin(GLenum mode) {
    if (begin_data)
      begin_data(mode, polygon_data);
    else if (begin)
      begin(mode);
  }
  void call_vertex(void* d) {
    if (vertex_data)
      vertex_data(d, polygon_data);
    else if (vertex)
      vertex(d);
  }
  void call_end() {
    if (end_data)
      end_data(polygon_data);
    else if (end)
      end();
  }
  bool has_edge_flag() const { return edge_flag || edge_flag_data; }
  void call_edge_flag(bool on) {
    if (edge_flag_data)
      edge_flag_data(GLboolean(on), polygon_data);
    else if (edge_flag)
      edge_flag(GLboolean(on));
  }
  bool has_combine() const { return combine || combine_data; }
  void* call_combine(GLdouble coords[3], void* data[4], GLfloat weight[4]) {
    void* out = nullptr;
    if (combine_data)
      combine_data(coords, data, weight, &out, polygon_data);
    else if (combine)
      combine(coords, data, weight, &out);
    return out;
  }
};

namespace {

// The triangles of a tessellation, editable: cut points are removed by re-triangulating the
// outline of the triangles around them.
struct Mesh {
  std::vector<std::array<std::uint32_t, 3>> tris;
  std::vector<bool> alive;
  std::vector<std::vector<std::size_t>> around;  // vertex -> triangles using it
  std::vector<double> u, v;                      // vertices projected on the plane

  void add(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    tris.push_back({a, b, c});
    alive.push_back(true);
    for (std::uint32_t x : {a, b, c}) around[x].push_back(tris.size() - 1);
  }
  double cross(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return (u[b] - u[a]) * (v[c] - v[a]) - (v[b] - v[a]) * (u[c] - u[a]);
  }
};

// Ear clipping of the counter-clockwise simple polygon `poly` (vertex ids); false, and nothing
// added, when it finds no ear (a polygon that is not simple).
bool ear_clip(Mesh& m, std::vector<std::uint32_t> poly) {
  std::vector<std::array<std::uint32_t, 3>> out;
  while (poly.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < poly.size() && !clipped; ++i) {
      const std::uint32_t a = poly[(i + poly.size() - 1) % poly.size()], b = poly[i],
                          c = poly[(i + 1) % poly.size()];
      if (m.cross(a, b, c) <= 0) continue;
      bool empty = true;
      for (std::uint32_t p : poly) {
        if (p == a || p == b || p == c) continue;
        if (m.cross(a, b, p) >= 0 && m.cross(b, c, p) >= 0 && m.cross(c, a, p) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      poly.erase(poly.begin() + std::ptrdiff_t(i));
      clipped = true;
    }
    if (!clipped) return false;
  }
  if (poly.size() == 3) {
    if (m.cross(poly[0], poly[1], poly[2]) <= 0) return false;
    out.push_back({poly[0], poly[1], poly[2]});
  }
  for (const auto& t : out) m.add(t[0], t[1], t[2]);
  return true;
}

// Removes vertex c (a cut point on a straight contour edge) from the triangulation; false when
// its outline cannot be made one simple polygon.
//
// The outline of the triangles around c is one loop (c inside them), or chains: around a cut
// point the triangles leave one gap of half a turn (the outside, or the far side of the contour
// edge c lies on, where a triangle's side passes c), and gaps of no angle where two triangles'
// sides lie on one ray from c (the T-junctions a trapezoidal decomposition leaves). The chains
// are joined across the gaps of no angle, in order around c, and the half-turn gap closes the
// polygon along the contour edge, so the triangles that replace c's cover what they covered.
bool remove_vertex(Mesh& m, std::uint32_t c) {
  // The link: for each triangle (c, p, q), counter-clockwise, the edge p -> q.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> link;
  std::vector<std::size_t> used;
  for (std::size_t t : m.around[c]) {
    if (!m.alive[t]) continue;
    const auto& tri = m.tris[t];
    const int k = tri[0] == c ? 0 : tri[1] == c ? 1 : 2;
    link.emplace_back(tri[std::size_t(k + 1) % 3], tri[std::size_t(k + 2) % 3]);
    used.push_back(t);
  }
  if (link.empty()) return true;
  const std::size_t none = link.size();
  auto successor = [&](std::uint32_t v, const std::vector<bool>& taken) {
    std::size_t next = none;
    for (std::size_t i = 0; i < link.size(); ++i)
      if (!taken[i] && link[i].first == v) {
        if (next != none) return none + 1;  // two ways on: not simple
        next = i;
      }
    return next;
  };
  // The chains (each a vertex sequence), or one loop.
  std::vector<std::vector<std::uint32_t>> chains;
  std::vector<bool> taken(link.size(), false);
  bool loop = false;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < link.size(); ++i) {
      if (taken[i]) continue;
      bool has_pred = false;
      for (std::size_t j = 0; j < link.size(); ++j)
        has_pred = has_pred || (!taken[j] && link[j].second == link[i].first);
      if (pass == 0 && has_pred) continue;  // chains first, from their starts
      if (pass == 1) {
        if (!chains.empty() || loop) return false;  // a loop beside chains: not simple
        loop = true;
      }
      std::vector<std::uint32_t> chain{link[i].first};
      taken[i] = true;
      std::uint32_t at = link[i].second;
      for (;;) {
        const std::size_t next = successor(at, taken);
        if (next == none + 1) return false;
        if (next == none) break;
        chain.push_back(at);
        taken[next] = true;
        at = link[next].second;
      }
      if (!(pass == 1 && at == chain.front())) chain.push_back(at);
      if (pass == 1 && at != chain.front()) return false;
      chains.push_back(std::move(chain));
    }
  std::vector<std::uint32_t> poly;
  if (loop) {
    poly = chains.front();
  } else {
    // Chains in order around c by the angle of their first vertex, then joined.
    auto angle = [&](std::uint32_t p) { return std::atan2(m.v[p] - m.v[c], m.u[p] - m.u[c]); };
    std::sort(chains.begin(), chains.end(),
              [&](const auto& x, const auto& y) { return angle(x.front()) < angle(y.front()); });
    auto same_ray = [&](std::uint32_t p, std::uint32_t q) {
      const double pu = m.u[p] - m.u[c], pv = m.v[p] - m.v[c];
      const double qu = m.u[q] - m.u[c], qv = m.v[q] - m.v[c];
      const double cr = pu * qv - pv * qu, dt = pu * qu + pv * qv;
      return dt > 0 && std::abs(cr) <= 1e-9 * dt;
    };
    const std::size_t n = chains.size();
    std::size_t open = n;  // the chain after the half-turn gap
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t end = chains[i].back(), start = chains[(i + 1) % n].front();
      if (n > 1 && same_ray(end, start)) continue;
      if (open != n) return false;  // two gaps that are not T-junctions
      // The gap must be half a turn: end, c, start on one line, c between.
      const double eu = m.u[end] - m.u[c], ev = m.v[end] - m.v[c];
      const double su = m.u[start] - m.u[c], sv = m.v[start] - m.v[c];
      const double cr = eu * sv - ev * su, dt = eu * su + ev * sv;
      if (!(dt < 0 && std::abs(cr) <= -1e-9 * dt)) return false;
      open = (i + 1) % n;
    }
    if (open == n) return false;
    for (std::size_t k = 0; k < n; ++k) {
      const auto& ch = chains[(open + k) % n];
      poly.insert(poly.end(), ch.begin(), ch.end());
    }
  }
  for (std::size_t i = 0; i < poly.size(); ++i)
    for (std::size_t j = i + 1; j < poly.size(); ++j)
      if (poly[i] == poly[j]) return false;
  for (std::size_t t : used) m.alive[t] = false;
  if (ear_clip(m, poly)) return true;
  for (std::size_t t : used) m.alive[t] = true;
  return false;
}

// Splits every triangle that has a vertex of another inside one of its sides (a T-junction
// the decomposition leaves) at that vertex, until none has.
void split_t_junctions(Mesh& m) {
  std::vector<std::uint32_t> used;
  {
    std::vector<bool> seen(m.around.size(), false);
    for (std::size_t i = 0; i < m.tris.size(); ++i)
      if (m.alive[i])
        for (std::uint32_t x : m.tris[i])
          if (!seen[x]) seen[x] = true, used.push_back(x);
  }
  std::sort(used.begin(), used.end(), [&](std::uint32_t x, std::uint32_t y) {
    return m.u[x] != m.u[y] ? m.u[x] < m.u[y] : x < y;
  });
  // A vertex strictly inside segment a-b (collinear within rounding), or none.
  auto inside_side = [&](std::uint32_t a, std::uint32_t b) -> std::int64_t {
    const double lo = std::min(m.u[a], m.u[b]), hi = std::max(m.u[a], m.u[b]);
    const double du = m.u[b] - m.u[a], dv = m.v[b] - m.v[a], len2 = du * du + dv * dv;
    if (len2 == 0.0) return -1;
    const double tol = 1e-9 * (std::abs(du) + std::abs(dv) + 1e-300);
    auto it = std::lower_bound(used.begin(), used.end(), lo - tol,
                               [&](std::uint32_t x, double u) { return m.u[x] < u; });
    for (; it != used.end() && m.u[*it] <= hi + tol; ++it) {
      const std::uint32_t p = *it;
      if (p == a || p == b) continue;
      const double pu = m.u[p] - m.u[a], pv = m.v[p] - m.v[a];
      const double cr = du * pv - dv * pu, dt = du * pu + dv * pv;
      if (std::abs(cr) > 1e-9 * len2 || dt <= 1e-12 * len2 || dt >= (1 - 1e-12) * len2) continue;
      return std::int64_t(p);
    }
    return -1;
  };
  for (std::size_t i = 0; i < m.tris.size(); ++i) {  // m.tris grows: new halves are checked too
    if (!m.alive[i]) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::array<std::uint32_t, 3> tri = m.tris[i];
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
      const std::int64_t p = inside_side(a, b);
      if (p < 0) continue;
      m.alive[i] = false;
      m.add(a, std::uint32_t(p), c);
      m.add(std::uint32_t(p), b, c);
      break;
    }
  }
}

vc::glu::WindingRule rule_of(GLenum r) {
  switch (r) {
    case GLU_TESS_WINDING_NONZERO:
      return vc::glu::WindingRule::NonZero;
    case GLU_TESS_WINDING_POSITIVE:
      return vc::glu::WindingRule::Positive;
    case GLU_TESS_WINDING_NEGATIVE:
      return vc::glu::WindingRule::Negative;
    case GLU_TESS_WINDING_ABS_GEQ_TWO:
      return vc::glu::WindingRule::AbsGeqTwo;
    default:
      return vc::glu::WindingRule::Odd;
  }
}

// Tessellates the polygon given and reports it through the callbacks.
void render(GLUtesselator& t) {
  std::vector<std::vector<Vec3d>> contours;
  std::vector<void*> data;
  for (const auto& c : t.contours) {
    contours.emplace_back();
    for (const InputVertex& v : c) contours.back().push_back(v.position), data.push_back(v.data);
  }
  vc::glu::TessellateOptions opt;
  opt.rule = rule_of(t.winding_rule);
  opt.normal = t.normal;
  const vc::glu::Tessellation tess = vc::glu::tessellate(contours, opt);

  // The plane's axes, as the tessellator projects.
  const Vec3d n = tess.normal;
  const Vec3d a = std::abs(n.x) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
  const Vec3d ax = vc::math::normalize(vc::math::cross(a, n)), ay = vc::math::cross(n, ax);
  Mesh m;
  m.around.resize(tess.vertices.size());
  for (const Vec3d& p : tess.vertices)
    m.u.push_back(vc::math::dot(p, ax)), m.v.push_back(vc::math::dot(p, ay));
  // Cut points within rounding of each other or of their edge's end (from event heights a few
  // ulps apart) are one point: triangles use the first, and those left with a repeated vertex
  // go.
  std::vector<std::uint32_t> alias(tess.vertices.size());
  for (std::uint32_t i = 0; i < alias.size(); ++i) alias[i] = i;
  auto is_cut = [](const vc::glu::CombinedVertex& cv) {
    return cv.weights[2] == 0.0 && cv.weights[3] == 0.0;
  };
  {
    // (edge's ends, t, vertex) of every cut, sorted along each edge.
    std::vector<std::tuple<std::uint32_t, std::uint32_t, double, std::uint32_t>> cuts;
    for (const vc::glu::CombinedVertex& cv : tess.combined)
      if (is_cut(cv)) cuts.emplace_back(cv.sources[0], cv.sources[1], cv.weights[1], cv.vertex);
    std::sort(cuts.begin(), cuts.end());
    constexpr double kSame = 1e-9;
    for (std::size_t i = 0; i < cuts.size(); ++i) {
      const auto& [lo, hi, t, v] = cuts[i];
      if (t <= kSame)
        alias[v] = lo;
      else if (t >= 1 - kSame)
        alias[v] = hi;
      else if (i > 0 && std::get<0>(cuts[i - 1]) == lo && std::get<1>(cuts[i - 1]) == hi &&
               t - std::get<2>(cuts[i - 1]) <= kSame)
        alias[v] = alias[std::get<3>(cuts[i - 1])];
    }
  }
  for (std::size_t i = 0; i + 2 < tess.triangles.size(); i += 3) {
    const std::uint32_t a = alias[tess.triangles[i]], b = alias[tess.triangles[i + 1]],
                        c = alias[tess.triangles[i + 2]];
    if (a != b && b != c && a != c) m.add(a, b, c);
  }

  // The made vertices: cut points (two sources) removed where possible, the rest combined.
  data.resize(tess.vertices.size(), nullptr);
  std::vector<bool> needed(tess.vertices.size(), false);
  for (const vc::glu::CombinedVertex& cv : tess.combined) {
    if (alias[cv.vertex] != cv.vertex) continue;
    if (is_cut(cv) && remove_vertex(m, cv.vertex)) continue;
    needed[cv.vertex] = true;
  }
  bool missing_combine = false;
  for (const vc::glu::CombinedVertex& cv : tess.combined) {
    if (!needed[cv.vertex]) continue;
    bool used = false;
    for (std::size_t tr : m.around[cv.vertex]) used = used || m.alive[tr];
    if (!used) continue;
    if (!t.has_combine()) {
      missing_combine = true;
      continue;
    }
    GLdouble coords[3] = {tess.vertices[cv.vertex].x, tess.vertices[cv.vertex].y,
                          tess.vertices[cv.vertex].z};
    void* src[4];
    GLfloat w[4];
    for (int k = 0; k < 4; ++k) {
      w[k] = GLfloat(cv.weights[std::size_t(k)]);
      src[k] = w[k] != 0.0f ? data[cv.sources[std::size_t(k)]] : nullptr;
    }
    data[cv.vertex] = t.call_combine(coords, src, w);
  }
  if (missing_combine) t.call_error(GLU_TESS_NEED_COMBINE_CALLBACK);

  // With edge flags or boundary-only output, the triangles are made conforming first (a
  // triangle with a vertex inside one of its sides is split there), so that an edge is on the
  // boundary exactly when no triangle has it the other way round.
  const bool need_boundary = t.boundary_only || t.has_edge_flag();
  if (need_boundary) split_t_junctions(m);
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  if (need_boundary)
    for (std::size_t i = 0; i < m.tris.size(); ++i)
      if (m.alive[i])
        for (std::size_t k = 0; k < 3; ++k) edges.emplace(m.tris[i][k], m.tris[i][(k + 1) % 3]);
  auto on_boundary = [&](std::uint32_t ia, std::uint32_t ib) { return edges.count({ib, ia}) == 0; };
  auto drawable = [&](const std::array<std::uint32_t, 3>& tri) {
    for (std::uint32_t x : tri)
      if (x >= tess.input_vertex_count && !data[x] && needed[x]) return false;
    return true;
  };

  if (t.boundary_only) {
    // Boundary edges chained into loops (each edge leaves its start vertex once).
    std::vector<std::vector<std::uint32_t>> next(tess.vertices.size());
    std::size_t count = 0;
    for (std::size_t i = 0; i < m.tris.size(); ++i) {
      if (!m.alive[i] || !drawable(m.tris[i])) continue;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t ia = m.tris[i][std::size_t(k)], ib = m.tris[i][std::size_t(k + 1) % 3];
        if (on_boundary(ia, ib)) next[ia].push_back(ib), ++count;
      }
    }
    for (std::uint32_t s = 0; s < next.size() && count > 0; ++s)
      while (!next[s].empty()) {
        t.call_begin(GL_LINE_LOOP);
        std::uint32_t at = s;
        do {
          t.call_vertex(data[at]);
          const std::uint32_t to = next[at].back();
          next[at].pop_back();
          --count;
          at = to;
        } while (at != s && !next[at].empty());
        t.call_end();
      }
    return;
  }

  bool begun = false;
  int edge_state = -1;
  for (std::size_t i = 0; i < m.tris.size(); ++i) {
    if (!m.alive[i] || !drawable(m.tris[i])) continue;
    if (!begun) t.call_begin(GL_TRIANGLES), begun = true;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t ia = m.tris[i][std::size_t(k)];
      if (t.has_edge_flag()) {
        const int flag = on_boundary(ia, m.tris[i][std::size_t(k + 1) % 3]) ? 1 : 0;
        if (flag != edge_state) t.call_edge_flag(flag != 0), edge_state = flag;
      }
      t.call_vertex(data[ia]);
    }
  }
  if (begun) t.call_end();
}

// GLU's state machine: a call made in the wrong state reports what is missing and supplies it.
void require(GLUtesselator* t, TessState want);

void begin_polygon(GLUtesselator* t, void* data) {
  require(t, TessState::Dormant);
  t->state = TessState::InPolygon;
  t->polygon_data = data;
  t->contours.clear();
}

void begin_contour(GLUtesselator* t) {
  require(t, TessState::InPolygon);
  t->state = TessState::InContour;
  try {
    t->contours.emplace_back();
  } catch (const std::bad_alloc&) {
    t->call_error(GLU_OUT_OF_MEMORY);
  }
}

void end_contour(GLUtesselator* t) {
  require(t, TessState::InContour);
  t->state = TessState::InPolygon;
}

void end_polygon(GLUtesselator* t) {
  require(t, TessState::InPolygon);
  t->state = TessState::Dormant;
  try {
    render(*t);
  } catch (const std::bad_alloc&) {
    t->call_error(GLU_OUT_OF_MEMORY);
  } catch (const vc::Error&) {
    // More vertices than vc::glu::tessellate takes (16384): GLU's error for a polygon too big.
    t->call_error(GLU_OUT_OF_MEMORY);
  }
  t->contours.clear();
}

void require(GLUtesselator* t, TessState want) {
  while (t->state != want) {
    if (t->state < want) {
      if (t->state == TessState::Dormant) {
        t->call_error(GLU_TESS_MISSING_BEGIN_POLYGON);
        begin_polygon(t, nullptr);
      } else {
        t->call_error(GLU_TESS_MISSING_BEGIN_CONTOUR);
        begin_contour(t);
      }
    } else {
      if (t->state == TessState::InContour) {
        t->call_error(GLU_TESS_MISSING_END_CONTOUR);
        end_contour(t);
      } else {
        // A polygon left open: dropped, as GLU does.
        t->call_error(GLU_TESS_MISSING_END_POLYGON);
        t->state = TessState::Dormant;
        t->contours.clear();
      }
    }
  }
}

}  // namespace

extern "C" {

GLUtesselator* GLAPIENTRY gluNewTess(void) {
  return new (std::nothrow) GLUtesselator;
}

void GLAPIENTRY gluDeleteTess(GLUtesselator* t) {
  if (!t) return;
  if (t->state != TessState::Dormant) {
    t->state = TessState::Dormant;  // deleting an open polygon draws nothing
    t->contours.clear();
  }
  delete t;
}

void GLAPIENTRY gluTessCallback(GLUtesselator* t, GLenum which, _GLUfuncptr fn) {
  if (!t) return;
  switch (which) {
    case GLU_TESS_BEGIN:
      t->begin = reinterpret_cast<decltype(t->begin)>(fn);
      return;
    case GLU_TESS_BEGIN_DATA:
      t->begin_data = reinterpret_cast<decltype(t->begin_data)>(fn);
      return;
    case GLU_TESS_EDGE_FLAG:
      t->edge_flag = reinterpret_cast<decltype(t->edge_flag)>(fn);
      return;
    case GLU_TESS_EDGE_FLAG_DATA:
      t->edge_flag_data = reinterpret_cast<decltype(t->edge_flag_data)>(fn);
      return;
    case GLU_TESS_VERTEX:
      t->vertex = reinterpret_cast<decltype(t->vertex)>(fn);
      return;
    case GLU_TESS_VERTEX_DATA:
      t->vertex_data = reinterpret_cast<decltype(t->vertex_data)>(fn);
      return;
    case GLU_TESS_END:
      t->end = reinterpret_cast<decltype(t->end)>(fn);
      return;
    case GLU_TESS_END_DATA:
      t->end_data = reinterpret_cast<decltype(t->end_data)>(fn);
      return;
    case GLU_TESS_ERROR:
      t->error = reinterpret_cast<decltype(t->error)>(fn);
      return;
    case GLU_TESS_ERROR_DATA:
      t->error_data = reinterpret_cast<decltype(t->error_data)>(fn);
      return;
    case GLU_TESS_COMBINE:
      t->combine = reinterpret_cast<decltype(t->combine)>(fn);
      return;
    case GLU_TESS_COMBINE_DATA:
      t->combine_data = reinterpret_cast<decltype(t->combine_data)>(fn);
      return;
    default:
      t->call_error(GLU_INVALID_ENUM);
  }
}

void GLAPIENTRY gluTessProperty(GLUtesselator* t, GLenum which, GLdouble value) {
  if (!t) return;
  switch (which) {
    case GLU_TESS_WINDING_RULE: {
      // Not an integer: GLU_INVALID_VALUE; an integer that names no rule is ignored, as by
      // SGI's and Mesa's libGLU.
      if (!(value >= 0.0 && value < 4294967296.0) || double(GLenum(value)) != value)
        return t->call_error(GLU_INVALID_VALUE);
      const auto rule = GLenum(value);
      if (rule >= GLU_TESS_WINDING_ODD && rule <= GLU_TESS_WINDING_ABS_GEQ_TWO)
        t->winding_rule = rule;
      return;
    }
    case GLU_TESS_BOUNDARY_ONLY:
      t->boundary_only = value != 0.0;
      return;
    case GLU_TESS_TOLERANCE:
      // Coincident vertices are not merged: the tolerance is kept and reported (GLU lets an
      // implementation ignore it).
      if (!(value >= 0.0 && value <= 1.0)) return t->call_error(GLU_INVALID_VALUE);
      t->tolerance = value;
      return;
    default:
      t->call_error(GLU_INVALID_ENUM);
  }
}

void GLAPIENTRY gluGetTessProperty(GLUtesselator* t, GLenum which, GLdouble* value) {
  if (!t || !value) return;
  switch (which) {
    case GLU_TESS_WINDING_RULE:
      *value = t->winding_rule;
      return;
    case GLU_TESS_BOUNDARY_ONLY:
      *value = t->boundary_only ? GL_TRUE : GL_FALSE;
      return;
    case GLU_TESS_TOLERANCE:
      *value = t->tolerance;
      return;
    default:
      *value = 0.0;
      t->call_error(GLU_INVALID_ENUM);
  }
}

void GLAPIENTRY gluTessNormal(GLUtesselator* t, GLdouble x, GLdouble y, GLdouble z) {
  if (!t) return;
  if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) t->normal = Vec3d(x, y, z);
}

void GLAPIENTRY gluTessBeginPolygon(GLUtesselator* t, GLvoid* data) {
  if (t) begin_polygon(t, data);
}

void GLAPIENTRY gluTessBeginContour(GLUtesselator* t) {
  if (t) begin_contour(t);
}

void GLAPIENTRY gluTessVertex(GLUtesselator* t, GLdouble* location, GLvoid* data) {
  if (!t || !location) return;
  require(t, TessState::InContour);
  double p[3];
  bool too_large = false;
  for (int k = 0; k < 3; ++k) {
    p[k] = location[k];
    if (std::isnan(p[k])) p[k] = 0.0, too_large = true;
    if (p[k] < -kMaxCoord) p[k] = -kMaxCoord, too_large = true;
    if (p[k] > kMaxCoord) p[k] = kMaxCoord, too_large = true;
  }
  if (too_large) t->call_error(GLU_TESS_COORD_TOO_LARGE);
  try {
    if (t->contours.empty()) t->contours.emplace_back();
    t->contours.back().push_back({Vec3d(p[0], p[1], p[2]), data});
  } catch (const std::bad_alloc&) {
    t->call_error(GLU_OUT_OF_MEMORY);
  }
}

void GLAPIENTRY gluTessEndContour(GLUtesselator* t) {
  if (t) end_contour(t);
}

void GLAPIENTRY gluTessEndPolygon(GLUtesselator* t) {
  if (t) end_polygon(t);
}

void GLAPIENTRY gluBeginPolygon(GLUtesselator* t) {
  if (!t) return;
  begin_polygon(t, nullptr);
  begin_contour(t);
}

// GLU 1.0's contour types (GLU_EXTERIOR, GLU_INTERIOR, GLU_CW, GLU_CCW, GLU_UNKNOWN) are hints
// that GLU 1.3 ignores: the winding rule decides.
void GLAPIENTRY gluNextContour(GLUtesselator* t, GLenum) {
  if (!t) return;
  end_contour(t);
  begin_contour(t);
}

void GLAPIENTRY gluEndPolygon(GLUtesselator* t) {
  if (!t) return;
  end_contour(t);
  end_polygon(t);
}

}  // extern "C"
