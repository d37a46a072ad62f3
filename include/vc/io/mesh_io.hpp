#pragma once
// Mesh files: Wavefront OBJ + MTL, PLY, STL and OFF, read and written.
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
// Ke, Ns, d, Tr, illum, map_Kd, map_Ka, map_Ks, map_d, map_Bump/bump with their -o -s -clamp
// -bm options, and the common `norm` extension); PLY as Turk's 1994 spec (ascii,
// binary_little_endian, binary_big_endian; element vertex with x y z [nx ny nz]
// [red green blue [alpha]] [u v | s t | texture_u texture_v], element face with a list
// vertex_indices or vertex_index, other elements skipped); STL as 3D Systems' 1989 spec (ASCII
// "solid ... endsolid", or binary: 80-byte header, uint32 count, 50 bytes a triangle); OFF as
// Geomview's manual ([ST][C][N][4]OFF, the keyword optional; vertex normals, colours and
// texture coordinates; face colours; see read_off). STL's triangle soup is welded on exact
// position equality.
//
// Exporters' quirks that the common readers (assimp, Blender, MeshLab) accept are accepted
// with a warning in MeshFile::warnings naming the file and line: unknown PLY header lines
// (Blender 2.4x and assimp 3.0 wrote "Created by ..." without `comment`), unknown MTL
// statements, an MTL `newmtl` without a name, OFF counts glued to the keyword ("OFF1234 56 0",
// as some ModelNet files have). Everything else that is wrong is an error.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vc/mesh/mesh.hpp"

namespace vc::io {

// An MTL texture map statement: the file and the options that change how it is applied
// (MTL appendix B2, "Options for texture map statements"). Texture coordinates are mapped as
// st' = st * scale + offset (-s, -o; their w components are kept but unused by 2D maps).
struct TextureMap {
  std::string path;  // as written in the file, relative to the MTL's folder ("" = no map)
  math::Vec3 offset{0.0f}, scale{1.0f};
  bool clamp = false;            // -clamp on: coordinates clamped to [0, 1], no repeat
  float bump_multiplier = 1.0f;  // -bm, for bump maps
  char channel = 0;              // -imfchan r|g|b|m|l|z, 0 when not given
  bool empty() const { return path.empty(); }
};

// An MTL material; defaults are MTL's (and OpenGL's: ambient 0.2, diffuse 0.8).
struct Material {
  std::string name;
  math::Vec3 ambient{0.2f}, diffuse{0.8f}, specular{0.0f}, emission{0.0f};  // Ka Kd Ks Ke
  float shininess = 0.0f;                             // Ns, the Phong exponent in [0, 1000]
  float opacity = 1.0f;                               // d, or 1 - Tr
  int illum = 2;                                      // MTL illumination model
  TextureMap diffuse_map, ambient_map, specular_map;  // map_Kd, map_Ka, map_Ks
  TextureMap alpha_map;                               // map_d
  TextureMap bump_map;                                // map_Bump, bump: a height field
  TextureMap normal_map;                              // norm: a tangent-space normal map
  std::string library;  // the MTL file it was read from (its maps are relative to its folder)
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
  // What was accepted but not read as written ("file:line: reason"), for a caller to show.
  std::vector<std::string> warnings;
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
// Warnings (unknown statements, a nameless newmtl) are appended to `warnings` when given.
std::vector<Material> decode_mtl(std::string_view text, std::string_view name,
                                 std::vector<std::string>* warnings = nullptr);

// The file a texture map names: `written` relative to `directory` (the MTL's folder) unless
// absolute, with `\` read as `/` (files made on Windows), and when that does not exist, each
// component matched case-insensitively ("Wood.JPG" for wood.jpg). Empty when nothing matches.
std::string find_texture(const std::string& directory, std::string_view written);

// Writes OBJ text: v (with colours when the mesh has them), vt, vn, f as v/vt/vn with
// 1-based indices, o/g/usemtl at group starts, floats in shortest round-trip form, so reading
// the text back gives the same faces with bit-identical attributes. `mtllib` (if not empty)
// is written as the material library line.
std::string encode_obj(const MeshFile& file, std::string_view mtllib = {});
std::string encode_mtl(std::span<const Material> materials);
// Writes path atomically; when the file has materials, also <path without .obj>.mtl beside it.
void write_obj(const std::string& path, const MeshFile& file);

// PLY, STL and OFF from bytes or from a file.
MeshFile decode_ply(std::span<const std::byte> data, std::string_view name,
                    const MeshReadOptions& options = {});
MeshFile read_ply(const std::string& path, const MeshReadOptions& options = {});
MeshFile decode_stl(std::span<const std::byte> data, std::string_view name,
                    const MeshReadOptions& options = {});
MeshFile read_stl(const std::string& path, const MeshReadOptions& options = {});
// OFF: the keyword [ST][C][N][4][n]OFF (optional, as Geomview's manual says; nOFF only with
// dimension 3), "NVertices NFaces NEdges" (NEdges not used), one vertex a line — x y z [w]
// [nx ny nz] [r g b [a]] [s t] in that order for the prefixes given —, then one face a line:
// "n v1 ... vn [colour]". Colours are 3 or 4 integers 0..255 or 3 or 4 numbers 0..1 (Geomview's
// rule); a face colour becomes the colour of the face's corners (vertices are split where faces
// of different colours meet); a single colour-map index is ignored (the map is Geomview's
// own). Faces of one or two vertices (Geomview's points and lines) and faces whose corners
// collapse to fewer than three distinct vertices are skipped with a warning. 4OFF positions
// are divided by w. Binary OFF is Unsupported.
MeshFile decode_off(std::string_view text, std::string_view name,
                    const MeshReadOptions& options = {});
MeshFile read_off(const std::string& path, const MeshReadOptions& options = {});

// Writers: PLY binary little-endian (or ASCII) with x y z [nx ny nz] [u v]
// [red green blue alpha as uchar] and uint vertex_indices; STL binary (fan-triangulated
// faces, facet normals from the triangles); OFF as [ST][C][N]OFF with colours as numbers in
// [0, 1] written with a decimal point (so that no reader takes them for 0..255). Floats in
// shortest round-trip form in the text formats. Groups and materials are not kept by these.
std::vector<std::byte> encode_ply(const MeshFile& file, bool ascii = false);
std::vector<std::byte> encode_stl(const MeshFile& file);
std::string encode_off(const MeshFile& file);

// By extension (.obj, .ply, .stl, .off, case-insensitive); others are Unsupported.
MeshFile read_mesh(const std::string& path, const MeshReadOptions& options = {});
// Writes path atomically in the format its extension names (OBJ also writes its MTL).
void write_mesh(const std::string& path, const MeshFile& file);
// The shared last step of the readers: drops nothing, computes normals when missing and
// asked for, fan-triangulates when asked for (keeping the groups' face ranges right).
void finish_mesh(MeshFile& file, const MeshReadOptions& options);

}  // namespace vc::io
