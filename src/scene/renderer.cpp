#include "vc/scene/renderer.hpp"

#include <algorithm>
#include <cmath>

#include "vc/core/error.hpp"
#include "vc/glu/glu.hpp"

namespace vc::scene {

using math::Vec3;
using math::Vec4;

namespace {

constexpr const char* kOp = "render";

int supersample_factor(int samples) {
  const int f = int(std::lround(std::sqrt(double(std::max(samples, 0)))));
  check_arg(samples >= 1 && f * f == samples && f <= 4, kOp, "samples", "must be 1, 4, 9 or 16");
  return f;
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const Vec4& v) {
  return finite(v.xyz()) && std::isfinite(v.w);
}

void check_options(const RenderOptions& o) {
  check_arg(o.width >= 1 && o.height >= 1 && o.width <= 16384 && o.height <= 16384, kOp, "size",
            "width and height must be in [1, 16384]");
}

void check_scene(const Scene& s) {
  const Camera& c = s.camera;
  check_arg(std::isfinite(c.fov_deg) && c.fov_deg > 0.f && c.fov_deg < 180.f, kOp, "fov",
            "must be in (0, 180) degrees");
  check_arg(
      (!c.eye || finite(*c.eye)) && (!c.center || finite(*c.center)) && (!c.up || finite(*c.up)),
      kOp, "camera", "eye, center and up must be finite");
  check_arg(!c.near || (std::isfinite(*c.near) && *c.near > 0.f), kOp, "near", "must be > 0");
  check_arg(!c.far || (std::isfinite(*c.far) && *c.far > c.near.value_or(0.f)), kOp, "far",
            "must be > near");
  check_arg(
      !c.ortho_half_height || (std::isfinite(*c.ortho_half_height) && *c.ortho_half_height > 0.f),
      kOp, "ortho", "the half-height must be > 0");
  check_arg(s.lights.size() <= std::size_t(gl::kMaxLights), kOp, "lights", "at most 8");
  for (const Light& l : s.lights)
    check_arg(finite(l.position) && finite(l.spot_direction), kOp, "light",
              "position and spot direction must be finite");
  for (const Object& o : s.objects)
    for (const MaterialRange& r : o.ranges)
      check_arg(r.first_face >= 0 && r.face_count >= 0 &&
                    r.first_face + r.face_count <= o.mesh.face_count(),
                kOp, "material range", "must lie inside the object's faces");
}

}  // namespace

ResolvedCamera resolve_camera(const Scene& scene, float aspect) {
  const Camera& c = scene.camera;
  const mesh::Aabb box = world_bounds(scene);
  const Vec3 centre = box.empty ? Vec3(0.f) : box.centre();
  const float radius = box.empty ? 1.f : std::max(box.radius(), 1e-6f);
  ResolvedCamera r;
  r.center = c.center.value_or(centre);
  // The distance at which the bounding sphere just fits the vertical field of view (the
  // narrower one when the image is taller than wide), with a 5 % margin.
  const float half = 0.5f * c.fov_deg * 3.14159265f / 180.f;
  const float half_min = aspect >= 1.f ? half : std::atan(std::tan(half) * aspect);
  const float fit = radius / std::sin(half_min) * 1.05f;
  r.eye = c.eye.value_or(r.center + math::normalize(Vec3(0.35f, 0.45f, 1.f)) * fit);
  r.up = c.up.value_or(Vec3(0.f, 1.f, 0.f));
  // Near and far around the scene's bounding sphere as seen from the eye.
  const float dist = math::length(r.eye - centre);
  r.near = c.near.value_or(std::max(dist - 1.5f * radius, dist * 0.01f));
  r.far = c.far.value_or(std::max(dist + 1.5f * radius, r.near * 2.f));
  return r;
}

Renderer::Renderer(const Scene& scene, const RenderOptions& options)
    : scene_(scene),
      options_(options),
      factor_(supersample_factor(options.samples)),
      gl_((check_options(options), options.width * factor_), options.height * factor_) {
  check_scene(scene);
  const bool flat = options.shading == gl::ShadeModel::Flat;
  meshes_.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    meshes_.push_back(gl_mesh(o.mesh, flat));
    const GlMesh& g = meshes_.back();
    // Faces in no range use the object's material: split the face list at range ends.
    std::vector<MaterialRange> ranges = o.ranges;
    std::sort(ranges.begin(), ranges.end(), [](const MaterialRange& a, const MaterialRange& b) {
      return a.first_face < b.first_face;
    });
    Index face = 0;
    auto add = [&](Index first, Index count, const Material& m) {
      if (count <= 0) return;
      const std::size_t b = g.face_first_index[std::size_t(first)];
      const std::size_t e = g.face_first_index[std::size_t(first + count)];
      if (e > b) parts_.push_back({i, b, e - b, m});
    };
    for (const MaterialRange& r : ranges) {
      const Index first = std::max(r.first_face, face);
      add(face, first - face, o.material);
      add(first, r.first_face + r.face_count - first, r.material);
      face = std::max(face, r.first_face + r.face_count);
    }
    add(face, o.mesh.face_count() - face, o.material);
  }
  // Without lighting each vertex carries its part's diffuse colour, as glColor would give it;
  // a vertex shared by parts of different colours is copied, one copy per part.
  if (!options.lighting) {
    std::vector<std::uint32_t> copy_of;
    for (Part& p : parts_) {
      GlMesh& g = meshes_[p.mesh];
      copy_of.assign(g.vertices.size(), ~0u);
      for (std::size_t k = p.first_index; k < p.first_index + p.index_count; ++k) {
        std::uint32_t& v = g.indices[k];
        if (v >= copy_of.size()) continue;  // a copy made for this part already
        if (copy_of[v] == ~0u) {
          copy_of[v] = std::uint32_t(g.vertices.size());
          g.vertices.push_back(g.vertices[v]);
          g.vertices.back().colour = p.material.diffuse;
        }
        v = copy_of[v];
      }
    }
  }
  set_up_frame();
}

