#include "vc/gl/context.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "programs.hpp"
#include "vc/core/error.hpp"
#include "vc/math/projection.hpp"
#include "vc/math/transform.hpp"

namespace vc::gl {

struct Context::State {
  MatrixStack modelview{kMaxModelviewStackDepth, "modelview"};
  MatrixStack projection{kMaxProjectionStackDepth, "projection"};
  MatrixStack texture{kMaxTextureStackDepth, "texture"};
  MatrixMode mode = MatrixMode::Modelview;

  bool in_begin = false;
  Mode begin_mode = Mode::Triangles;
  std::vector<Vertex> immediate;
  Vertex current;  // current normal, colour, texcoord

  std::array<bool, 17> caps{};
  std::array<Light, kMaxLights> lights;
  std::array<Material, 2> materials;
  Vec4 global_ambient{0.2f, 0.2f, 0.2f, 1.f};
  bool local_viewer = false;
  bool two_side = false;
  Face cm_face = Face::FrontAndBack;
  ColourMaterial cm_mode = ColourMaterial::AmbientAndDiffuse;
  ShadeModel shade = ShadeModel::Smooth;

  std::shared_ptr<const pipeline::Texture2D> texture_image;
  pipeline::Sampler sampler;
  TexEnv env = TexEnv::Modulate;

