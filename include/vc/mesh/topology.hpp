#pragma once
// Vertex, edge and face lists with adjacency (the course's "mesh data structure": a vertex
// list, an edge list indexing the vertices, a face list indexing the edges), built once from
// a polygon mesh and then queried in O(1) per answer.
//
// Edges are undirected and unique: edge e joins edges()[e].v0 < edges()[e].v1. Side k of face
// f runs from face[k] to face[k+1] (cyclically) and is edge face_edges(f)[k]. Adjacency lists
// are sorted by index. Memory is O(V + E + F) in compressed (CSR) arrays.

#include <cstdint>
#include <span>
#include <vector>

#include "vc/mesh/mesh.hpp"

namespace vc::mesh {

struct Edge {
  std::uint32_t v0 = 0, v1 = 0;  // v0 < v1
  bool operator==(const Edge&) const = default;
};

class MeshTopology {
 public:
  // Throws InvalidArgument if the mesh is invalid (see validate) or a face repeats a vertex
  // on consecutive corners (a zero-length side).
  explicit MeshTopology(const PolygonMesh& mesh);

  Index vertex_count() const { return vertex_count_; }
  Index edge_count() const { return Index(edges_.size()); }
  Index face_count() const { return Index(face_starts_.size()) - 1; }
  std::span<const Edge> edges() const { return edges_; }

  std::span<const std::uint32_t> face_edges(Index f) const {
    return span_of(face_edges_, face_starts_, f);
  }
  std::span<const std::uint32_t> edge_faces(Index e) const {
    return span_of(edge_faces_, edge_face_starts_, e);
  }
  std::span<const std::uint32_t> vertex_faces(Index v) const {
    return span_of(vertex_faces_, vertex_face_starts_, v);
  }
  std::span<const std::uint32_t> vertex_edges(Index v) const {
    return span_of(vertex_edges_, vertex_edge_starts_, v);
  }
  // The edge joining a and b, or -1.
  Index find_edge(std::uint32_t a, std::uint32_t b) const;

  // Edges with exactly one face.
  std::vector<std::uint32_t> boundary_edges() const;
  // Edges with more than two faces.
  std::vector<std::uint32_t> non_manifold_edges() const;
  // Vertices used by faces whose faces do not form one fan (two cones touching at a point,
  // or a vertex on a non-manifold edge).
  std::vector<std::uint32_t> non_manifold_vertices() const;
  // Every edge has one or two faces and every vertex one fan: a 2-manifold, possibly with
  // boundary.
  bool is_manifold() const {
    return non_manifold_edges().empty() && non_manifold_vertices().empty();
  }
  // Manifold without boundary.
  bool is_closed() const { return is_manifold() && boundary_edges().empty(); }
  // Every edge with two faces is traversed in opposite directions by them (normals agree).
  bool is_consistently_oriented() const;
  // V - E + F over the vertices used by some face (2 for a sphere-like closed surface).
  Index euler_characteristic() const;
  // Connected components of faces joined by edges.
  Index component_count() const;
  // Vertices not used by any face.
  Index isolated_vertex_count() const;

 private:
  static std::span<const std::uint32_t> span_of(const std::vector<std::uint32_t>& data,
                                                const std::vector<std::uint32_t>& starts, Index i) {
    return {data.data() + starts[std::size_t(i)], data.data() + starts[std::size_t(i) + 1]};
  }

  Index vertex_count_ = 0;
  std::vector<Edge> edges_;
  std::vector<std::uint32_t> face_starts_, face_edges_;
  std::vector<std::uint32_t> edge_face_starts_, edge_faces_;
  std::vector<std::uint32_t> vertex_face_starts_, vertex_faces_;
  std::vector<std::uint32_t> vertex_edge_starts_, vertex_edges_;
  std::vector<std::uint32_t> face_vertices_;  // the mesh's indices (for orientation checks)
};

}  // namespace vc::mesh
