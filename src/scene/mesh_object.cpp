#include "vc/scene/mesh_object.hpp"

#include <algorithm>
#include <filesystem>

#include "vc/core/error.hpp"
#include "vc/io/image_io.hpp"

namespace vc::scene {

using math::Vec2;
using math::Vec4;

namespace {

// Pixel (x, y) of an image with 1 to 4 channels as RGBA8, as glTexImage2D expands
// GL_LUMINANCE (grey to r = g = b) and GL_LUMINANCE_ALPHA.
template <class T>
void to_rgba8(const Image<T>& img, std::vector<u8>& out) {
  const Index w = img.width(), h = img.height();
  const int c = img.channels();
  out.resize(std::size_t(w * h) * 4);
  auto byte = [](T v) { return sizeof(T) == 1 ? u8(v) : u8(v >> 8); };
  for (Index y = 0; y < h; ++y) {
    u8* row = out.data() + std::size_t((h - 1 - y) * w) * 4;  // bottom row first
    for (Index x = 0; x < w; ++x) {
      u8* p = row + x * 4;
      const u8 first = byte(img.at(x, y, 0));
      p[0] = first;
      p[1] = c >= 3 ? byte(img.at(x, y, 1)) : first;
      p[2] = c >= 3 ? byte(img.at(x, y, 2)) : first;
      p[3] = c == 4 ? byte(img.at(x, y, 3)) : c == 2 ? byte(img.at(x, y, 1)) : u8(255);
    }
  }
}

}  // namespace

std::shared_ptr<const pipeline::Texture2D> load_texture(const std::string& path) {
  const AnyImage img = io::read_image(path);
  std::vector<u8> texels;
  if (img.holds<u8>())
    to_rgba8(img.get<u8>(), texels);
  else if (img.holds<u16>())
    to_rgba8(img.get<u16>(), texels);
  else
    throw Error(ErrorCode::Unsupported, "load_texture", path, "not an 8- or 16-bit image");
  auto t = std::make_shared<pipeline::Texture2D>(pipeline::TextureFormat::RGBA8, img.width(),
                                                 img.height());
  t->set_level(0, texels.data(), texels.size());
  t->generate_mipmaps();
  return t;
}

Material material_from_mtl(const io::Material& m, std::vector<std::string>& warnings,
                           TextureCache& cache) {
  Material g;
  g.ambient = Vec4(m.ambient, 1.f);
  g.diffuse = Vec4(m.diffuse, m.opacity);
  g.specular = Vec4(m.specular, 1.f);
  g.emission = Vec4(m.emission, 1.f);
  // MTL's Ns runs 0–1000, GL's shininess 0–128.
  g.shininess = std::clamp(m.shininess * 0.128f, 0.f, 128.f);
  const io::TextureMap& map = m.diffuse_map;
  if (map.empty()) return g;
  const std::string where = m.library.empty() ? "material '" + m.name + "'" : m.library;
  const std::string dir =
      m.library.empty() ? std::string() : std::filesystem::path(m.library).parent_path().string();
  const std::string file = io::find_texture(dir, map.path);
  if (file.empty()) {
    warnings.push_back("read_mtl: " + where + ": texture '" + map.path + "' not found: material '" +
                       m.name + "' drawn untextured");
    return g;
  }
  auto it = cache.find(file);
  if (it == cache.end()) {
    std::shared_ptr<const pipeline::Texture2D> t;
    try {
      t = load_texture(file);
    } catch (const Error& e) {
      warnings.push_back(std::string(e.what()) + ": material '" + m.name + "' drawn untextured");
    }
    it = cache.emplace(file, std::move(t)).first;  // a failure is remembered too
  }
  g.texture = it->second;
  g.texture_scale = Vec2(map.scale.x, map.scale.y);
  g.texture_offset = Vec2(map.offset.x, map.offset.y);
  g.texture_clamp = map.clamp;
  return g;
}

Object mesh_object(io::MeshFile file, std::vector<std::string>& warnings, TextureCache& cache) {
  Object o;
  o.mesh = std::move(file.mesh);
  std::vector<Material> converted(file.materials.size());
  std::vector<bool> done(file.materials.size(), false);
  for (const io::MeshGroup& g : file.groups) {
    if (g.material.empty()) continue;
    for (std::size_t i = 0; i < file.materials.size(); ++i)
      if (file.materials[i].name == g.material) {
        if (!done[i]) converted[i] = material_from_mtl(file.materials[i], warnings, cache);
        done[i] = true;
        o.ranges.push_back({g.first_face, g.face_count, converted[i]});
        break;
      }
  }
  return o;
}

}  // namespace vc::scene
