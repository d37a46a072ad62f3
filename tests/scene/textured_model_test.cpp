// A textured OBJ as exporters write it: map_Kd found relative to its MTL (with `\` separators
// and a name in another case), bound with GL_MODULATE, OBJ's vt (0, 0) at the image's
// lower-left corner; a missing texture is a warning and an untextured object.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "vc/io/image_io.hpp"
#include "vc/io/mesh_io.hpp"
#include "vc/scene/mesh_object.hpp"
#include "vc/scene/renderer.hpp"

namespace vc::scene::textured_test {
namespace {

namespace fs = std::filesystem;
using math::Vec3;

struct ModelDir {
  fs::path path;
  ModelDir() {
    path = fs::temp_directory_path() /
           ("vc_textured_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(path / "mats" / "Tex");
  }
  ~ModelDir() { fs::remove_all(path); }
  void write(const std::string& name, std::string_view text) const {
    std::ofstream(path / name, std::ios::binary) << text;
  }
};

// A 4×4 image of four 2×2 quadrants: top-left red, top-right green, bottom-left blue,
// bottom-right white (rows top first, as in the file).
Image<u8> quadrants() {
  Image<u8> im(4, 4, 3);
  for (Index y = 0; y < 4; ++y)
    for (Index x = 0; x < 4; ++x) {
      const bool right = x >= 2, bottom = y >= 2;
      const u8 rgb[3] = {u8(!bottom && !right ? 255
                            : bottom && right ? 255
                                              : 0),
                         u8(!bottom && right  ? 255
                            : bottom && right ? 255
                                              : 0),
                         u8(bottom ? 255 : 0)};
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = rgb[c];
    }
  return im;
}

// The quad (-1, -1)..(1, 1) with vt (0, 0)..(1, 1), drawn unlit by an orthographic camera of
// half-height 2 into 64×64: it covers pixels 16..47, each texel quadrant 16×16 pixels.
Image<u8> render_model(const std::string& obj, std::vector<std::string>& warnings) {
  io::MeshFile file = io::read_obj(obj);
  TextureCache cache;
  Scene s;
  s.objects.push_back(mesh_object(std::move(file), warnings, cache));
  s.camera.eye = Vec3(0, 0, 10);
  s.camera.center = Vec3(0, 0, 0);
  s.camera.ortho_half_height = 2.f;
  RenderOptions o;
  o.width = o.height = 64;
  o.lighting = false;
  return render(s, o);
}

constexpr std::string_view kQuad =
    "mtllib mats/m.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl tex\nf 1/1 2/2 3/3 4/4\n";

void expect_rgb(const Image<u8>& im, Index x, Index y, int r, int g, int b) {
  SCOPED_TRACE(testing::Message() << "pixel " << x << "," << y);
  EXPECT_EQ(im.at(x, y, 0), r);
  EXPECT_EQ(im.at(x, y, 1), g);
  EXPECT_EQ(im.at(x, y, 2), b);
}

TEST(TexturedModel, MapKdModulatesTheDiffuseColourWithTheImageUpright) {
  ModelDir dir;
  io::write_image<u8>((dir.path / "mats" / "Tex" / "Quads.png").string(), quadrants().view());
  // Written on Windows: a backslash, and the case of neither the folder nor the file.
  dir.write("mats/m.mtl", "newmtl tex\nKd 1 0.5 1\nmap_Kd tex\\quads.PNG\n");
  dir.write("m.obj", kQuad);
  std::vector<std::string> warnings;
  const Image<u8> im = render_model((dir.path / "m.obj").string(), warnings);
  EXPECT_TRUE(warnings.empty()) << warnings[0];
  // The texel times Kd (GL_MODULATE), quadrant by quadrant as the image shows them; inside
  // each quadrant the bilinear neighbours are of the same colour, so the values are exact.
  for (const Index off : {20, 27}) {
    expect_rgb(im, off, off, 255, 0, 0);                // top left: red
    expect_rgb(im, off + 16, off, 0, 128, 0);           // top right: green × 0.5
    expect_rgb(im, off, off + 16, 0, 0, 255);           // bottom left: blue
    expect_rgb(im, off + 16, off + 16, 255, 128, 255);  // bottom right: white × Kd
  }
  expect_rgb(im, 8, 8, 0, 0, 0);  // outside the quad: the background
}

TEST(TexturedModel, MissingTextureIsAWarningAndAnUntexturedObject) {
  ModelDir dir;
  dir.write("mats/m.mtl", "newmtl tex\nKd 1 0.5 1\nmap_Kd -s 2 2 1 nowhere.png\n");
  dir.write("m.obj", kQuad);
  std::vector<std::string> warnings;
  const Image<u8> im = render_model((dir.path / "m.obj").string(), warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("m.mtl: texture 'nowhere.png' not found"), std::string::npos)
      << warnings[0];
  for (const Index p : {20, 36}) expect_rgb(im, p, p, 255, 128, 255);  // Kd alone
  // A file that is there but is no image: a warning naming it, once for all its materials.
  dir.write("mats/bad.png", "not a png");
  dir.write("mats/m.mtl", "newmtl tex\nmap_Kd bad.png\nnewmtl two\nmap_Kd bad.png\n");
  dir.write("m.obj", std::string(kQuad) + "usemtl two\nf 1/1 2/2 3/3\n");
  warnings.clear();
  render_model((dir.path / "m.obj").string(), warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("bad.png"), std::string::npos) << warnings[0];
}

TEST(TexturedModel, FindTextureResolvesAsExportersWrite) {
  ModelDir dir;
  dir.write("mats/Tex/A b.jpg", "x");
  const std::string mats = (dir.path / "mats").string();
  EXPECT_EQ(fs::path(io::find_texture(mats, "Tex/A b.jpg")), dir.path / "mats/Tex/A b.jpg");
  EXPECT_EQ(fs::path(io::find_texture(mats, "tex\\a B.JPG")), dir.path / "mats/Tex/A b.jpg");
  EXPECT_EQ(fs::path(io::find_texture("/", (dir.path / "MATS/tex/a b.jpg").string())),
            dir.path / "mats/Tex/A b.jpg");
  EXPECT_EQ(io::find_texture(mats, "Tex/none.jpg"), "");
  EXPECT_EQ(io::find_texture(mats, "Tex"), "");  // a folder is not a texture
}

}  // namespace
}  // namespace vc::scene::textured_test
