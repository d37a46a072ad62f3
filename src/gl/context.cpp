#include "vc/gl/context.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <string>

#include "programs.hpp"
#include "record.hpp"
#include "vc/core/error.hpp"
#include "vc/math/projection.hpp"
#include "vc/math/transform.hpp"

namespace vc::gl {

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

template <class F>
void for_faces(Face f, std::array<Material, 2>& m, F fn) {
  if (f != Face::Back) fn(m[0]);
  if (f != Face::Front) fn(m[1]);
}

}  // namespace

Context::Context(Index width, Index height)
    : fb_(pipeline::FramebufferDesc{width, height}), s_(std::make_unique<ContextState>()) {
  s_->lights[0].diffuse = Vec4(1.f);
  s_->lights[0].specular = Vec4(1.f);
  s_->ds.viewport = {0.f, 0.f, float(width), float(height), 0.f, 1.f};
  s_->scissor_rect = Rect{0, 0, width, height};
  s_->ds.depth_func = pipeline::CompareFunc::Less;
  fb_.clear_colour(s_->clear_rgba);
  fb_.clear_depth(1.f);
}

Context::~Context() = default;

void Context::resize(Index width, Index height, bool depth, bool stencil,
                     pipeline::ColourFormat format) {
  check_outside_begin("gl::resize");
  flush();
  pipeline::FramebufferDesc desc{width, height, {format}};
  desc.depth = depth;
  desc.stencil = stencil;
  fb_ = pipeline::Framebuffer(desc);
}

// --- display lists (GL 2.1 §5.4) ---

