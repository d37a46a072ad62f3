// The raster position and glBitmap (OpenGL 2.1 §2.13 and §3.7.5): the only way GL 1.x draws
// text, and what GLUT's bitmap fonts use.
#include <algorithm>
#include <cmath>

#include "record.hpp"
#include "vc/core/error.hpp"
#include "vc/gl/context.hpp"
#include "vc/pipeline/fragment_ops.hpp"

namespace vc::gl {

void Context::raster_pos(float x, float y, float z, float w) {
  if (record([=](Context& ctx) { ctx.raster_pos(x, y, z, w); })) return;
  check_outside_begin("gl::raster_pos");
  ContextState& s = *s_;
  const Vec4 object(x, y, z, w);
  const Vec4 eye = s.modelview.top() * object;
  const Vec4 clip = s.projection.top() * eye;
  RasterPos& r = s.raster;
  // Clipped like a point: inside -w <= x, y, z <= w and on the kept side of each enabled plane.
  bool inside = clip.w > 0.f && std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w &&
                std::abs(clip.z) <= clip.w;
  for (int i = 0; i < kMaxClipPlanes && inside; ++i)
    if (s.caps[std::size_t(Cap::ClipPlane0) + std::size_t(i)])
      inside = math::dot(s.clip_planes_eye[std::size_t(i)], eye) >= 0.f;
  r.valid = inside;
  if (!inside) return;
  const pipeline::Viewport& vp = s.ds.viewport;
  const Vec3 ndc(clip.x / clip.w, clip.y / clip.w, clip.z / clip.w);
  r.window = Vec4(vp.x + (ndc.x + 1.f) * vp.width * 0.5f, vp.y + (ndc.y + 1.f) * vp.height * 0.5f,
                  vp.near + (ndc.z + 1.f) * (vp.far - vp.near) * 0.5f, clip.w);
  r.distance = math::length(eye.xyz() / (eye.w != 0.f ? eye.w : 1.f));
  r.tex_coord = s.current.texcoord;
  if (!is_enabled(Cap::Lighting)) {
    r.colour = s.current.colour;
    return;
  }
  // The lit front colour, as a vertex of a point would get it.
  LightModelTerms lm;
  lm.global_ambient = s.global_ambient.xyz();
  lm.local_viewer = s.local_viewer;
  for (int i = 0; i < kMaxLights; ++i)
    if (s.caps[std::size_t(Cap::Light0) + std::size_t(i)])
      lm.lights[lm.count++] = light_terms(s.lights[std::size_t(i)]);
  const math::Mat3 linear(s.modelview.top());
  const math::Mat3 nm = math::is_singular(linear) ? linear : math::transpose(math::inverse(linear));
  Vec3 n = nm * s.current.normal;
  if (is_enabled(Cap::Normalize) && math::length(n) > 0.f) n = math::normalize(n);
  r.colour = light_colour(lm, s.materials[0], eye.xyz() / (eye.w != 0.f ? eye.w : 1.f), n);
}

void Context::window_pos(float x, float y, float z) {
  if (record([=](Context& ctx) { ctx.window_pos(x, y, z); })) return;
  check_outside_begin("gl::window_pos");
  ContextState& s = *s_;
  const pipeline::Viewport& vp = s.ds.viewport;
  RasterPos& r = s.raster;
  r.window = Vec4(x, y, vp.near + std::clamp(z, 0.f, 1.f) * (vp.far - vp.near), 1.f);
  r.valid = true;
  r.distance = 0.f;
  r.colour = s.current.colour;
  r.tex_coord = s.current.texcoord;
}

// One fragment of a bitmap at window pixel (x, y), inside the framebuffer: GL 2.1 chapter 4's
// operations in order (scissor, stencil, depth, blending, colour mask).
void Context::bitmap_fragment(Index x, Index y) {
  const ContextState& s = *s_;
  const pipeline::DrawState& ds = s.ds;
  const Index p = y * fb_.width() + x;
  if (is_enabled(Cap::ScissorTest)) {
    const Rect& b = s.scissor_rect;
    if (x < b.x || y < b.y || x >= b.x + b.width || y >= b.y + b.height) return;
  }
  const float z = s.raster.window.z;
  u8* stencil = fb_.has_stencil() ? fb_.stencil() + p : nullptr;
  const bool stencil_on = is_enabled(Cap::StencilTest) && stencil;
  if (stencil_on && !pipeline::stencil_test(ds.stencil, *stencil)) {
    *stencil = pipeline::stencil_update(ds.stencil, ds.stencil.fail, *stencil);
    return;
  }
  if (is_enabled(Cap::DepthTest) && fb_.has_depth()) {
    float& d = fb_.depth()[p];
    if (!pipeline::compare(ds.depth_func, z, d)) {
      if (stencil_on)
        *stencil = pipeline::stencil_update(ds.stencil, ds.stencil.depth_fail, *stencil);
      return;
    }
    if (ds.depth_write) d = z;
  }
  if (stencil_on) *stencil = pipeline::stencil_update(ds.stencil, ds.stencil.pass, *stencil);
  const Vec4 src(std::clamp(s.raster.colour.x, 0.f, 1.f), std::clamp(s.raster.colour.y, 0.f, 1.f),
                 std::clamp(s.raster.colour.z, 0.f, 1.f), std::clamp(s.raster.colour.w, 0.f, 1.f));
  for (int a = 0; a < fb_.colour_count(); ++a) {
    const bool byte = fb_.colour_format(a) == pipeline::ColourFormat::RGBA8;
    Vec4 dst;
    for (int c = 0; c < 4; ++c)
      dst[c] = byte ? float(fb_.colour8(a)[p * 4 + c]) / 255.f : fb_.colour32(a)[p * 4 + c];
    const Vec4 out = is_enabled(Cap::Blend) ? pipeline::blend(ds.blend, src, dst) : src;
    for (int c = 0; c < 4; ++c) {
      if (!ds.colour_mask[std::size_t(c)]) continue;
      if (byte)
        fb_.colour8(a)[p * 4 + c] = pipeline::unorm8_from_float(out[c]);
      else
        fb_.colour32(a)[p * 4 + c] = std::clamp(out[c], 0.f, 1.f);
    }
  }
}

void Context::bitmap(int width, int height, float xorig, float yorig, float xmove, float ymove,
                     std::span<const std::uint8_t> rows) {
  constexpr const char* op = "gl::bitmap";
  check_arg(width >= 0 && height >= 0, op, "width/height", "must not be negative");
  const std::size_t row_bytes = std::size_t(width + 7) / 8;
  check_arg(rows.size() >= row_bytes * std::size_t(height), op, "rows",
            "holds fewer than height * ((width + 7) / 8) bytes");
  if (record([=, bits = std::vector<std::uint8_t>(
                     rows.begin(), rows.begin() + std::ptrdiff_t(row_bytes) * height)](
                 Context& ctx) { ctx.bitmap(width, height, xorig, yorig, xmove, ymove, bits); }))
    return;
  check_outside_begin(op);
  RasterPos& r = s_->raster;
  if (!r.valid) return;
  flush();
  // Mesa's (and SGI's) truncation with a small epsilon: a raster position that lands a
  // rounding error below a pixel corner (glRasterPos2i(8, 8) under glOrtho) starts at that pixel.
  constexpr float kEpsilon = 1e-4f;
  const Index x0 = Index(std::floor(r.window.x + kEpsilon - xorig));
  const Index y0 = Index(std::floor(r.window.y + kEpsilon - yorig));
  for (int j = 0; j < height; ++j) {
    const Index y = y0 + j;
    if (y < 0 || y >= fb_.height()) continue;
    const std::uint8_t* row = rows.data() + std::size_t(j) * row_bytes;
    for (int i = 0; i < width; ++i) {
      const Index x = x0 + i;
      if (x < 0 || x >= fb_.width()) continue;
      if ((row[i / 8] >> (7 - i % 8)) & 1) bitmap_fragment(x, y);
    }
  }
  r.window.x += xmove;
  r.window.y += ymove;
}

}  // namespace vc::gl
