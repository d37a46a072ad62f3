#include "render_model.hpp"

#include <algorithm>
#include <cmath>

#include "vc/core/error.hpp"
#include "vc/glu/glu.hpp"
#include "vc/mesh/bounds.hpp"
#include "vc/mesh/normals.hpp"

namespace vc::cli {

using math::Vec3;
using math::Vec4;

GlMesh gl_mesh(const mesh::PolygonMesh& in, bool flat_normals) {
  mesh::PolygonMesh owned;
  const mesh::PolygonMesh* m = &in;
  if (flat_normals) {
    owned = mesh::with_flat_normals(in);
    m = &owned;
  } else if (!in.has_normals()) {
    owned = mesh::with_smooth_normals(in, 1.0471976f);
    m = &owned;
  }
  GlMesh g;
  g.vertices.resize(m->positions.size());
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    gl::Vertex& v = g.vertices[i];
    v.position = Vec4(m->positions[i], 1.f);
    if (m->has_normals()) v.normal = m->normals[i];
    if (m->has_texcoords()) v.texcoord = Vec4(m->texcoords[i], 0.f, 1.f);
  }
  for (Index f = 0; f < m->face_count(); ++f) {
    const auto face = m->face(f);
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      g.indices.insert(g.indices.end(), {face[0], face[k], face[k + 1]});
  }
  return g;
}

namespace {
int supersample_factor(int samples) {
  const int f = int(std::lround(std::sqrt(double(samples))));
  check_arg(samples >= 1 && f * f == samples && f <= 4, "render", "samples",
            "must be 1, 4, 9 or 16");
  return f;
}
}  // namespace

ModelRenderer::ModelRenderer(const GlMesh& mesh, const RenderSettings& s)
    : mesh_(mesh),
      s_(s),
      factor_(supersample_factor(s.samples)),
      gl_(s.width * factor_, s.height * factor_) {
  check_arg(s.lights.size() <= std::size_t(gl::kMaxLights), "render", "light", "at most 8");
  gl::Context& gl = gl_;
  // Framing: the bounding sphere fills the view.
  std::vector<Vec3> pos(mesh.vertices.size());
  for (std::size_t i = 0; i < pos.size(); ++i) pos[i] = mesh.vertices[i].position.xyz();
  const mesh::Aabb box = mesh::bounds(pos);
  const Vec3 centre = pos.empty() ? Vec3(0.f) : box.centre();
  const float radius = pos.empty() ? 1.f : std::max(box.radius(), 1e-6f);
  const float aspect = float(s.width) / float(s.height);
  const Vec3 center = s.center.value_or(centre);
  const float fit = radius / std::sin(0.5f * s.fov_deg * 3.14159265f / 180.f) * 1.05f;
  const Vec3 eye = s.eye.value_or(center + math::normalize(Vec3(0.35f, 0.45f, 1.f)) * fit);
  const Vec3 up = s.up.value_or(Vec3(0.f, 1.f, 0.f));
  const float dist = math::length(eye - center);
  const float near = s.near.value_or(std::max(dist - 1.5f * radius, dist * 0.01f));
  const float far = s.far.value_or(dist + 1.5f * radius);

  gl.matrix_mode(gl::MatrixMode::Projection);
  gl.load_identity();
  if (s.ortho_half_height) {
    const float h = *s.ortho_half_height;
    gl.ortho(-h * aspect, h * aspect, -h, h, near, far);
  } else {
    glu::perspective(gl, s.fov_deg, aspect, near, far);
  }
  gl.matrix_mode(gl::MatrixMode::Modelview);
  gl.load_identity();
  gl.clear_colour(s.background.x, s.background.y, s.background.z, 1.f);
  gl.enable(gl::Cap::DepthTest);
  if (s.cull) gl.enable(gl::Cap::CullFace);
  if (s.wireframe) gl.polygon_mode(pipeline::PolygonMode::Line);
  gl.shade_model(s.shading);
  const Vec4 diffuse = s.diffuse.value_or(Vec4(0.8f, 0.8f, 0.8f, 1.f));
  if (s.lighting) {
    gl.enable(gl::Cap::Lighting);
    gl.enable(gl::Cap::Normalize);
    if (s.ambient) gl.material_ambient(gl::Face::FrontAndBack, *s.ambient);
    gl.material_diffuse(gl::Face::FrontAndBack, diffuse);
    if (s.specular) gl.material_specular(gl::Face::FrontAndBack, *s.specular);
    if (s.shininess) gl.material_shininess(gl::Face::FrontAndBack, *s.shininess);
    if (s.global_ambient) gl.light_model_ambient(*s.global_ambient);
    if (s.lights.empty()) {  // GL's light 0: white, directional, from the viewer (eye space)
      gl.enable(gl::Cap::Light0);
    }
  }
  glu::look_at(gl, eye, center, up);
  if (s.lighting) {
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
      const int l = int(i);
      gl.enable(gl::Cap(int(gl::Cap::Light0) + l));
      gl.light_ambient(l, Vec4(0.f, 0.f, 0.f, 1.f));
      gl.light_diffuse(l, Vec4(s.lights[i].colour, 1.f));
      gl.light_specular(l, Vec4(s.lights[i].colour, 1.f));
      gl.light_position(l, s.lights[i].position);
    }
  }
  gl.colour(diffuse.x, diffuse.y, diffuse.z, diffuse.w);
}

void ModelRenderer::draw() {
  gl_.clear(true, true);
  gl_.draw_vertices(gl::Mode::Triangles, mesh_.vertices, mesh_.indices);
}

Image<u8> ModelRenderer::colour() const {
  const Image<u8> rgba = gl_.read_colour();
  const int f = factor_;
  Image<u8> out(s_.width, s_.height, 3);
  for (Index y = 0; y < out.height(); ++y)
    for (Index x = 0; x < out.width(); ++x)
      for (int c = 0; c < 3; ++c) {
        unsigned sum = 0;
        for (int j = 0; j < f; ++j)
          for (int i = 0; i < f; ++i) sum += rgba.at(x * f + i, y * f + j, c);
        out.at(x, y, c) = u8((sum + unsigned(f * f) / 2) / unsigned(f * f));
      }
  return out;
}

Image<u8> ModelRenderer::depth_picture() const {
  const Image<f32> z = gl_.read_depth();
  float lo = 1.f, hi = 0.f;
  for (Index y = 0; y < z.height(); ++y)
    for (Index x = 0; x < z.width(); ++x)
      if (z.at(x, y) < 1.f) lo = std::min(lo, z.at(x, y)), hi = std::max(hi, z.at(x, y));
  const int f = factor_;
  Image<u8> out(s_.width, s_.height, 1);
  for (Index y = 0; y < out.height(); ++y)
    for (Index x = 0; x < out.width(); ++x) {
      const float d = z.at(x * f, y * f);
      out.at(x, y) =
          d >= 1.f ? u8(255) : u8(std::lround(230.f * (hi > lo ? (d - lo) / (hi - lo) : 0.f)));
    }
  return out;
}

}  // namespace vc::cli
