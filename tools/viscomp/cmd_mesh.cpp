// viscomp mesh info|convert|strip: what a mesh file holds, conversion between the mesh
// formats, stripification.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "vc/io/mesh_io.hpp"
#include "vc/mesh/statistics.hpp"
#include "vc/mesh/strips.hpp"
#include "vc/mesh/weld.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::cli::cmd_mesh {
namespace {

struct MeshOptions {
  std::string in, out;
  bool triangulate = false;
  float weld = -1.0f;  // < 0: no welding
};

// A mesh file, or "shape:NAME" for a built-in GLUT shape.
io::MeshFile load(const std::string& path, bool triangulate = false) {
  if (path.starts_with("shape:")) {
    io::MeshFile f;
    f.mesh = shapes::solid_by_name(path.substr(6));
    io::finish_mesh(f, {.triangulate = triangulate});
    return f;
  }
  io::MeshFile f = io::read_mesh(path, {.triangulate = triangulate});
  // What the reader accepted but did not read as written (exporters' quirks).
  for (const std::string& w : f.warnings) std::cerr << "warning: " << w << "\n";
  return f;
}

std::string info(const std::string& path) {
  const io::MeshFile f = load(path);
  // Topology counts shared edges: join the vertices the file splits by texcoord or normal.
  const mesh::WeldResult welded = mesh::weld(f.mesh);
  const mesh::MeshStatistics s = mesh::statistics(welded.mesh);
  auto yn = [](bool b) { return b ? "yes" : "no"; };
  std::string out = fmt::format("file: {}\n", path);
  out += fmt::format("vertices: {}\n", f.mesh.vertex_count());
  out += fmt::format("positions: {}\n", s.vertices);
  out += fmt::format("faces: {}\ntriangles: {}\n", s.faces, s.triangles);
  out += fmt::format("edges: {}\nboundary_edges: {}\n", s.edges, s.boundary_edges);
  out += fmt::format("non_manifold_edges: {}\nnon_manifold_vertices: {}\n", s.non_manifold_edges,
                     s.non_manifold_vertices);
  out += fmt::format("components: {}\neuler_characteristic: {}\n", s.components,
                     s.euler_characteristic);
  out += fmt::format("manifold: {}\nclosed: {}\noriented: {}\n", yn(s.manifold), yn(s.closed),
                     yn(s.oriented));
  out += fmt::format("normals: {}\ntexcoords: {}\ncolours: {}\n",
                     f.normals_computed     ? "computed"
                     : f.mesh.has_normals() ? "file"
                                            : "none",
                     yn(f.mesh.has_texcoords()), yn(f.mesh.has_colours()));
  out += fmt::format("groups: {}\nmaterials: {}\n", f.groups.size(), f.materials.size());
  const auto& b = s.bounds;
  out += fmt::format("bounds: min=({:g}, {:g}, {:g}) max=({:g}, {:g}, {:g})\n", b.min.x, b.min.y,
                     b.min.z, b.max.x, b.max.y, b.max.z);
  out += fmt::format("area: {:.6g}\n", s.area);
  if (s.closed) out += fmt::format("volume: {:.6g}\n", s.volume);
  return out;
}

const bool registered = register_command(
    {"mesh", Chapter::Meshes,
     "Mesh files: info (counts, bounds, manifoldness), convert (OBJ, PLY, STL, OFF), strip",
     "viscomp mesh info model.off   |   viscomp mesh convert in.ply out.obj   |   viscomp mesh "
     "strip shape:teapot",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<MeshOptions>();
       app.require_subcommand(1);
       CLI::App* info_cmd = app.add_subcommand(
           "info",
           "Vertex/face/edge counts, boundary edges, manifoldness, Euler characteristic, "
           "bounds, area and volume");
       info_cmd
           ->add_option("FILE", o->in,
                        "OBJ, PLY, STL or OFF file, or shape:NAME (teapot, sphere, ...)")
           ->required();
       CLI::App* convert_cmd = app.add_subcommand(
           "convert",
           "Convert a mesh file to the format OUT's extension names: .obj (+ .mtl), .ply "
           "(binary), .stl (binary), .off");
       convert_cmd->add_option("IN", o->in, "OBJ, PLY, STL or OFF file, or shape:NAME")->required();
       convert_cmd->add_option("OUT", o->out, "Output .obj, .ply, .stl or .off file")->required();
       convert_cmd->add_flag("--triangulate", o->triangulate, "Split polygons into triangles");
       convert_cmd->add_option("--weld", o->weld, "Merge vertices closer than this distance")
           ->check(CLI::NonNegativeNumber);
       CLI::App* strip_cmd = app.add_subcommand(
           "strip", "Triangle strips: vertex counts as a triangle list and as strips");
       strip_cmd->add_option("FILE", o->in, "OBJ, PLY, STL or OFF file, or shape:NAME")->required();
       return [o, info_cmd, convert_cmd, strip_cmd] {
         if (info_cmd->parsed()) {
           std::cout << info(o->in);
         } else if (convert_cmd->parsed()) {
           std::string ext = std::filesystem::path(o->out).extension().string();
           for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
           if (ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".off")
             throw UsageError("OUT must be an .obj, .ply, .stl or .off file, not '" + o->out + "'");
           io::MeshFile f = load(o->in, o->triangulate);
           if (o->weld >= 0.0f) {
             // Welding renumbers vertices but keeps faces in order, so groups stay valid.
             mesh::WeldResult w =
                 mesh::weld(f.mesh, {.tolerance = o->weld, .compare_attributes = true});
             if (w.removed_faces > 0)
               throw Error(ErrorCode::InvalidArgument, "mesh convert", "--weld",
                           "the tolerance collapses " + std::to_string(w.removed_faces) + " faces");
             f.mesh = std::move(w.mesh);
           }
           io::write_mesh(o->out, f);
           std::cerr << fmt::format("wrote {}: {} vertices, {} faces\n", o->out,
                                    f.mesh.vertex_count(), f.mesh.face_count());
         } else if (strip_cmd->parsed()) {
           const io::MeshFile f = load(o->in, true);
           // Strips share vertices by index: join equal positions first.
           const mesh::TriangleMesh t = mesh::triangulate(mesh::weld(f.mesh).mesh);
           const mesh::Stripification s = mesh::stripify(t);
           std::cout << fmt::format(
               "triangles: {}\nstrips: {}\nvertices_before: {}\nvertices_after: {}\nratio: "
               "{:.3f}\n",
               t.triangle_count(), s.strips.size(), s.vertices_before, s.vertices_after,
               s.vertices_before ? double(s.vertices_after) / double(s.vertices_before) : 0.0);
         }
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_mesh
