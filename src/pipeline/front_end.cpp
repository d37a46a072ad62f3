#include "vc/pipeline/detail/front_end.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "vc/core/parallel.hpp"
#include "vc/pipeline/binning.hpp"
#include "vc/pipeline/clip.hpp"
#include "vc/pipeline/cull.hpp"
#include "vc/pipeline/point_raster.hpp"
#include "vc/pipeline/triangle_setup.hpp"
#include "vc/pipeline/viewport.hpp"

namespace vc::pipeline::detail {
namespace {

PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

bool finite_position(const float* v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3]);
}

// The window-space rectangle primitives may touch: framebuffer ∩ scissor.
PixelRect frame_clip(const DrawState& s, Index w, Index h) {
  PixelRect fb{0, 0, int(w) - 1, int(h) - 1};
  if (s.scissor) {
    const Rect& r = *s.scissor;
    fb = intersect(fb, {int(std::clamp<Index>(r.x, -1, w)), int(std::clamp<Index>(r.y, -1, h)),
                        int(std::clamp<Index>(r.x + r.width - 1, -1, w)),
                        int(std::clamp<Index>(r.y + r.height - 1, -1, h))});
  }
  return fb;
}

// The window position of a vertex inside the clip volume, and its snapped copy.
void snap(const float* v, const Viewport& vp, ProjectedVertex& p) {
  p.w = to_window(v, vp);
  p.X = to_fixed(p.w.x);
  p.Y = to_fixed(p.w.y);
}

ProjectedVertex project(const float* v, const ClipPlanes& planes, const Viewport& vp) {
  ProjectedVertex p{};
  if (!finite_position(v)) {
    p.code = kNonFinite;
    return p;
  }
  p.code = outcode(planes, v);
  if (p.code == 0) snap(v, vp, p);
  return p;
}

