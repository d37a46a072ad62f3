#include "vc/mesh/normals.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vc/core/error.hpp"
#include "vc/mesh/topology.hpp"

namespace vc::mesh {

Vec3 newell_area_vector(std::span<const Vec3> polygon) {
  Vec3 sum{};
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) sum += math::cross(polygon[i], polygon[(i + 1) % n]);
  return sum;
}

Vec3 face_normal(std::span<const Vec3> polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return {};
  // Course definition at vertex V = polygon[k]: edges V->next and V->prev.
  auto corner_cross = [&](std::size_t k) {
    const Vec3& v = polygon[k];
    return math::cross(polygon[(k + 1) % n] - v, polygon[(k + n - 1) % n] - v);
  };
  if (n == 3) return math::normalize(corner_cross(1));
  const Vec3 area = newell_area_vector(polygon);
  Vec3 best{};
  float best_len = 0.0f;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 c = corner_cross(k);
    const float len = math::length(c);
    if (math::dot(c, area) > 0.0f && len > best_len) best = c, best_len = len;
  }
  return math::normalize(best);
}

std::vector<Vec3> face_normals(const PolygonMesh& mesh) {
  validate(mesh, "face_normals");
  std::vector<Vec3> normals(std::size_t(mesh.face_count()));
  std::vector<Vec3> corners;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    corners.clear();
    for (const std::uint32_t v : mesh.face(f)) corners.push_back(mesh.positions[v]);
    normals[std::size_t(f)] = face_normal(corners);
  }
  return normals;
}

namespace {

// Interior angle of face f at its k-th corner.
float corner_angle(const PolygonMesh& mesh, Index f, std::size_t k) {
  const auto face = mesh.face(f);
  const std::size_t n = face.size();
  const Vec3 v = mesh.positions[face[k]];
  const Vec3 a = math::normalize(mesh.positions[face[(k + 1) % n]] - v);
  const Vec3 b = math::normalize(mesh.positions[face[(k + n - 1) % n]] - v);
  return std::acos(std::clamp(math::dot(a, b), -1.0f, 1.0f));
}

}  // namespace

std::vector<Vec3> corner_normals(const PolygonMesh& mesh, float crease_angle_rad) {
  check_arg(crease_angle_rad >= 0.0f && crease_angle_rad <= std::numbers::pi_v<float> + 1e-6f,
            "corner_normals", "crease_angle_rad", "must be in [0, pi]");
  validate(mesh, "corner_normals");
  const std::vector<Vec3> fn = face_normals(mesh);
  const MeshTopology topo(mesh);
  const float cos_crease = std::cos(crease_angle_rad);
  std::vector<Vec3> corner_normal(mesh.indices.size());
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    for (std::size_t k = 0; k < face.size(); ++k) {
      Vec3 sum{};
      for (const std::uint32_t g : topo.vertex_faces(face[k])) {
        if (math::dot(fn[g], fn[std::size_t(f)]) < cos_crease && Index(g) != f) continue;
        // The corner of g at this vertex (a face may touch a vertex once).
        const auto gf = mesh.face(g);
        const auto it = std::find(gf.begin(), gf.end(), face[k]);
        sum += fn[g] * corner_angle(mesh, g, std::size_t(it - gf.begin()));
      }
      Vec3 n = math::normalize(sum);
      if (math::length_squared(n) == 0.0f) n = fn[std::size_t(f)];
      corner_normal[mesh.face_starts[std::size_t(f)] + k] = n;
    }
  }
  return corner_normal;
}

PolygonMesh with_smooth_normals(const PolygonMesh& mesh, float crease_angle_rad) {
  check_arg(crease_angle_rad >= 0.0f && crease_angle_rad <= std::numbers::pi_v<float> + 1e-6f,
            "with_smooth_normals", "crease_angle_rad", "must be in [0, pi]");
  const std::vector<Vec3> corner_normal = corner_normals(mesh, crease_angle_rad);
  PolygonMesh out;
  out.face_starts = mesh.face_starts;
  out.indices.resize(mesh.indices.size());
  // Deduplicate per input vertex: the corners of one vertex are few, a linear scan suffices.
  std::vector<std::vector<std::uint32_t>> made(mesh.positions.size());
  for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
    const std::uint32_t v = mesh.indices[c];
    std::uint32_t found = UINT32_MAX;
    for (const std::uint32_t o : made[v])
      if (out.normals[o] == corner_normal[c]) found = o;
    if (found == UINT32_MAX) {
      found = out.append_vertex_from(mesh, v);
      if (mesh.has_normals())
        out.normals.back() = corner_normal[c];
      else
        out.normals.push_back(corner_normal[c]);
      made[v].push_back(found);
    }
    out.indices[c] = found;
  }
  return out;
}

PolygonMesh with_flat_normals(const PolygonMesh& mesh) {
  validate(mesh, "with_flat_normals");
  const std::vector<Vec3> fn = face_normals(mesh);
  PolygonMesh out;
  out.face_starts = mesh.face_starts;
  out.indices.reserve(mesh.indices.size());
  for (Index f = 0; f < mesh.face_count(); ++f) {
    for (const std::uint32_t v : mesh.face(f)) {
      const std::uint32_t o = out.append_vertex_from(mesh, v);
      if (mesh.has_normals())
        out.normals.back() = fn[std::size_t(f)];
      else
        out.normals.push_back(fn[std::size_t(f)]);
      out.indices.push_back(o);
    }
  }
  return out;
}

}  // namespace vc::mesh