void Renderer::set_up_frame() {
  gl::Context& gl = gl_;
  const Scene& s = scene_;
  const float aspect = float(options_.width) / float(options_.height);
  camera_ = resolve_camera(s, aspect);
  gl.matrix_mode(gl::MatrixMode::Projection);
  gl.load_identity();
  if (s.camera.ortho_half_height) {
    const float h = *s.camera.ortho_half_height;
    gl.ortho(-h * aspect, h * aspect, -h, h, camera_.near, camera_.far);
  } else {
    glu::perspective(gl, s.camera.fov_deg, aspect, camera_.near, camera_.far);
  }
  gl.matrix_mode(gl::MatrixMode::Modelview);
  gl.load_identity();
  gl.clear_colour(s.background.x, s.background.y, s.background.z, 1.f);
  gl.enable(gl::Cap::DepthTest);
  if (options_.cull) gl.enable(gl::Cap::CullFace);
  if (options_.wireframe) gl.polygon_mode(pipeline::PolygonMode::Line);
  gl.shade_model(options_.shading);
  if (options_.lighting) {
    gl.enable(gl::Cap::Lighting);
    // Model matrices may scale: GL_NORMALIZE keeps the lit normals unit length.
    gl.enable(gl::Cap::Normalize);
    gl.light_model_ambient(s.global_ambient);
    if (s.lights.empty()) gl.enable(gl::Cap::Light0);  // GL's light 0: from the viewer
  }
  glu::look_at(gl, camera_.eye, camera_.center, camera_.up);
  if (options_.lighting)
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
      const Light& l = s.lights[i];
      const int n = int(i);
      gl.enable(gl::Cap(int(gl::Cap::Light0) + n));
      gl.light_ambient(n, l.ambient);
      gl.light_diffuse(n, l.diffuse);
      gl.light_specular(n, l.specular);
      // Set after the view: positions and directions are in world space, as GL_POSITION
      // and GL_SPOT_DIRECTION given at this point would be.
      gl.light_position(n, l.position);
      gl.light_spot(n, l.spot_direction, l.spot_exponent, l.spot_cutoff_deg);
      gl.light_attenuation(n, l.constant_attenuation, l.linear_attenuation,
                           l.quadratic_attenuation);
    }
}