// The front end of one chunk of primitives: writes into its own FrameChunk, reads only shared
// immutable data, so chunks run in parallel.
class FrontEnd {
 public:
  FrontEnd(const DrawState& s, const VertexBuffer& vb, std::uint64_t flat, const Frame& frame,
           FrameChunk& f)
      : s_(s), vb_(vb), flat_(flat), frame_(frame), f_(f), n_(vb.varyings), stride_(vb.stride) {
    planes_ = make_clip_planes(s);
    const PixelRect fb = frame.clip;
    // Pixels whose centres lie inside the viewport: primitives are clipped to the view volume,
    // so nothing of a triangle or line is drawn outside it (the guard band is only a bound).
    const Viewport& v = s.viewport;
    PixelRect vp{int(std::ceil(v.x - 0.5f)), int(std::ceil(v.y - 0.5f)),
                 int(std::ceil(v.x + v.width - 0.5f)) - 1,
                 int(std::ceil(v.y + v.height - 0.5f)) - 1};
    view_clip_ = intersect(fb, vp);
    init_chunk_bins(frame, f_);
    poly_.resize(std::size_t(kMaxClipVertices * stride_) * 3);
  }

  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t prov,
                std::uint8_t edges) {
    const ProjectedVertex* p[3] = {&frame_.projected[a], &frame_.projected[b],
                                   &frame_.projected[c]};
    const unsigned c0 = p[0]->code, c1 = p[1]->code, c2 = p[2]->code;
    if ((c0 | c1 | c2) & kNonFinite) return;
    if (c0 & c1 & c2) return;  // all outside one plane
    const float* v[3] = {vb_.at(a), vb_.at(b), vb_.at(c)};
    const float* pv = vb_.at(prov);
    if ((c0 | c1 | c2) == 0) {
      emit_triangle(v, p, pv, edges);
      return;
    }
    float* in = poly_.data();
    float* out = in + kMaxClipVertices * stride_;
    float* scratch = out + kMaxClipVertices * stride_;
    for (int i = 0; i < 3; ++i)
      std::memcpy(in + i * stride_, v[i], sizeof(float) * std::size_t(stride_));
    const int m = clip_polygon(planes_, c0 | c1 | c2, in, 3, stride_, out, scratch);
    ProjectedVertex pc[kMaxClipVertices];
    for (int i = 0; i < m; ++i) snap(out + i * stride_, s_.viewport, pc[i]);
    for (int i = 1; i + 1 < m; ++i) {
      const float* t[3] = {out, out + i * stride_, out + (i + 1) * stride_};
      const ProjectedVertex* tp[3] = {&pc[0], &pc[i], &pc[i + 1]};
      std::uint8_t e = 2;
      if (i == 1) e |= 1;
      if (i + 2 == m) e |= 4;
      emit_triangle(t, tp, pv, e);
    }
  }

  // starts: the segment begins a primitive (a strip's or loop's first, every one of
  // GL_LINES), which resets the stipple counter.
  void line(std::uint32_t a, std::uint32_t b, bool starts) {
    if (starts) stipple_counter_ = 0.f;
    const float* pa = vb_.at(a);
    const float* pb = vb_.at(b);
    clip_and_emit_line(pa, pb, pb);
  }

  void point(std::uint32_t a) { emit_point(vb_.at(a)); }

 private:
  // Varying i of vertex v, or of the provoking vertex when i is flat.
  float varying(const float* v, const float* pv, int i) const {
    return (i < 64 && (flat_ >> i) & 1) ? pv[4 + i] : v[4 + i];
  }

  // v: the clip-space vertices (for their varyings), p: the same projected.
  void emit_triangle(const float* const v[3], const ProjectedVertex* const p[3], const float* pv,
                     std::uint8_t edges) {
    const WindowVertex w[3] = {p[0]->w, p[1]->w, p[2]->w};
    const std::int64_t X[3] = {p[0]->X, p[1]->X, p[2]->X};
    const std::int64_t Y[3] = {p[0]->Y, p[1]->Y, p[2]->Y};
    const std::int64_t area2 = fixed_area2(X, Y);
    if (area2 == 0) return;  // degenerate after snapping: covers no sample
    const bool front = is_front_facing(area2, s_.front_face);
    if (is_culled(front, s_.cull)) return;
    if (s_.polygon_mode == PolygonMode::Line) {
      stipple_counter_ = 0.f;
      for (int e = 0; e < 3; ++e)
        if (edges & (1 << e)) emit_window_line(w[e], w[(e + 1) % 3], v[e], v[(e + 1) % 3], pv);
      return;
    }
    if (s_.polygon_mode == PolygonMode::Point) {
      for (int i = 0; i < 3; ++i) emit_point(v[i]);
      return;
    }
    int order[3] = {0, 1, 2};
    if (area2 < 0) std::swap(order[1], order[2]);
    const WindowVertex ww[3] = {w[order[0]], w[order[1]], w[order[2]]};
    const std::int64_t XX[3] = {X[order[0]], X[order[1]], X[order[2]]};
    const std::int64_t YY[3] = {Y[order[0]], Y[order[1]], Y[order[2]]};
    const float offset =
        s_.polygon_offset ? polygon_offset(ww, s_.offset_factor, s_.offset_units) : 0.f;
    TriangleSetup t;
    if (!setup_triangle(ww, XX, YY, offset, view_clip_, t)) return;
    t.front = front;
    t.varyings = std::uint32_t(f_.varyings.size());
    const float* v0 = v[order[0]];
    const float* v1 = v[order[1]];
    const float* v2 = v[order[2]];
    f_.varyings.resize(f_.varyings.size() + std::size_t(3 * n_));
    float* out = f_.varyings.data() + t.varyings;
    if (flat_ == 0) {
      for (int i = 0; i < n_; ++i) {
        out[i] = v0[4 + i];
        out[n_ + i] = v1[4 + i] - v0[4 + i];
        out[2 * n_ + i] = v2[4 + i] - v0[4 + i];
      }
    } else {
      for (int i = 0; i < n_; ++i) {
        out[i] = varying(v0, pv, i);
        out[n_ + i] = varying(v1, pv, i) - varying(v0, pv, i);
        out[2 * n_ + i] = varying(v2, pv, i) - varying(v0, pv, i);
      }
    }
    const auto id = std::uint32_t(f_.prims.size());
    f_.prims.push_back({PrimKind::Triangle, std::uint32_t(f_.triangles.size())});
    f_.triangles.push_back(t);
    bin_primitive(frame_, f_, id, t.box, &f_.triangles.back());
  }

  void clip_and_emit_line(const float* a, const float* b, const float* pv) {
    if (!finite_position(a) || !finite_position(b)) return;
    const unsigned ca = outcode(planes_, a), cb = outcode(planes_, b);
    if (ca & cb) return;
    if ((ca | cb) == 0) {
      emit_window_line(to_window(a, s_.viewport), to_window(b, s_.viewport), a, b, pv);
      return;
    }
    float t0, t1;
    if (!clip_line(planes_, ca | cb, a, b, t0, t1)) return;
    float* na = poly_.data();
    float* nb = na + stride_;
    for (int c = 0; c < stride_; ++c) {
      na[c] = a[c] + t0 * (b[c] - a[c]);
      nb[c] = a[c] + t1 * (b[c] - a[c]);
    }
    emit_window_line(to_window(na, s_.viewport), to_window(nb, s_.viewport), na, nb, pv);
  }

  void emit_window_line(const WindowVertex& wa, const WindowVertex& wb, const float* a,
                        const float* b, const float* pv) {
    LineSetup l;
    l.x0 = wa.x;
    l.y0 = wa.y;
    l.z0 = wa.z;
    l.iw0 = wa.iw;
    l.x1 = wb.x;
    l.y1 = wb.y;
    l.z1 = wb.z;
    l.iw1 = wb.iw;
    l.width = point_pixels(s_.line_width);
    l.bresenham = false;
    l.smooth = s_.line_smooth;
    l.half_width = s_.line_width <= 1.f ? 1.f : 0.5f * s_.line_width + 0.5f;
    l.stippled = s_.line_stipple.enabled;
    l.stipple_start = 0;
    if (l.stippled) {
      // Mesa's stipple stage: the counter goes on from segment to segment by each one's
      // major-axis length (after clipping), and a segment starts at its whole part.
      const float length = std::max(std::fabs(wb.x - wa.x), std::fabs(wb.y - wa.y));
      l.stipple_start = int(stipple_counter_);
      if (std::isfinite(length)) stipple_counter_ += length;
    }
    const float pad = (l.smooth ? l.half_width : 0.5f * float(l.width)) + 1.f;
    PixelRect box{
        int(std::floor(std::min(wa.x, wb.x) - pad)), int(std::floor(std::min(wa.y, wb.y) - pad)),
        int(std::ceil(std::max(wa.x, wb.x) + pad)), int(std::ceil(std::max(wa.y, wb.y) + pad))};
    // Wide lines may reach past the viewport (GL clips the line, not its width).
    l.box = intersect(box, l.width > 1 || l.smooth ? frame_.clip : view_clip_);
    if (l.box.empty()) return;
    l.varyings = std::uint32_t(f_.varyings.size());
    for (int i = 0; i < n_; ++i) f_.varyings.push_back(varying(a, pv, i));
    for (int i = 0; i < n_; ++i) f_.varyings.push_back(varying(b, pv, i) - varying(a, pv, i));
    const auto id = std::uint32_t(f_.prims.size());
    f_.prims.push_back({PrimKind::Line, std::uint32_t(f_.lines.size())});
    f_.lines.push_back(l);
    bin_primitive(frame_, f_, id, l.box, nullptr);
  }

  void emit_point(const float* v) {
    if (!finite_position(v)) return;
    // A point is drawn only when its centre is inside the view volume (and user planes).
    const float w = v[3];
    if (!(w > 0.f) || v[0] < -w || v[0] > w || v[1] < -w || v[1] > w || v[2] < -w || v[2] > w)
      return;
    for (const auto& p : s_.clip_planes)
      if (!(p.x * v[0] + p.y * v[1] + p.z * v[2] + p.w * v[3] >= 0.f)) return;
    const WindowVertex wv = to_window(v, s_.viewport);
    PointSetup p;
    p.smooth = s_.point_smooth;
    p.x = wv.x;
    p.y = wv.y;
    p.radius = s_.point_size <= 2.f ? 1.f : 0.5f * s_.point_size;
    if (p.smooth) {
      const PixelRect disc{int(std::floor(wv.x - p.radius)), int(std::floor(wv.y - p.radius)),
                           int(std::floor(wv.x + p.radius)), int(std::floor(wv.y + p.radius))};
      p.box = intersect(disc, frame_.clip);
    } else {
      p.box = intersect(point_square(wv.x, wv.y, s_.point_size), frame_.clip);
    }
    if (p.box.empty()) return;
    p.z = wv.z;
    p.iw = wv.iw;
    p.varyings = std::uint32_t(f_.varyings.size());
    for (int i = 0; i < n_; ++i) f_.varyings.push_back(v[4 + i]);
    const auto id = std::uint32_t(f_.prims.size());
    f_.prims.push_back({PrimKind::Point, std::uint32_t(f_.points.size())});
    f_.points.push_back(p);
    bin_primitive(frame_, f_, id, p.box, nullptr);
  }

  const DrawState& s_;
  const VertexBuffer& vb_;
  std::uint64_t flat_;
  const Frame& frame_;
  FrameChunk& f_;
  int n_, stride_;
  ClipPlanes planes_;
  PixelRect view_clip_;
  std::vector<float> poly_;
  float stipple_counter_ = 0.f;  // DrawState::line_stipple's counter, in pixels
};

}  // namespace

