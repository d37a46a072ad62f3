#pragma once
// A scene object made from a mesh file: its usemtl groups become material ranges with the
// MTL's colours and its map_Kd textures bound as GL_MODULATE does.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "vc/io/mesh_io.hpp"
#include "vc/scene/scene.hpp"

namespace vc::scene {

// Textures loaded so far, by file, so that materials and objects naming one file share it.
using TextureCache = std::map<std::string, std::shared_ptr<const pipeline::Texture2D>>;

// An image file as an OBJ texture: RGBA8 with mipmaps, its bottom row at t = 0 (OBJ's vt
// (0, 0) is the image's lower-left corner). 16-bit images keep their high bytes. Throws
// vc::Error as io::read_image does.
std::shared_ptr<const pipeline::Texture2D> load_texture(const std::string& path);

// GL's material from an MTL one: Ns (0–1000) scaled to GL's 0–128, d as the diffuse alpha, and
// map_Kd (found with io::find_texture relative to the material's MTL file) as the texture. A
// map that names no file or a file that does not read is a warning ("read_mtl: FILE: ...")
// and leaves the material untextured.
Material material_from_mtl(const io::Material& m, std::vector<std::string>& warnings,
                           TextureCache& cache);

// The mesh with one material range per group that names a material of the file.
Object mesh_object(io::MeshFile file, std::vector<std::string>& warnings, TextureCache& cache);

}  // namespace vc::scene
