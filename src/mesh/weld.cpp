#include "vc/mesh/weld.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "vc/core/error.hpp"

namespace vc::mesh {

namespace {

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    // Large odd multipliers (Teschner et al. 2003, "Optimized spatial hashing").
    return std::size_t(k.x * 73856093LL) ^ std::size_t(k.y * 19349663LL) ^
           std::size_t(k.z * 83492791LL);
  }
};

template <class V>
bool close(const V& a, const V& b, float tol) {
  return math::length_squared(a - b) <= tol * tol;
}

}  // namespace

WeldResult weld(const PolygonMesh& soup, const WeldOptions& options) {
  check_arg(options.tolerance >= 0.0f && std::isfinite(options.tolerance), "weld",
            "options.tolerance", "must be finite and >= 0");
  validate(soup, "weld");
  const float cell = options.tolerance;
  // Tolerance 0 means equal positions: the cell is the float's bit pattern (-0 folded into +0).
  // Otherwise positions are finite (validated) and cells beyond int64 range are clamped,
  // which only merges buckets, never loses a neighbour.
  auto cell_of = [&](float c) {
    if (cell == 0.0f) return std::int64_t(std::bit_cast<std::int32_t>(c + 0.0f));
    const double q = std::floor(double(c) / double(cell));
    return std::int64_t(std::clamp(q, -9.0e18, 9.0e18));
  };

  WeldResult result;
  result.remap.resize(soup.positions.size());
  std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> grid;
  grid.reserve(soup.positions.size());
  for (std::size_t i = 0; i < soup.positions.size(); ++i) {
    const Vec3 p = soup.positions[i];
    const CellKey k{cell_of(p.x), cell_of(p.y), cell_of(p.z)};
    std::uint32_t found = UINT32_MAX;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = grid.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == grid.end()) continue;
          for (const std::uint32_t o : it->second) {
            if (!close(result.mesh.positions[o], p, options.tolerance)) continue;
            if (options.compare_attributes) {
              const float t = options.tolerance;
              if (soup.has_normals() && !close(result.mesh.normals[o], soup.normals[i], t))
                continue;
              if (soup.has_texcoords() && !close(result.mesh.texcoords[o], soup.texcoords[i], t))
                continue;
              if (soup.has_colours() && !close(result.mesh.colours[o], soup.colours[i], t))
                continue;
            }
            if (o < found) found = o;
          }
        }
    if (found == UINT32_MAX) {
      found = result.mesh.append_vertex_from(soup, Index(i));
      grid[k].push_back(found);
    } else {
      ++result.merged_vertices;
    }
    result.remap[i] = found;
  }

  std::vector<std::uint32_t> face;
  for (Index f = 0; f < soup.face_count(); ++f) {
    face.clear();
    for (const std::uint32_t v : soup.face(f)) {
      const std::uint32_t w = result.remap[v];
      if (face.empty() || face.back() != w) face.push_back(w);
    }
    while (face.size() > 1 && face.front() == face.back()) face.pop_back();
    if (face.size() < 3) {
      ++result.removed_faces;
      continue;
    }
    result.mesh.add_face(face);
  }
  return result;
}

}  // namespace vc::mesh