void Renderer::draw() {
  gl_.clear(true, true);
  std::size_t current = std::size_t(-1);
  for (const Part& p : parts_) {
    const GlMesh& g = meshes_[p.mesh];
    if (p.mesh != current) {
      if (current != std::size_t(-1)) gl_.pop_matrix();
      gl_.push_matrix();
      gl_.mult_matrix(scene_.objects[p.mesh].transform);
      current = p.mesh;
    }
    if (options_.lighting) {
      const Material& m = p.material;
      gl_.material_ambient(gl::Face::FrontAndBack, m.ambient);
      gl_.material_diffuse(gl::Face::FrontAndBack, m.diffuse);
      gl_.material_specular(gl::Face::FrontAndBack, m.specular);
      gl_.material_emission(gl::Face::FrontAndBack, m.emission);
      gl_.material_shininess(gl::Face::FrontAndBack, m.shininess);
    }
    bind_texture(p.material);
    gl_.draw_vertices(
        gl::Mode::Triangles, g.vertices,
        std::span<const std::uint32_t>(g.indices).subspan(p.first_index, p.index_count));
  }
  if (current != std::size_t(-1)) gl_.pop_matrix();
  gl_.disable(gl::Cap::Texture2D);
}

void Renderer::bind_texture(const Material& m) {
  if (!m.texture) {
    gl_.disable(gl::Cap::Texture2D);
    return;
  }
  pipeline::Sampler sampler;
  sampler.wrap_s = sampler.wrap_t =
      m.texture_clamp ? pipeline::Wrap::ClampToEdge : pipeline::Wrap::Repeat;
  sampler.mag_filter = sampler.min_filter = pipeline::Filter::Linear;
  sampler.mipmap = pipeline::MipmapMode::Linear;  // GL_LINEAR_MIPMAP_LINEAR
  gl_.bind_texture(*m.texture, sampler);
  gl_.tex_env(gl::TexEnv::Modulate);
  gl_.enable(gl::Cap::Texture2D);
  gl_.matrix_mode(gl::MatrixMode::Texture);
  gl_.load_identity();
  gl_.translate(m.texture_offset.x, m.texture_offset.y, 0.f);
  gl_.scale(m.texture_scale.x, m.texture_scale.y, 1.f);
  gl_.matrix_mode(gl::MatrixMode::Modelview);
}

Index Renderer::triangle_count() const {
  Index n = 0;
  for (const GlMesh& g : meshes_) n += g.triangle_count();
  return n;
}

Image<u8> Renderer::colour() const {
  const Image<u8> rgba = gl_.read_colour();
  const int f = factor_;
  Image<u8> out(options_.width, options_.height, 3);
  const unsigned n = unsigned(f * f);
  for (Index y = 0; y < out.height(); ++y)
    for (Index x = 0; x < out.width(); ++x)
      for (int c = 0; c < 3; ++c) {
        unsigned sum = 0;
        for (int j = 0; j < f; ++j)
          for (int i = 0; i < f; ++i) sum += rgba.at(x * f + i, y * f + j, c);
        out.at(x, y, c) = u8((sum + n / 2) / n);
      }
  return out;
}

Image<u8> Renderer::depth_picture() const {
  const Image<f32> z = gl_.read_depth();
  float lo = 1.f, hi = 0.f;
  for (Index y = 0; y < z.height(); ++y)
    for (Index x = 0; x < z.width(); ++x)
      if (z.at(x, y) < 1.f) lo = std::min(lo, z.at(x, y)), hi = std::max(hi, z.at(x, y));
  const int f = factor_;
  Image<u8> out(options_.width, options_.height, 1);
  for (Index y = 0; y < out.height(); ++y)
    for (Index x = 0; x < out.width(); ++x) {
      const float d = z.at(x * f, y * f);
      out.at(x, y) =
          d >= 1.f ? u8(255) : u8(std::lround(230.f * (hi > lo ? (d - lo) / (hi - lo) : 0.f)));
    }
  return out;
}

Image<u8> render(const Scene& scene, const RenderOptions& options) {
  Renderer r(scene, options);
  r.draw();
  return r.colour();
}

}  // namespace vc::scene