void Context::new_list(unsigned name, ListMode mode) {
  constexpr const char* op = "gl::new_list";
  check_outside_begin(op);
  check_arg(name != 0, op, "name", "must be > 0");
  flush();
  if (s_->list_name != 0)
    throw Error(ErrorCode::InvalidArgument, op, "list", "already compiling a list");
  s_->list_name = name;
  s_->list_execute = mode == ListMode::CompileAndExecute;
  s_->list_new = std::make_shared<DisplayList>();
}
void Context::end_list() {
  constexpr const char* op = "gl::end_list";
  check_outside_begin(op);
  if (s_->list_name == 0) throw Error(ErrorCode::InvalidArgument, op, "list", "no list is open");
  // The old list of that name stays callable until the new one is complete (GL).
  s_->lists[s_->list_name] = std::move(s_->list_new);
  s_->list_name = 0;
  s_->list_new.reset();
}
void Context::call_list(unsigned name) {
  if (record([=](Context& ctx) { ctx.call_list(name); })) return;
  const auto it = s_->lists.find(name);
  if (it == s_->lists.end() || s_->list_depth >= kMaxListNesting) return;  // as GL: nothing
  // The list stays alive while it runs, even if it deletes itself.
  const std::shared_ptr<const DisplayList> list = it->second;
  // A command that fails is skipped and the rest run, as GL; the first failure is reported
  // when the list is done.
  std::exception_ptr first_error;
  ++s_->list_depth;
  for (const ListCommand& c : list->commands) {
    try {
      c(*this);
    } catch (...) {
      if (!first_error) first_error = std::current_exception();
    }
  }
  --s_->list_depth;
  if (first_error) std::rethrow_exception(first_error);
}
void Context::list_base(unsigned base) {
  if (record([=](Context& ctx) { ctx.list_base(base); })) return;
  s_->list_base = base;
}
void Context::call_lists(std::span<const unsigned> names) {
  if (s_->list_name != 0 && s_->list_depth == 0) {
    std::vector<unsigned> n(names.begin(), names.end());
    if (record([n = std::move(n)](Context& ctx) { ctx.call_lists(n); })) return;
  }
  for (unsigned n : names) call_list(s_->list_base + n);
}
unsigned Context::gen_lists(unsigned range) {
  check_outside_begin("gl::gen_lists");
  if (range == 0) return 0;
  // The first run of `range` names no list uses, from 1 on.
  unsigned first = 1;
  for (;;) {
    unsigned k = 0;
    while (k < range && first + k != 0 && !s_->lists.count(first + k)) ++k;
    if (k == range) break;
    if (first + k == 0) return 0;  // wrapped: no room
    first += k + 1;
  }
  // Reserve them with empty lists, as GL makes them names in use.
  for (unsigned k = 0; k < range; ++k) s_->lists[first + k] = std::make_shared<DisplayList>();
  return first;
}
void Context::delete_lists(unsigned first, unsigned range) {
  check_outside_begin("gl::delete_lists");
  for (unsigned k = 0; k < range && first + k >= first; ++k) s_->lists.erase(first + k);
}
bool Context::is_list(unsigned name) const {
  return s_->lists.count(name) != 0;
}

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
  if (record([=](Context& ctx) { ctx.matrix_mode(mode); })) return;
  check_outside_begin("gl::matrix_mode");
  s_->mode = mode;
}
void Context::load_identity() {
  if (record([=](Context& ctx) { ctx.load_identity(); })) return;
  check_outside_begin("gl::load_identity");
  current_stack().top() = Mat4::identity();
}
void Context::load_matrix(const Mat4& m) {
  if (record([=](Context& ctx) { ctx.load_matrix(m); })) return;
  check_outside_begin("gl::load_matrix");
  current_stack().top() = m;
}
void Context::mult_matrix(const Mat4& m) {
  if (record([=](Context& ctx) { ctx.mult_matrix(m); })) return;
  check_outside_begin("gl::mult_matrix");
  Mat4& t = current_stack().top();
  t = t * m;
}
void Context::push_matrix() {
  if (record([=](Context& ctx) { ctx.push_matrix(); })) return;
  check_outside_begin("gl::push_matrix");
  current_stack().push();
}
void Context::pop_matrix() {
  if (record([=](Context& ctx) { ctx.pop_matrix(); })) return;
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
void Context::depth_range(float near, float far) {
  if (record([=](Context& ctx) { ctx.depth_range(near, far); })) return;
  check_outside_begin("gl::depth_range");
  check_finite({near, far}, "gl::depth_range", "near/far");
  s_->ds.viewport.near = std::clamp(near, 0.f, 1.f);
  s_->ds.viewport.far = std::clamp(far, 0.f, 1.f);
}
void Context::clip_plane(int i, const math::Vec4& plane) {
  if (record([=](Context& ctx) { ctx.clip_plane(i, plane); })) return;
  constexpr const char* op = "gl::clip_plane";
  check_outside_begin(op);
  check_arg(i >= 0 && i < kMaxClipPlanes, op, "plane", "must be in [0, 6)");
  // A point p_obj lies on the kept side where plane · p_obj >= 0, i.e. where
  // (plane · M^-1) · p_eye >= 0 (GL 2.1 §2.12). A singular modelview keeps no plane.
  const Mat4& m = s_->modelview.top();
  const math::Vec4 eye =
      math::is_singular(m) ? math::Vec4(0.f) : math::transpose(math::inverse(m)) * plane;
  s_->clip_planes_eye[std::size_t(i)] = eye;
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
  if (record_call([=](Context& ctx) { ctx.begin(mode); })) return;
  check_outside_begin("gl::begin");
  s_->in_begin = true;
  s_->begin_mode = mode;
  s_->immediate.clear();
}
void Context::end() {
  if (record_call([=](Context& ctx) { ctx.end(); })) return;
  if (!s_->in_begin)
    throw Error(ErrorCode::InvalidArgument, "gl::end", "begin/end", "end without begin");
  s_->in_begin = false;
  append_to_batch(s_->begin_mode, s_->immediate);
}
void Context::vertex(float x, float y, float z, float w) {
  if (record_call([=](Context& ctx) { ctx.vertex(x, y, z, w); })) return;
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
  if (record_call([=](Context& ctx) { ctx.normal(x, y, z); })) return;
  s_->current.normal = Vec3(x, y, z);
}
void Context::colour(float r, float g, float b, float a) {
  if (record_call([=](Context& ctx) { ctx.colour(r, g, b, a); })) return;
  s_->current.colour = Vec4(r, g, b, a);
  if (s_->caps[std::size_t(Cap::ColourMaterial)]) track_colour_material();
}
void Context::tex_coord(float s, float t, float r, float q) {
  if (record_call([=](Context& ctx) { ctx.tex_coord(s, t, r, q); })) return;
  s_->current.texcoord = Vec4(s, t, r, q);
}
void Context::index(float i) {
  if (record_call([=](Context& ctx) { ctx.index(i); })) return;
  s_->current_index = i;
}
void Context::edge_flag(bool on) {
  if (record_call([=](Context& ctx) { ctx.edge_flag(on); })) return;
  s_->current_edge_flag = on;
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
  draw_vertices(mode, v);
}

void Context::draw_elements(Mode mode, const VertexArrays& arrays,
                            std::span<const std::uint32_t> indices) {
  constexpr const char* op = "gl::draw_elements";
  check_outside_begin(op);
  check_arrays(arrays, op);
  std::vector<Vertex> v(arrays.positions.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = gather(arrays, i, s_->current);
  draw_vertices(mode, v, indices);
}

void Context::draw_array_vertices(Mode mode, std::span<const Vertex> vertices,
                                  std::span<const std::uint32_t> indices, bool indexed,
                                  unsigned from_arrays) {
  if (s_->list_name != 0 && s_->list_depth == 0) {
    std::vector<Vertex> v(vertices.begin(), vertices.end());
    std::vector<std::uint32_t> ix(indices.begin(), indices.end());
    if (record([=, v = std::move(v), ix = std::move(ix)](Context& ctx) {
          ctx.draw_array_vertices(mode, v, ix, indexed, from_arrays);
        }))
      return;
  }
  check_outside_begin("gl::draw_array_vertices");
  flush();
  constexpr unsigned kAll = kNormalArray | kColourArray | kTexCoordArray;
  if ((from_arrays & kAll) == kAll) return draw(mode, vertices, indices, indexed);
  std::vector<Vertex> v(vertices.begin(), vertices.end());
  const Vertex& c = s_->current;
  for (Vertex& x : v) {
    if (!(from_arrays & kNormalArray)) x.normal = c.normal;
    if (!(from_arrays & kColourArray)) x.colour = c.colour;
    if (!(from_arrays & kTexCoordArray)) x.texcoord = c.texcoord;
  }
  draw(mode, v, indices, indexed);
}

// A display list keeps copies of the vertices (GL dereferences arrays at compile time).
void Context::draw_vertices(Mode mode, std::span<const Vertex> vertices) {
  if (s_->list_name != 0 && s_->list_depth == 0) {
    std::vector<Vertex> v(vertices.begin(), vertices.end());
    if (record([mode, v = std::move(v)](Context& ctx) { ctx.draw_vertices(mode, v); })) return;
  }
  check_outside_begin("gl::draw_vertices");
  flush();
  draw(mode, vertices, {}, false);
}
void Context::draw_vertices(Mode mode, std::span<const Vertex> vertices,
                            std::span<const std::uint32_t> indices) {
  if (s_->list_name != 0 && s_->list_depth == 0) {
    std::vector<Vertex> v(vertices.begin(), vertices.end());
    std::vector<std::uint32_t> ix(indices.begin(), indices.end());
    if (record([mode, v = std::move(v), ix = std::move(ix)](Context& ctx) {
          ctx.draw_vertices(mode, v, ix);
        }))
      return;
  }
  check_outside_begin("gl::draw_vertices");
  flush();
  draw(mode, vertices, indices, true);
}

// --- enables ---

void Context::set(Cap cap, bool on) {
  if (record([=](Context& ctx) { ctx.set(cap, on); })) return;
  check_outside_begin("gl::enable");
  s_->caps[std::size_t(cap_index(cap))] = on;
  if (cap == Cap::ColourMaterial && on) track_colour_material();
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
  if (record([=](Context& ctx) { ctx.light_ambient(i, c); })) return;
  light_ref(i, "gl::light_ambient").ambient = c;
}
void Context::light_diffuse(int i, const Vec4& c) {
  if (record([=](Context& ctx) { ctx.light_diffuse(i, c); })) return;
  light_ref(i, "gl::light_diffuse").diffuse = c;
}
void Context::light_specular(int i, const Vec4& c) {
  if (record([=](Context& ctx) { ctx.light_specular(i, c); })) return;
  light_ref(i, "gl::light_specular").specular = c;
}
void Context::light_position(int i, const Vec4& p) {
  if (record([=](Context& ctx) { ctx.light_position(i, p); })) return;
  Light& l = light_ref(i, "gl::light_position");
  l.position_eye = s_->modelview.top() * p;
}
void Context::light_spot(int i, const Vec3& direction, float exponent, float cutoff_deg) {
  if (record([=](Context& ctx) { ctx.light_spot(i, direction, exponent, cutoff_deg); })) return;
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
void Context::light_spot_direction(int i, const Vec3& direction) {
  if (record([=](Context& ctx) { ctx.light_spot_direction(i, direction); })) return;
  light_ref(i, "gl::light_spot_direction").spot_direction_eye =
      math::Mat3(s_->modelview.top()) * direction;
}
void Context::light_spot_exponent(int i, float exponent) {
  if (record([=](Context& ctx) { ctx.light_spot_exponent(i, exponent); })) return;
  constexpr const char* op = "gl::light_spot_exponent";
  Light& l = light_ref(i, op);
  check_arg(exponent >= 0.f && exponent <= 128.f, op, "exponent", "must be in [0, 128]");
  l.spot_exponent = exponent;
}
void Context::light_spot_cutoff(int i, float cutoff_deg) {
  if (record([=](Context& ctx) { ctx.light_spot_cutoff(i, cutoff_deg); })) return;
  constexpr const char* op = "gl::light_spot_cutoff";
  Light& l = light_ref(i, op);
  check_arg((cutoff_deg >= 0.f && cutoff_deg <= 90.f) || cutoff_deg == 180.f, op, "cutoff",
            "must be in [0, 90] or 180");
  l.spot_cutoff = cutoff_deg;
}
void Context::light_attenuation(int i, float constant, float linear, float quadratic) {
  if (record([=](Context& ctx) { ctx.light_attenuation(i, constant, linear, quadratic); })) return;
  constexpr const char* op = "gl::light_attenuation";
  Light& l = light_ref(i, op);
  check_arg(constant >= 0.f && linear >= 0.f && quadratic >= 0.f, op, "attenuation",
            "factors must be >= 0");
  l.constant_attenuation = constant;
  l.linear_attenuation = linear;
  l.quadratic_attenuation = quadratic;
}

void Context::material_ambient(Face f, const Vec4& c) {
  if (record([=](Context& ctx) { ctx.material_ambient(f, c); })) return;
  for_faces(f, s_->materials, [&](Material& m) { m.ambient = c; });
}
void Context::material_diffuse(Face f, const Vec4& c) {
  if (record([=](Context& ctx) { ctx.material_diffuse(f, c); })) return;
  for_faces(f, s_->materials, [&](Material& m) { m.diffuse = c; });
}
void Context::material_specular(Face f, const Vec4& c) {
  if (record([=](Context& ctx) { ctx.material_specular(f, c); })) return;
  for_faces(f, s_->materials, [&](Material& m) { m.specular = c; });
}
void Context::material_emission(Face f, const Vec4& c) {
  if (record([=](Context& ctx) { ctx.material_emission(f, c); })) return;
  for_faces(f, s_->materials, [&](Material& m) { m.emission = c; });
}
void Context::material_shininess(Face f, float s) {
  if (record([=](Context& ctx) { ctx.material_shininess(f, s); })) return;
  check_arg(s >= 0.f && s <= 128.f, "gl::material_shininess", "shininess", "must be in [0, 128]");
  for_faces(f, s_->materials, [&](Material& m) { m.shininess = s; });
}
const Material& Context::material(Face f) const {
  return s_->materials[f == Face::Back ? 1 : 0];
}
void Context::light_model_ambient(const Vec4& c) {
  if (record([=](Context& ctx) { ctx.light_model_ambient(c); })) return;
  s_->global_ambient = c;
}
void Context::light_model_local_viewer(bool on) {
  if (record([=](Context& ctx) { ctx.light_model_local_viewer(on); })) return;
  s_->local_viewer = on;
}
void Context::light_model_two_side(bool on) {
  if (record([=](Context& ctx) { ctx.light_model_two_side(on); })) return;
  s_->two_side = on;
}
void Context::light_model_separate_specular(bool on) {
  if (record([=](Context& ctx) { ctx.light_model_separate_specular(on); })) return;
  s_->separate_specular = on;
}
void Context::colour_material(Face f, ColourMaterial mode) {
  if (record([=](Context& ctx) { ctx.colour_material(f, mode); })) return;
  s_->cm_face = f;
  s_->cm_mode = mode;
  if (s_->caps[std::size_t(Cap::ColourMaterial)]) track_colour_material();
}
void Context::track_colour_material() {
  const Vec4 c = s_->current.colour;
  const ColourMaterial mode = s_->cm_mode;
  for_faces(s_->cm_face, s_->materials, [&](Material& m) {
    if (mode == ColourMaterial::Ambient || mode == ColourMaterial::AmbientAndDiffuse) m.ambient = c;
    if (mode == ColourMaterial::Diffuse || mode == ColourMaterial::AmbientAndDiffuse) m.diffuse = c;
    if (mode == ColourMaterial::Specular) m.specular = c;
    if (mode == ColourMaterial::Emission) m.emission = c;
  });
}
void Context::shade_model(ShadeModel m) {
  if (record([=](Context& ctx) { ctx.shade_model(m); })) return;
  s_->shade = m;
}

// --- texturing ---

void Context::bind_texture(std::shared_ptr<const pipeline::Texture2D> texture,
                           const pipeline::Sampler& sampler) {
  if (record([=](Context& ctx) { ctx.bind_texture(texture, sampler); })) return;
  check_outside_begin("gl::bind_texture");
  s_->texture_image = std::move(texture);
  s_->sampler = sampler;
}
void Context::tex_env(TexEnv mode) {
  if (record([=](Context& ctx) { ctx.tex_env(mode); })) return;
  s_->env = mode;
}

// --- rasterisation and fragment state ---

void Context::polygon_mode(pipeline::PolygonMode mode) {
  polygon_mode(Face::FrontAndBack, mode);
}
void Context::polygon_mode(Face face, pipeline::PolygonMode mode) {
  if (record([=](Context& ctx) { ctx.polygon_mode(face, mode); })) return;
  check_outside_begin("gl::polygon_mode");
  if (face != Face::Back) s_->ds.polygon_mode = mode;
  if (face != Face::Front) s_->polygon_mode_back = mode;
}
void Context::line_width(float w) {
  if (record([=](Context& ctx) { ctx.line_width(w); })) return;
  check_arg(std::isfinite(w) && w > 0.f && w <= 256.f, "gl::line_width", "width",
            "must be in (0, 256]");
  s_->ds.line_width = w;
}
void Context::point_size(float sz) {
  if (record([=](Context& ctx) { ctx.point_size(sz); })) return;
  check_arg(std::isfinite(sz) && sz > 0.f && sz <= 256.f, "gl::point_size", "size",
            "must be in (0, 256]");
  s_->ds.point_size = sz;
}
void Context::cull_face(Face f) {
  if (record([=](Context& ctx) { ctx.cull_face(f); })) return;
  s_->cull = f;
}
void Context::front_face(pipeline::FrontFace f) {
  if (record([=](Context& ctx) { ctx.front_face(f); })) return;
  s_->ds.front_face = f;
}
void Context::depth_func(pipeline::CompareFunc f) {
  if (record([=](Context& ctx) { ctx.depth_func(f); })) return;
  s_->ds.depth_func = f;
}
void Context::depth_mask(bool write) {
  if (record([=](Context& ctx) { ctx.depth_mask(write); })) return;
  s_->ds.depth_write = write;
}
void Context::stencil_func(pipeline::CompareFunc f, int ref, unsigned mask) {
  if (record([=](Context& ctx) { ctx.stencil_func(f, ref, mask); })) return;
  pipeline::StencilState& st = s_->ds.stencil;
  st.func = f;
  st.ref = u8(std::clamp(ref, 0, 255));
  st.read_mask = u8(mask & 0xffu);
  s_->stencil_value_mask = mask;
}
void Context::stencil_op(pipeline::StencilOp fail, pipeline::StencilOp depth_fail,
                         pipeline::StencilOp pass) {
  if (record([=](Context& ctx) { ctx.stencil_op(fail, depth_fail, pass); })) return;
  pipeline::StencilState& st = s_->ds.stencil;
  st.fail = fail;
  st.depth_fail = depth_fail;
  st.pass = pass;
}
void Context::stencil_mask(unsigned mask) {
  if (record([=](Context& ctx) { ctx.stencil_mask(mask); })) return;
  s_->ds.stencil.write_mask = u8(mask & 0xffu);
  s_->stencil_write_mask = mask;
}
void Context::blend_func(pipeline::BlendFactor src, pipeline::BlendFactor dst) {
  if (record([=](Context& ctx) { ctx.blend_func(src, dst); })) return;
  s_->ds.blend.src_rgb = s_->ds.blend.src_alpha = src;
  s_->ds.blend.dst_rgb = s_->ds.blend.dst_alpha = dst;
}
void Context::blend_equation(pipeline::BlendEquation e) {
  if (record([=](Context& ctx) { ctx.blend_equation(e); })) return;
  s_->ds.blend.equation_rgb = s_->ds.blend.equation_alpha = e;
}
void Context::blend_colour(const math::Vec4& c) {
  if (record([=](Context& ctx) { ctx.blend_colour(c); })) return;
  s_->ds.blend.constant = math::clamp(c, 0.f, 1.f);
}
void Context::polygon_offset(float factor, float units) {
  if (record([=](Context& ctx) { ctx.polygon_offset(factor, units); })) return;
  check_finite({factor, units}, "gl::polygon_offset", "factor/units");
  s_->ds.offset_factor = factor;
  s_->ds.offset_units = units;
}
void Context::viewport(Index x, Index y, Index width, Index height) {
  if (record([=](Context& ctx) { ctx.viewport(x, y, width, height); })) return;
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
  if (record([=](Context& ctx) { ctx.scissor(x, y, width, height); })) return;
  check_arg(width >= 0 && height >= 0, "gl::scissor", "width/height", "must be >= 0");
  s_->scissor_rect = Rect{x, y, width, height};
}
// GL 1.x clamps the clear values when they are given (GLclampf).
void Context::clear_colour(float r, float g, float b, float a) {
  if (record([=](Context& ctx) { ctx.clear_colour(r, g, b, a); })) return;
  s_->clear_rgba = {std::clamp(r, 0.f, 1.f), std::clamp(g, 0.f, 1.f), std::clamp(b, 0.f, 1.f),
                    std::clamp(a, 0.f, 1.f)};
}
void Context::clear_depth(float z) {
  if (record([=](Context& ctx) { ctx.clear_depth(z); })) return;
  s_->clear_z = std::clamp(z, 0.f, 1.f);
}
void Context::clear_stencil(int st) {
  if (record([=](Context& ctx) { ctx.clear_stencil(st); })) return;
  s_->clear_stencil = st;
}
void Context::colour_mask(bool r, bool g, bool b, bool a) {
  if (record([=](Context& ctx) { ctx.colour_mask(r, g, b, a); })) return;
  check_outside_begin("gl::colour_mask");
  s_->ds.colour_mask = {r, g, b, a};
}
void Context::clear(bool colour, bool depth, bool stencil) {
  if (record([=](Context& ctx) { ctx.clear(colour, depth, stencil); })) return;
  check_outside_begin("gl::clear");
  const ContextState& s = *s_;
  const auto& mask = s.ds.colour_mask;
  const bool all_channels = mask[0] && mask[1] && mask[2] && mask[3];
  depth = depth && s.ds.depth_write && fb_.has_depth();
  stencil = stencil && fb_.has_stencil() && s.ds.stencil.write_mask != 0;
  colour = colour && (mask[0] || mask[1] || mask[2] || mask[3]);
  const float z = std::clamp(s.clear_z, 0.f, 1.f);
  const bool scissored = is_enabled(Cap::ScissorTest);
  const u8 sv = u8(s.clear_stencil & 0xff), wm = s.ds.stencil.write_mask;
  if (!scissored && (!colour || all_channels) && (!stencil || wm == 0xff)) {
    if (colour) fb_.clear_colour(s.clear_rgba);
    if (depth) fb_.clear_depth(z);
    if (stencil) fb_.clear_stencil(sv);
    return;
  }
  // Scissored or masked: pixel by pixel inside the box (GL 2.1 §4.2.3).
  const Index w = fb_.width(), h = fb_.height();
  Index x0 = 0, y0 = 0, x1 = w, y1 = h;
  if (scissored) {
    const Rect& r = s.scissor_rect;
    x0 = std::clamp<Index>(r.x, 0, w);
    y0 = std::clamp<Index>(r.y, 0, h);
    x1 = std::clamp<Index>(r.x + r.width, 0, w);
    y1 = std::clamp<Index>(r.y + r.height, 0, h);
  }
  u8 rgba[4];
  for (int c = 0; c < 4; ++c) rgba[c] = pipeline::unorm8_from_float(s.clear_rgba[std::size_t(c)]);
  for (Index y = y0; y < y1; ++y)
    for (Index x = x0; x < x1; ++x) {
      const Index p = y * w + x;
      if (colour) {
        for (int a = 0; a < fb_.colour_count(); ++a) {
          for (int c = 0; c < 4; ++c) {
            if (!mask[std::size_t(c)]) continue;
            if (fb_.colour_format(a) == pipeline::ColourFormat::RGBA8)
              fb_.colour8(a)[p * 4 + c] = rgba[c];
            else
              fb_.colour32(a)[p * 4 + c] = std::clamp(s.clear_rgba[std::size_t(c)], 0.f, 1.f);
          }
        }
      }
      if (depth) fb_.depth()[p] = z;
      if (stencil) {
        u8& d = fb_.stencil()[p];
        d = u8((sv & wm) | (d & ~wm));
      }
    }
}

pipeline::DrawState Context::draw_state(Mode mode) const {
  pipeline::DrawState ds = s_->ds;
  ds.topology = mode;
  ds.depth_test = is_enabled(Cap::DepthTest);
  ds.blend.enabled = is_enabled(Cap::Blend);
  ds.polygon_offset = is_enabled(Cap::PolygonOffsetFill);
  ds.stencil.enabled = is_enabled(Cap::StencilTest);
  if (is_enabled(Cap::ScissorTest)) ds.scissor = s_->scissor_rect;
  ds.cull = !is_enabled(Cap::CullFace) ? pipeline::CullMode::None
            : s_->cull == Face::Front  ? pipeline::CullMode::Front
            : s_->cull == Face::Back   ? pipeline::CullMode::Back
                                       : pipeline::CullMode::FrontAndBack;
  // Eye-space planes to clip space: plane_eye · p_eye = (P^-T plane_eye) · p_clip.
  const Mat4& proj = s_->projection.top();
  bool any_plane = false;
  for (int i = 0; i < kMaxClipPlanes; ++i)
    any_plane = any_plane || s_->caps[std::size_t(Cap::ClipPlane0) + std::size_t(i)];
  if (any_plane && !math::is_singular(proj)) {
    const Mat4 to_clip = math::transpose(math::inverse(proj));
    for (int i = 0; i < kMaxClipPlanes; ++i)
      if (s_->caps[std::size_t(Cap::ClipPlane0) + std::size_t(i)])
        ds.clip_planes.push_back(to_clip * s_->clip_planes_eye[std::size_t(i)]);
  }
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

// The batches of glBegin/glEnd (see framebuffer()). Smooth filled quads join a Triangles
// batch split as draw() splits sequential quads; Triangles, Lines and Points batches take whole
// primitives; the other modes join a batch of their own mode as runs between restart indices,
// which the pipeline assembles run by run exactly as separate draws. At most kMaxBatch
// vertices wait.
namespace {
constexpr std::size_t kMaxBatch = std::size_t(1) << 16;
constexpr std::uint32_t kRestart = 0xffffffffu;
}  // namespace

void Context::append_to_batch(Mode mode, std::span<const Vertex> v) {
  ContextState::Batch& b = s_->batch;
  const std::size_t n = v.size();
  const bool fill = s_->ds.polygon_mode == pipeline::PolygonMode::Fill &&
                    s_->polygon_mode_back == pipeline::PolygonMode::Fill;
  const bool split_quads =
      (mode == Mode::Quads || mode == Mode::QuadStrip) && s_->shade != ShadeModel::Flat && fill;
  const Mode m = split_quads ? Mode::Triangles : mode;
  // Polygon modes that differ per face draw in two passes: each batch on its own keeps GL's order.
  if (s_->ds.polygon_mode != s_->polygon_mode_back) {
    flush();
    return draw(mode, v, {}, false);
  }
  if (b.active && (b.mode != m || b.vertices.size() + n > kMaxBatch)) flush();
  if (n > kMaxBatch) return draw(mode, v, {}, false);
  const auto base = std::uint32_t(b.vertices.size());
  if (split_quads) {
    std::vector<std::uint32_t> seq(n);
    for (std::size_t i = 0; i < n; ++i) seq[i] = std::uint32_t(i);
    for (std::uint32_t i : quads_as_triangles(mode, seq)) b.indices.push_back(base + i);
  } else if (m == Mode::Triangles || m == Mode::Lines || m == Mode::Points) {
    const std::size_t per = m == Mode::Triangles ? 3 : m == Mode::Lines ? 2 : 1;
    for (std::size_t i = 0; i < n - n % per; ++i) b.indices.push_back(base + std::uint32_t(i));
  } else {
    if (!b.indices.empty()) b.indices.push_back(kRestart);
    for (std::size_t i = 0; i < n; ++i) b.indices.push_back(base + std::uint32_t(i));
  }
  b.vertices.insert(b.vertices.end(), v.begin(), v.end());
  b.mode = m;
  b.active = true;
}

void Context::flush() {
  ContextState::Batch& b = s_->batch;
  if (!b.active) return;
  b.active = false;
  const bool restart =
      !(b.mode == Mode::Triangles || b.mode == Mode::Lines || b.mode == Mode::Points);
  try {
    if (!b.indices.empty()) draw(b.mode, b.vertices, b.indices, true, restart);
  } catch (...) {
    b.vertices.clear();
    b.indices.clear();
    throw;
  }
  b.vertices.clear();
  b.indices.clear();
}

void Context::draw(Mode mode, std::span<const Vertex> vertices,
                   std::span<const std::uint32_t> indices, bool indexed, bool restart) {
  using detail::TexMode;
  const ContextState& s = *s_;
  // Mesa's indexed quads (glDrawElements) keep the b–d split of its index translation, which
  // is the pipeline's own; only sequential quads take the a–c split.
  if (!indexed && (mode == Mode::Quads || mode == Mode::QuadStrip) && s.shade != ShadeModel::Flat &&
      s.ds.polygon_mode == pipeline::PolygonMode::Fill &&
      s.polygon_mode_back == pipeline::PolygonMode::Fill) {
    std::vector<std::uint32_t> seq(vertices.size());
    for (std::size_t i = 0; i < seq.size(); ++i) seq[i] = std::uint32_t(i);
    const std::vector<std::uint32_t> tris = quads_as_triangles(mode, seq);
    draw(Mode::Triangles, vertices, tris, true);
    return;
  }
  pipeline::DrawState ds = draw_state(mode);
  if (restart) ds.primitive_restart = kRestart;
  detail::Uniforms u;
  u.modelview = s.modelview.top();
  u.mvp = s.projection.top() * s.modelview.top();
  u.texture = s.texture.top();
  u.texture_matrix_identity = u.texture == Mat4::identity();
  const math::Mat3 linear(u.modelview);
  // A singular modelview has no normal matrix; its normals are meaningless anyway.
  u.normal_matrix = math::is_singular(linear) ? linear : math::transpose(math::inverse(linear));
  u.normalize = is_enabled(Cap::Normalize);
  // GL_RESCALE_NORMAL (GL 1.2): normals scaled by 1 / |third row of the inverse modelview|,
  // the third column of the normal matrix (which a uniform scale divides by its factor).
  if (is_enabled(Cap::RescaleNormal) && !u.normalize) {
    const float len = math::length(u.normal_matrix.cols[2]);
    if (len > 0.f) u.normal_matrix = u.normal_matrix * (1.f / len);
  }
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
  u.two_side = s.two_side;
  // Without lighting the per-pixel models have nothing to light: they are Smooth.
  const ShadeModel shade =
      !u.lighting && (s.shade == ShadeModel::Phong || s.shade == ShadeModel::BlinnPhong)
          ? ShadeModel::Smooth
          : s.shade;
  auto run = [&](const pipeline::DrawState& pass) {
    const detail::DrawCall call{fb_, pass, vertices, indices, indexed, u};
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
  };
  const bool polygons = mode >= Mode::Triangles;
  if (!polygons || s.ds.polygon_mode == s.polygon_mode_back) {
    run(ds);
    return;
  }
  // Different modes per face (glPolygonMode(GL_FRONT, ...), (GL_BACK, ...)): the front faces in
  // the front mode, then the back faces in theirs, each pass culling the other side.
  using pipeline::CullMode;
  const CullMode culled = ds.cull;
  if (culled != CullMode::Front && culled != CullMode::FrontAndBack) {
    ds.cull = CullMode::Back;
    ds.polygon_mode = s.ds.polygon_mode;
    run(ds);
  }
  if (culled != CullMode::Back && culled != CullMode::FrontAndBack) {
    ds.cull = CullMode::Front;
    ds.polygon_mode = s.polygon_mode_back;
    run(ds);
  }
}

}  // namespace vc::gl
