#include "vc/mesh/topology.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

#include "vc/core/error.hpp"

namespace vc::mesh {

namespace {

// Builds CSR arrays from (key, value) pairs with keys in [0, n).
void build_csr(std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs, std::size_t n,
               std::vector<std::uint32_t>& starts, std::vector<std::uint32_t>& values) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  starts.assign(n + 1, 0);
  for (const auto& p : pairs) ++starts[p.first + 1];
  for (std::size_t i = 0; i < n; ++i) starts[i + 1] += starts[i];
  values.resize(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) values[i] = pairs[i].second;
}

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

MeshTopology::MeshTopology(const PolygonMesh& mesh) {
  validate(mesh, "MeshTopology");
  vertex_count_ = mesh.vertex_count();
  face_starts_ = mesh.face_starts;
  face_vertices_ = mesh.indices;
  const std::size_t corners = mesh.indices.size();

  // Every face side as (v0, v1, corner) with v0 < v1; equal (v0, v1) are one edge.
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> sides(corners);
  std::vector<std::uint32_t> corner_face(corners);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    const std::uint32_t base = mesh.face_starts[std::size_t(f)];
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
      check_arg(a != b, "MeshTopology", "mesh", "a face repeats a vertex on consecutive corners");
      sides[base + k] = {std::min(a, b), std::max(a, b), std::uint32_t(base + k)};
      corner_face[base + k] = std::uint32_t(f);
    }
  }
  std::sort(sides.begin(), sides.end());
  face_edges_.resize(corners);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edge_face_pairs;
  edge_face_pairs.reserve(corners);
  edge_face_starts_.assign(1, 0);
  for (std::size_t i = 0; i < sides.size(); ++i) {
    const auto [a, b, corner] = sides[i];
    if (i == 0 || std::get<0>(sides[i - 1]) != a || std::get<1>(sides[i - 1]) != b) {
      edges_.push_back({a, b});
      edge_face_starts_.push_back(edge_face_starts_.back());
    }
    const auto e = std::uint32_t(edges_.size() - 1);
    face_edges_[corner] = e;
    edge_faces_.push_back(corner_face[corner]);  // one entry per side, sorted by corner
    ++edge_face_starts_.back();
  }

  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  pairs.reserve(corners);
  for (std::size_t c = 0; c < corners; ++c) pairs.emplace_back(mesh.indices[c], corner_face[c]);
  build_csr(pairs, std::size_t(vertex_count_), vertex_face_starts_, vertex_faces_);
  pairs.clear();
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    pairs.emplace_back(edges_[e].v0, std::uint32_t(e));
    pairs.emplace_back(edges_[e].v1, std::uint32_t(e));
  }
  build_csr(pairs, std::size_t(vertex_count_), vertex_edge_starts_, vertex_edges_);
}

Index MeshTopology::find_edge(std::uint32_t a, std::uint32_t b) const {
  if (Index(a) >= vertex_count_ || Index(b) >= vertex_count_) return -1;
  const Edge key{std::min(a, b), std::max(a, b)};
  for (const std::uint32_t e : vertex_edges(key.v0))
    if (edges_[e] == key) return e;
  return -1;
}

std::vector<std::uint32_t> MeshTopology::boundary_edges() const {
  std::vector<std::uint32_t> out;
  for (Index e = 0; e < edge_count(); ++e)
    if (edge_faces(e).size() == 1) out.push_back(std::uint32_t(e));
  return out;
}

std::vector<std::uint32_t> MeshTopology::non_manifold_edges() const {
  std::vector<std::uint32_t> out;
  for (Index e = 0; e < edge_count(); ++e)
    if (edge_faces(e).size() > 2) out.push_back(std::uint32_t(e));
  return out;
}

std::vector<std::uint32_t> MeshTopology::non_manifold_vertices() const {
  std::vector<std::uint32_t> out;
  std::vector<std::uint32_t> local;
  for (Index v = 0; v < vertex_count_; ++v) {
    const auto faces = vertex_faces(v);
    if (faces.empty()) continue;
    bool bad = false;
    UnionFind uf(faces.size());
    auto local_index = [&](std::uint32_t f) {
      return std::uint32_t(std::lower_bound(faces.begin(), faces.end(), f) - faces.begin());
    };
    for (const std::uint32_t e : vertex_edges(v)) {
      const auto ef = edge_faces(e);
      if (ef.size() > 2) bad = true;
      if (ef.size() == 2) uf.unite(local_index(ef[0]), local_index(ef[1]));
    }
    for (std::uint32_t i = 0; i < faces.size() && !bad; ++i)
      if (uf.find(i) != 0) bad = true;
    if (bad) out.push_back(std::uint32_t(v));
  }
  return out;
}

bool MeshTopology::is_consistently_oriented() const {
  // Direction of each side: +1 if it runs v0 -> v1. Two faces on an edge need opposite signs.
  std::vector<int> sum(edges_.size(), 0);
  for (std::size_t f = 0; f + 1 < face_starts_.size(); ++f) {
    const std::uint32_t b = face_starts_[f], n = face_starts_[f + 1] - b;
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t e = face_edges_[b + k];
      sum[e] += face_vertices_[b + k] == edges_[e].v0 ? 1 : -1;
    }
  }
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const std::size_t n = edge_faces(Index(e)).size();
    if (n == 2 && sum[e] != 0) return false;
  }
  return true;
}

Index MeshTopology::euler_characteristic() const {
  const Index used = vertex_count_ - isolated_vertex_count();
  return used - edge_count() + face_count();
}

Index MeshTopology::component_count() const {
  UnionFind uf{std::size_t(face_count())};
  for (Index e = 0; e < edge_count(); ++e) {
    const auto ef = edge_faces(e);
    for (std::size_t i = 1; i < ef.size(); ++i) uf.unite(ef[0], ef[i]);
  }
  Index n = 0;
  for (Index f = 0; f < face_count(); ++f) n += uf.find(std::uint32_t(f)) == std::uint32_t(f);
  return n;
}

Index MeshTopology::isolated_vertex_count() const {
  Index n = 0;
  for (Index v = 0; v < vertex_count_; ++v) n += vertex_faces(v).empty();
  return n;
}

}  // namespace vc::mesh