  pipeline::DrawState ds;  // everything but topology; scissor kept in scissor_rect
  Rect scissor_rect;
  Face cull = Face::Back;
  std::array<float, 4> clear_rgba{0.f, 0.f, 0.f, 0.f};
  float clear_z = 1.f;
};

namespace {

int cap_index(Cap c) {
  return int(c);
}

void check_light_index(int i, const char* op) {
  check_arg(i >= 0 && i < kMaxLights, op, "light", "must be in [0, 8)");
}

void check_finite(std::initializer_list<float> v, const char* op, const char* arg) {
  for (float x : v) check_arg(std::isfinite(x), op, arg, "must be finite");
}

}  // namespace

Context::Context(Index width, Index height)
    : fb_(pipeline::FramebufferDesc{width, height}), s_(std::make_unique<State>()) {
  s_->lights[0].diffuse = Vec4(1.f);
  s_->lights[0].specular = Vec4(1.f);
  s_->ds.viewport = {0.f, 0.f, float(width), float(height), 0.f, 1.f};
  s_->scissor_rect = Rect{0, 0, width, height};
  s_->ds.depth_func = pipeline::CompareFunc::Less;
  fb_.clear_colour(s_->clear_rgba);
  fb_.clear_depth(1.f);
}

Context::~Context() = default;

void Context::check_outside_begin(const char* op) const {
  if (s_->in_begin)
    throw Error(ErrorCode::InvalidArgument, op, "begin/end", "not allowed between begin and end");
}

// --- matrices ---

MatrixStack& Context::current_stack() {
  switch (s_->mode) {
    case MatrixMode::Modelview:
      return s_->modelview;
    case MatrixMode::Projection:
      return s_->projection;
    case MatrixMode::Texture:
      return s_->texture;
  }
  return s_->modelview;
}

void Context::matrix_mode(MatrixMode mode) {
  check_outside_begin("gl::matrix_mode");
  s_->mode = mode;
}
void Context::load_identity() {
  check_outside_begin("gl::load_identity");
  current_stack().top() = Mat4::identity();
}
void Context::load_matrix(const Mat4& m) {
  check_outside_begin("gl::load_matrix");
  current_stack().top() = m;
}
void Context::mult_matrix(const Mat4& m) {
  check_outside_begin("gl::mult_matrix");
  Mat4& t = current_stack().top();
  t = t * m;
}
void Context::push_matrix() {
  check_outside_begin("gl::push_matrix");
  current_stack().push();
}
void Context::pop_matrix() {
  check_outside_begin("gl::pop_matrix");
  current_stack().pop();
}
void Context::translate(float x, float y, float z) {
  mult_matrix(math::translate(Vec3(x, y, z)));
}
void Context::rotate(float angle_deg, float x, float y, float z) {
  check_finite({angle_deg, x, y, z}, "gl::rotate", "angle/axis");
  if (x == 0.f && y == 0.f && z == 0.f) return;  // Mesa: no rotation about a zero axis
  mult_matrix(math::rotate(angle_deg * std::numbers::pi_v<float> / 180.f, Vec3(x, y, z)));
}
void Context::scale(float x, float y, float z) {
  mult_matrix(math::scale(Vec3(x, y, z)));
}
void Context::frustum(float l, float r, float b, float t, float n, float f) {
  mult_matrix(math::frustum(l, r, b, t, n, f));
}
void Context::ortho(float l, float r, float b, float t, float n, float f) {
  mult_matrix(math::ortho(l, r, b, t, n, f));
}
const Mat4& Context::matrix(MatrixMode mode) const {
  switch (mode) {
    case MatrixMode::Projection:
      return s_->projection.top();
    case MatrixMode::Texture:
      return s_->texture.top();
    default:
      return s_->modelview.top();
  }
}
int Context::stack_depth(MatrixMode mode) const {
  switch (mode) {
    case MatrixMode::Projection:
      return s_->projection.depth();
    case MatrixMode::Texture:
      return s_->texture.depth();
    default:
      return s_->modelview.depth();
  }
}

// --- immediate mode ---

void Context::begin(Mode mode) {
  check_outside_begin("gl::begin");
  s_->in_begin = true;
  s_->begin_mode = mode;
  s_->immediate.clear();
}
void Context::end() {
  if (!s_->in_begin)
    throw Error(ErrorCode::InvalidArgument, "gl::end", "begin/end", "end without begin");
  s_->in_begin = false;
  draw(s_->begin_mode, s_->immediate, {}, false);
}
void Context::vertex(float x, float y, float z, float w) {
  // Outside begin/end GL leaves glVertex undefined; here it is an error.
  if (!s_->in_begin)
    throw Error(ErrorCode::InvalidArgument, "gl::vertex", "begin/end", "vertex outside begin/end");
  check_arg(s_->immediate.size() < (std::size_t(1) << 28), "gl::vertex", "begin/end",
            "more than 2^28 vertices in one begin/end");
  Vertex v = s_->current;
  v.position = Vec4(x, y, z, w);
  s_->immediate.push_back(v);
}
void Context::normal(float x, float y, float z) {
  s_->current.normal = Vec3(x, y, z);
}
void Context::colour(float r, float g, float b, float a) {
  s_->current.colour = Vec4(r, g, b, a);
}
void Context::tex_coord(float s, float t, float r, float q) {
  s_->current.texcoord = Vec4(s, t, r, q);
}

// --- arrays ---

namespace {
Vertex gather(const VertexArrays& a, std::size_t i, const Vertex& current) {
  Vertex v = current;
  v.position = Vec4(a.positions[i], 1.f);
  if (!a.normals.empty()) v.normal = a.normals[i];
  if (!a.colours.empty()) v.colour = a.colours[i];
  if (!a.texcoords.empty()) v.texcoord = Vec4(a.texcoords[i], 0.f, 1.f);
  return v;
}
void check_arrays(const VertexArrays& a, const char* op) {
  const std::size_t n = a.positions.size();
  check_arg(a.normals.empty() || a.normals.size() == n, op, "normals",
            "must be empty or as long as positions");
  check_arg(a.colours.empty() || a.colours.size() == n, op, "colours",
            "must be empty or as long as positions");
  check_arg(a.texcoords.empty() || a.texcoords.size() == n, op, "texcoords",
            "must be empty or as long as positions");
}
}  // namespace

void Context::draw_arrays(Mode mode, const VertexArrays& arrays, Index first, Index count) {
  constexpr const char* op = "gl::draw_arrays";
  check_outside_begin(op);
  check_arrays(arrays, op);
  check_arg(first >= 0 && count >= 0 && first + count <= Index(arrays.positions.size()), op,
            "first/count", "must lie inside the arrays");
  std::vector<Vertex> v(static_cast<std::size_t>(count));
  for (Index i = 0; i < count; ++i)
    v[std::size_t(i)] = gather(arrays, std::size_t(first + i), s_->current);
  draw(mode, v, {}, false);
}

void Context::draw_elements(Mode mode, const VertexArrays& arrays,
                            std::span<const std::uint32_t> indices) {
  constexpr const char* op = "gl::draw_elements";
  check_outside_begin(op);
  check_arrays(arrays, op);
  std::vector<Vertex> v(arrays.positions.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = gather(arrays, i, s_->current);
  draw(mode, v, indices, true);
}

void Context::draw_vertices(Mode mode, std::span<const Vertex> vertices) {
  check_outside_begin("gl::draw_vertices");
  draw(mode, vertices, {}, false);
}
void Context::draw_vertices(Mode mode, std::span<const Vertex> vertices,
                            std::span<const std::uint32_t> indices) {
  check_outside_begin("gl::draw_vertices");
  draw(mode, vertices, indices, true);
}

// --- enables ---

void Context::set(Cap cap, bool on) {
  check_outside_begin("gl::enable");
  s_->caps[std::size_t(cap_index(cap))] = on;
}
bool Context::is_enabled(Cap cap) const {
  return s_->caps[std::size_t(cap_index(cap))];
}

// --- lighting ---

Light& Context::light_ref(int i, const char* op) {
  check_outside_begin(op);
  check_light_index(i, op);
  return s_->lights[std::size_t(i)];
}
const Light& Context::light(int i) const {
  check_light_index(i, "gl::light");
  return s_->lights[std::size_t(i)];
}
void Context::light_ambient(int i, const Vec4& c) {
  light_ref(i, "gl::light_ambient").ambient = c;
}
void Context::light_diffuse(int i, const Vec4& c) {
  light_ref(i, "gl::light_diffuse").diffuse = c;
}
void Context::light_specular(int i, const Vec4& c) {
  light_ref(i, "gl::light_specular").specular = c;
}
void Context::light_position(int i, const Vec4& p) {
  Light& l = light_ref(i, "gl::light_position");
  l.position_eye = s_->modelview.top() * p;
}
void Context::light_spot(int i, const Vec3& direction, float exponent, float cutoff_deg) {
  constexpr const char* op = "gl::light_spot";
  Light& l = light_ref(i, op);
  check_arg(exponent >= 0.f && exponent <= 128.f, op, "exponent", "must be in [0, 128]");
  check_arg((cutoff_deg >= 0.f && cutoff_deg <= 90.f) || cutoff_deg == 180.f, op, "cutoff",
            "must be in [0, 90] or 180");
  // GL transforms the spot direction by the upper-left 3×3 of the modelview.
  l.spot_direction_eye = math::Mat3(s_->modelview.top()) * direction;
  l.spot_exponent = exponent;
  l.spot_cutoff = cutoff_deg;
}
void Context::light_attenuation(int i, float constant, float linear, float quadratic) {
  constexpr const char* op = "gl::light_attenuation";
  Light& l = light_ref(i, op);
  check_arg(constant >= 0.f && linear >= 0.f && quadratic >= 0.f, op, "attenuation",
            "factors must be >= 0");
  l.constant_attenuation = constant;
  l.linear_attenuation = linear;
  l.quadratic_attenuation = quadratic;
}

namespace {
template <class F>
void for_faces(Face f, std::array<Material, 2>& m, F fn) {
  if (f != Face::Back) fn(m[0]);
  if (f != Face::Front) fn(m[1]);
}
}  // namespace

void Context::material_ambient(Face f, const Vec4& c) {
  for_faces(f, s_->materials, [&](Material& m) { m.ambient = c; });
}
void Context::material_diffuse(Face f, const Vec4& c) {
  for_faces(f, s_->materials, [&](Material& m) { m.diffuse = c; });
}
void Context::material_specular(Face f, const Vec4& c) {
  for_faces(f, s_->materials, [&](Material& m) { m.specular = c; });
}
void Context::material_emission(Face f, const Vec4& c) {
  for_faces(f, s_->materials, [&](Material& m) { m.emission = c; });
}
void Context::material_shininess(Face f, float s) {
  check_arg(s >= 0.f && s <= 128.f, "gl::material_shininess", "shininess", "must be in [0, 128]");
  for_faces(f, s_->materials, [&](Material& m) { m.shininess = s; });
}
const Material& Context::material(Face f) const {
  return s_->materials[f == Face::Back ? 1 : 0];
}
void Context::light_model_ambient(const Vec4& c) {
  s_->global_ambient = c;
}
void Context::light_model_local_viewer(bool on) {
  s_->local_viewer = on;
}
void Context::light_model_two_side(bool on) {
  s_->two_side = on;
}
void Context::colour_material(Face f, ColourMaterial mode) {
  s_->cm_face = f;
  s_->cm_mode = mode;
}
void Context::shade_model(ShadeModel m) {
  s_->shade = m;
}

// --- texturing ---

void Context::bind_texture(std::shared_ptr<const pipeline::Texture2D> texture,
                           const pipeline::Sampler& sampler) {
  check_outside_begin("gl::bind_texture");
  s_->texture_image = std::move(texture);
  s_->sampler = sampler;
}
void Context::tex_env(TexEnv mode) {
  s_->env = mode;
}

// --- rasterisation and fragment state ---

void Context::polygon_mode(pipeline::PolygonMode mode) {
  s_->ds.polygon_mode = mode;
}
void Context::line_width(float w) {
  check_arg(std::isfinite(w) && w > 0.f && w <= 256.f, "gl::line_width", "width",
            "must be in (0, 256]");
  s_->ds.line_width = w;
}
void Context::point_size(float sz) {
  check_arg(std::isfinite(sz) && sz > 0.f && sz <= 256.f, "gl::point_size", "size",
            "must be in (0, 256]");
  s_->ds.point_size = sz;
}
void Context::cull_face(Face f) {
  s_->cull = f;
}
void Context::front_face(pipeline::FrontFace f) {
  s_->ds.front_face = f;
}
void Context::depth_func(pipeline::CompareFunc f) {
  s_->ds.depth_func = f;
}
void Context::depth_mask(bool write) {
  s_->ds.depth_write = write;
}
void Context::blend_func(pipeline::BlendFactor src, pipeline::BlendFactor dst) {
  s_->ds.blend.src_rgb = s_->ds.blend.src_alpha = src;
  s_->ds.blend.dst_rgb = s_->ds.blend.dst_alpha = dst;
}
void Context::polygon_offset(float factor, float units) {
  check_finite({factor, units}, "gl::polygon_offset", "factor/units");
  s_->ds.offset_factor = factor;
  s_->ds.offset_units = units;
}
void Context::viewport(Index x, Index y, Index width, Index height) {
  constexpr const char* op = "gl::viewport";
  check_arg(width >= 1 && height >= 1 && width <= pipeline::kMaxFramebufferSide &&
                height <= pipeline::kMaxFramebufferSide,
            op, "width/height", "must be in [1, 16384]");
  check_arg(
      std::abs(x) <= pipeline::kMaxFramebufferSide && std::abs(y) <= pipeline::kMaxFramebufferSide,
      op, "x/y", "must be within ±16384");
  const float n = s_->ds.viewport.near, f = s_->ds.viewport.far;
  s_->ds.viewport = {float(x), float(y), float(width), float(height), n, f};
}
void Context::scissor(Index x, Index y, Index width, Index height) {
  check_arg(width >= 0 && height >= 0, "gl::scissor", "width/height", "must be >= 0");
  s_->scissor_rect = Rect{x, y, width, height};
}
void Context::clear_colour(float r, float g, float b, float a) {
  s_->clear_rgba = {r, g, b, a};
}
void Context::clear_depth(float z) {
  s_->clear_z = z;
}
void Context::clear(bool colour, bool depth) {
  check_outside_begin("gl::clear");
  if (colour) fb_.clear_colour(s_->clear_rgba);
  if (depth) fb_.clear_depth(std::clamp(s_->clear_z, 0.f, 1.f));
}

pipeline::DrawState Context::draw_state(Mode mode) const {
  pipeline::DrawState ds = s_->ds;
  ds.topology = mode;
  ds.depth_test = is_enabled(Cap::DepthTest);
  ds.blend.enabled = is_enabled(Cap::Blend);
  ds.polygon_offset = is_enabled(Cap::PolygonOffsetFill);
  if (is_enabled(Cap::ScissorTest)) ds.scissor = s_->scissor_rect;
  ds.cull = !is_enabled(Cap::CullFace) ? pipeline::CullMode::None
            : s_->cull == Face::Front  ? pipeline::CullMode::Front
            : s_->cull == Face::Back   ? pipeline::CullMode::Back
                                       : pipeline::CullMode::FrontAndBack;
  return ds;
}

// --- drawing: state -> uniforms + program key ---

namespace {

// Mesa (22.3, llvmpipe) fills a quad (a, b, c, d) as (a, b, c), (a, c, d): the a–c diagonal,
// where vc::pipeline's Quads use b–d. GL leaves the split to the implementation, but it shows
// in Gouraud shading, so smooth filled quads are drawn here as Mesa's triangles. Flat quads
// keep the pipeline's Quads (GL's provoking vertex d belongs to both of its triangles), and so
// do line and point modes (its edge flags hide the diagonal).
std::vector<std::uint32_t> quads_as_triangles(Mode mode, std::span<const std::uint32_t> seq) {
  std::vector<std::uint32_t> out;
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    out.insert(out.end(), {a, b, c, a, c, d});
  };
  const std::size_t n = seq.size();
  if (mode == Mode::Quads) {
    out.reserve(n / 4 * 6);
    for (std::size_t i = 0; i + 3 < n; i += 4) quad(seq[i], seq[i + 1], seq[i + 2], seq[i + 3]);
  } else {  // QuadStrip: quad i is (v2i, v2i+1, v2i+3, v2i+2)
    out.reserve(n / 2 * 6);
    for (std::size_t i = 0; i + 3 < n; i += 2) quad(seq[i], seq[i + 1], seq[i + 3], seq[i + 2]);
  }
  return out;
}

}  // namespace

void Context::draw(Mode mode, std::span<const Vertex> vertices,
                   std::span<const std::uint32_t> indices, bool indexed) {
  using detail::TexMode;
  const State& s = *s_;
  if ((mode == Mode::Quads || mode == Mode::QuadStrip) && s.shade != ShadeModel::Flat &&
      s.ds.polygon_mode == pipeline::PolygonMode::Fill) {
    std::vector<std::uint32_t> seq;
    if (!indexed) {
      seq.resize(vertices.size());
      for (std::size_t i = 0; i < seq.size(); ++i) seq[i] = std::uint32_t(i);
    }
    const std::vector<std::uint32_t> tris =
        quads_as_triangles(mode, indexed ? indices : std::span<const std::uint32_t>(seq));
    draw(Mode::Triangles, vertices, tris, true);
    return;
  }
  const pipeline::DrawState ds = draw_state(mode);
  detail::Uniforms u;
  u.modelview = s.modelview.top();
  u.mvp = s.projection.top() * s.modelview.top();
  u.texture = s.texture.top();
  u.texture_matrix_identity = u.texture == Mat4::identity();
  const math::Mat3 linear(u.modelview);
  // A singular modelview has no normal matrix; its normals are meaningless anyway.
  u.normal_matrix = math::is_singular(linear) ? linear : math::transpose(math::inverse(linear));
  u.normalize = is_enabled(Cap::Normalize);
  u.lighting = is_enabled(Cap::Lighting);
  u.light_model.global_ambient = s.global_ambient.xyz();
  u.light_model.local_viewer = s.local_viewer;
  for (int i = 0; i < kMaxLights; ++i)
    if (s.caps[std::size_t(cap_index(Cap::Light0) + i)])
      u.light_model.lights[u.light_model.count++] = light_terms(s.lights[std::size_t(i)]);
  u.material[0] = s.materials[0];
  u.material[1] = s.materials[1];
  if (is_enabled(Cap::ColourMaterial)) {
    for (int f = 0; f < 2; ++f) {
      if ((f == 0 && s.cm_face == Face::Back) || (f == 1 && s.cm_face == Face::Front)) continue;
      u.colour_material[f] = true;
      switch (s.cm_mode) {
        case ColourMaterial::Ambient:
          u.cm_ambient[f] = 1.f;
          break;
        case ColourMaterial::Diffuse:
          u.cm_diffuse[f] = 1.f;
          break;
        case ColourMaterial::Specular:
          u.cm_specular[f] = 1.f;
          break;
        case ColourMaterial::Emission:
          u.cm_emission[f] = 1.f;
          break;
        case ColourMaterial::AmbientAndDiffuse:
          u.cm_ambient[f] = u.cm_diffuse[f] = 1.f;
          break;
      }
    }
  }
  TexMode tex = TexMode::None;
  if (is_enabled(Cap::Texture2D) && s.texture_image && !s.texture_image->empty()) {
    const pipeline::Texture2D& t = *s.texture_image;
    // GL's completeness: a mipmapped minification filter needs the whole chain.
    const bool needs_chain = s.sampler.mipmap != pipeline::MipmapMode::None;
    const int full = 1 + int(std::floor(std::log2(double(std::max(t.width(), t.height())))));
    if (!needs_chain || t.levels() >= full) {
      tex = s.env == TexEnv::Modulate  ? TexMode::Modulate
            : s.env == TexEnv::Replace ? TexMode::Replace
                                       : TexMode::Decal;
      u.texture_image = &t;
      u.sampler = s.sampler;
    }
  }
  const detail::DrawCall call{fb_, ds, vertices, indices, indexed, u};
  u.two_side = s.two_side;
  // Without lighting the per-pixel models have nothing to light: they are Smooth.
  const ShadeModel shade =
      !u.lighting && (s.shade == ShadeModel::Phong || s.shade == ShadeModel::BlinnPhong)
          ? ShadeModel::Smooth
          : s.shade;
  switch (shade) {
    case ShadeModel::Flat:
    case ShadeModel::Smooth: {
      const bool flat = shade == ShadeModel::Flat;
      if (u.lighting && s.two_side)
        detail::draw_vertex_lit_two_sided(call, flat, tex);
      else
        detail::draw_vertex_lit(call, flat, tex);
      break;
    }
    case ShadeModel::Phong:
      detail::draw_pixel_lit(call, Specular::PhongReflect, tex);
      break;
    case ShadeModel::BlinnPhong:
      detail::draw_pixel_lit(call, Specular::BlinnHalfVector, tex);
      break;
  }
}

}  // namespace vc::gl