void build_frame(const DrawState& state, Index fb_width, Index fb_height,
                 const VertexBuffer& vertices, const AssembledPrimitives& prims,
                 std::uint64_t flat_mask, Frame& frame) {
  frame.varying_count = vertices.varyings;
  frame.clip = frame_clip(state, fb_width, fb_height);
  init_bins(frame, fb_width, fb_height);
  const auto& ix = prims.indices;
  const std::size_t per = prims.kind == PrimitiveClass::Triangles ? 4
                          : prims.kind == PrimitiveClass::Lines   ? 2
                                                                  : 1;
  const std::size_t count = ix.size() / per;
  // At most 64 chunks of at least 1024 primitives: the split depends on the count alone (and
  // the bytes on neither, since tiles draw chunks in order).
  // A stippled draw is one chunk: its counter runs through the primitives in order.
  const std::size_t chunk = state.line_stipple.enabled
                                ? std::max<std::size_t>(1, count)
                                : std::max<std::size_t>(1024, (count + 63) / 64);
  const std::size_t chunks = std::max<std::size_t>(1, (count + chunk - 1) / chunk);
  frame.chunks.resize(chunks);
  if (prims.kind == PrimitiveClass::Triangles) {
    const ClipPlanes planes = make_clip_planes(state);
    const std::size_t n =
        vertices.stride > 0 ? vertices.data.size() / std::size_t(vertices.stride) : 0;
    frame.projected.resize(n);
    parallel_for(0, Index(n), 8192, [&](Index b, Index e) {
      for (Index i = b; i < e; ++i)
        frame.projected[std::size_t(i)] =
            project(vertices.at(std::size_t(i)), planes, state.viewport);
    });
  }
  parallel_for(0, Index(chunks), 1, [&](Index b, Index e) {
    for (Index c = b; c < e; ++c) {
      FrameChunk& out = frame.chunks[std::size_t(c)];
      out.clear();
      FrontEnd fe(state, vertices, flat_mask, frame, out);
      const std::size_t p0 = std::size_t(c) * chunk, p1 = std::min(count, p0 + chunk);
      switch (prims.kind) {
        case PrimitiveClass::Triangles:
          out.triangles.reserve(p1 - p0);
          out.prims.reserve(p1 - p0);
          out.varyings.reserve((p1 - p0) * std::size_t(3 * vertices.varyings));
          for (std::size_t k = p0; k < p1; ++k) {
            const std::size_t i = 4 * k;
            fe.triangle(ix[i], ix[i + 1], ix[i + 2], ix[i + 3], prims.edge_flags[k]);
          }
          break;
        case PrimitiveClass::Lines:
          for (std::size_t k = p0; k < p1; ++k)
            fe.line(ix[2 * k], ix[2 * k + 1], prims.edge_flags[k] != 0);
          break;
        case PrimitiveClass::Points:
          for (std::size_t k = p0; k < p1; ++k) fe.point(ix[k]);
          break;
      }
    }
  });
}

}  // namespace vc::pipeline::detail
