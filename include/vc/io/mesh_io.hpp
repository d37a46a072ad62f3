#pragma once
// Mesh files: Wavefront OBJ + MTL (read and write), PLY and STL (read).
//
// Every reader returns a MeshFile: an indexed PolygonMesh (one vertex per distinct combination
// of the file's position, texcoord and normal indices, in order of first use), its groups and
// materials. Broken input throws vc::Error(BadFormat) whose subject is "file:line" (PLY/STL
// binary: the byte offset), e.g. "read_obj: argument 'cube.obj:12': face index 9 is out of
// range (8 vertices)". Counts claimed by a header are checked against the bytes that remain
// before anything is reserved, and the whole file against MeshReadOptions::limit_bytes, so no
// file makes a reader allocate more than a small multiple of its own size.
//
// Formats: OBJ as in Wavefront's "Advanced Visualizer" appendix B (v, vt, vn, f, o, g, usemtl,
// mtllib; `\` continues a line, '#' starts a comment, CRLF and a missing last newline are
// accepted; "v x y z r g b" carries a vertex colour); MTL as its appendix (newmtl, Ka, Kd, Ks,
// Ke, Ns, d, Tr, illum, map_Kd, map_Ka, map_Ks, map_Bump/bump); PLY as Turk's 1994 spec
// (ascii, binary_little_endian, binary_big_endian; element vertex with x y z [nx ny nz]
// [red green blue [alpha]] [u v | s t | texture_u texture_v], element face with a list
// vertex_indices or vertex_index, other elements skipped); STL as 3D Systems' 1989 spec (ASCII
// "solid ... endsolid", or binary: 80-byte header, uint32 count, 50 bytes a triangle). STL's
// triangle soup is welded on exact position equality.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vc/mesh/mesh.hpp"

namespace vc::io {

// An MTL material; defaults are MTL's (and OpenGL's: ambient 0.2, diffuse 0.8).
struct Material {
  std::string name;
  math::Vec3 ambient{0.2f}, diffuse{0.8f}, specular{0.0f}, emission{0.0f};  // Ka Kd Ks Ke
  float shininess = 0.0f;  // Ns, the Phong exponent in [0, 1000]
  float opacity = 1.0f;    // d, or 1 - Tr
  int illum = 2;           // MTL illumination model
  std::string diffuse_map, ambient_map, specular_map, bump_map;  // paths as written in the file
};

// A run of consecutive faces with one object name, group name and material.
struct MeshGroup {
  std::string object, group, material;
  Index first_face = 0, face_count = 0;
};

struct MeshFile {
  mesh::PolygonMesh mesh;
  std::vector<MeshGroup> groups;  // cover all faces in order (empty names when the file has none)
  std::vector<Material> materials;
  std::vector<std::string> material_libraries;  // mtllib names as written
  bool normals_computed = false;                // the file had no normals: they were computed
};

struct MeshReadOptions {
  // Split every polygon into a fan of triangles (exact for the convex faces files hold).
  bool triangulate = false;
  // Compute smooth normals (angle-weighted, see mesh::with_smooth_normals) for files without
  // them, sharp across edges whose faces meet at more than crease_angle_rad.
  bool compute_missing_normals = true;
  float crease_angle_rad = 1.0471976f;  // 60 degrees
  // OBJ: read the mtllib files (relative to the OBJ's folder); a missing one is an error.
  bool load_materials = true;
  std::size_t limit_bytes = std::size_t(1) << 30;
};

// OBJ. `name` names the data in messages; `base_dir` is where mtllib paths are resolved
// ("" = no material files are read, whatever the options).
MeshFile read_obj(const std::string& path, const MeshReadOptions& options = {});
MeshFile decode_obj(std::string_view text, std::string_view name, const std::string& base_dir,
                    const MeshReadOptions& options = {});
std::vector<Material> decode_mtl(std::string_view text, std::string_view name);

// Writes OBJ text: v (with colours when the mesh has them), vt, vn, f as v/vt/vn with
// 1-based indices, o/g/usemtl at group starts, floats in shortest round-trip form, so reading
// the text back gives the same faces with bit-identical attributes. `mtllib` (if not empty)
// is written as the material library line.
std::string encode_obj(const MeshFile& file, std::string_view mtllib = {});
std::string encode_mtl(std::span<const Material> materials);
// Writes path atomically; when the file has materials, also <path without .obj>.mtl beside it.
void write_obj(const std::string& path, const MeshFile& file);

// PLY and STL from bytes or from a file.
MeshFile decode_ply(std::span<const std::byte> data, std::string_view name,
                    const MeshReadOptions& options = {});
MeshFile read_ply(const std::string& path, const MeshReadOptions& options = {});
MeshFile decode_stl(std::span<const std::byte> data, std::string_view name,
                    const MeshReadOptions& options = {});
MeshFile read_stl(const std::string& path, const MeshReadOptions& options = {});

// By extension (.obj, .ply, .stl, case-insensitive); others are Unsupported.
MeshFile read_mesh(const std::string& path, const MeshReadOptions& options = {});
// The shared last step of the readers: drops nothing, computes normals when missing and
// asked for, fan-triangulates when asked for (keeping the groups' face ranges right).
void finish_mesh(MeshFile& file, const MeshReadOptions& options);

}  // namespace vc::io
