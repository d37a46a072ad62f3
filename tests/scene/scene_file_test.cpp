// Scene files: every key's meaning, GL's defaults where a key is absent, transform steps in
// glTranslate/glRotate/glScale order, OBJ materials, and errors that name the file and the
// JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "vc/core/error.hpp"
#include "vc/math/transform.hpp"
#include "vc/scene/scene_file.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::scene {
namespace {

using math::Mat4;
using math::Vec3;
using math::Vec4;

SceneFile parse(const std::string& text) {
  return parse_scene(text, "test.json", ".");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::BadFormat);
    return e.what();
  }
  ADD_FAILURE() << "no error for " << text;
  return {};
}

TEST(SceneFile, DefaultsAreOpenGLs) {
  const SceneFile f = parse(R"({"objects": [{"shape": "cube"}]})");
  const Scene& s = f.scene;
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "cube");
  EXPECT_EQ(s.objects[0].mesh.face_count(), shapes::solid_by_name("cube").face_count());
  const Material& m = s.objects[0].material;
  EXPECT_EQ(m.ambient, Vec4(0.2f, 0.2f, 0.2f, 1.f));  // GL_AMBIENT default
  EXPECT_EQ(m.diffuse, Vec4(0.8f, 0.8f, 0.8f, 1.f));  // GL_DIFFUSE default
  EXPECT_EQ(m.specular, Vec4(0.f, 0.f, 0.f, 1.f));
  EXPECT_EQ(m.shininess, 0.f);
  EXPECT_EQ(s.global_ambient, Vec4(0.2f, 0.2f, 0.2f, 1.f));
  EXPECT_TRUE(s.lights.empty());
  EXPECT_FALSE(s.camera.eye.has_value());
  EXPECT_EQ(s.camera.fov_deg, 45.f);
  EXPECT_EQ(f.options.width, 800);
  EXPECT_EQ(f.options.height, 600);
  EXPECT_EQ(f.options.shading, gl::ShadeModel::Smooth);
  EXPECT_EQ(s.objects[0].transform, Mat4::identity());
}

TEST(SceneFile, EveryKey) {
  const SceneFile f = parse(R"({
    "camera": {"eye": [1, 2, 3], "center": [0, 1, 0], "up": [0, 0, 1], "fov": 30,
               "near": 0.5, "far": 50, "ortho": 2.5},
    "background": [0.1, 0.2, 0.3], "global_ambient": [0, 0, 0.5, 1],
    "render": {"size": [64, 32], "shading": "blinn", "samples": 9, "lighting": false,
               "wireframe": true, "cull": false},
    "lights": [{"position": [1, 2, 3, 1], "ambient": [0.1, 0.1, 0.1], "diffuse": [1, 0, 0],
                "specular": [0, 1, 0], "spot_direction": [0, -1, 0], "spot_cutoff": 30,
                "spot_exponent": 8, "attenuation": [1, 0.5, 0.25]},
               {"colour": [0.5, 0.5, 1]}],
    "objects": [{"name": "ball", "shape": "sphere",
                 "material": {"ambient": [0.1, 0.2, 0.3], "diffuse": [0.4, 0.5, 0.6, 0.5],
                              "specular": [1, 1, 1], "emission": [0, 0.1, 0], "shininess": 64}}]
  })");
  const Scene& s = f.scene;
  EXPECT_EQ(*s.camera.eye, Vec3(1, 2, 3));
  EXPECT_EQ(*s.camera.center, Vec3(0, 1, 0));
  EXPECT_EQ(*s.camera.up, Vec3(0, 0, 1));
  EXPECT_EQ(s.camera.fov_deg, 30.f);
  EXPECT_EQ(*s.camera.near, 0.5f);
  EXPECT_EQ(*s.camera.far, 50.f);
  EXPECT_EQ(*s.camera.ortho_half_height, 2.5f);
  EXPECT_EQ(s.background, Vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(s.global_ambient, Vec4(0, 0, 0.5f, 1));
  EXPECT_EQ(f.options.width, 64);
  EXPECT_EQ(f.options.height, 32);
  EXPECT_EQ(f.options.shading, gl::ShadeModel::BlinnPhong);
  EXPECT_EQ(f.options.samples, 9);
  EXPECT_FALSE(f.options.lighting);
  EXPECT_TRUE(f.options.wireframe);
  EXPECT_FALSE(f.options.cull);
  ASSERT_EQ(s.lights.size(), 2u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.position, Vec4(1, 2, 3, 1));
  EXPECT_EQ(l.ambient, Vec4(0.1f, 0.1f, 0.1f, 1));
  EXPECT_EQ(l.diffuse, Vec4(1, 0, 0, 1));
  EXPECT_EQ(l.specular, Vec4(0, 1, 0, 1));
  EXPECT_EQ(l.spot_direction, Vec3(0, -1, 0));
  EXPECT_EQ(l.spot_cutoff_deg, 30.f);
  EXPECT_EQ(l.spot_exponent, 8.f);
  EXPECT_EQ(l.linear_attenuation, 0.5f);
  EXPECT_EQ(l.quadratic_attenuation, 0.25f);
  // "colour" sets diffuse and specular; the position keeps GL's (0, 0, 1, 0).
  EXPECT_EQ(s.lights[1].diffuse, Vec4(0.5f, 0.5f, 1, 1));
  EXPECT_EQ(s.lights[1].specular, Vec4(0.5f, 0.5f, 1, 1));
  EXPECT_EQ(s.lights[1].position, Vec4(0, 0, 1, 0));
  const Material& m = s.objects[0].material;
  EXPECT_EQ(s.objects[0].name, "ball");
  EXPECT_EQ(m.ambient, Vec4(0.1f, 0.2f, 0.3f, 1));
  EXPECT_EQ(m.diffuse, Vec4(0.4f, 0.5f, 0.6f, 0.5f));
  EXPECT_EQ(m.emission, Vec4(0, 0.1f, 0, 1));
  EXPECT_EQ(m.shininess, 64.f);
}

TEST(SceneFile, TransformStepsMultiplyInCallOrder) {
  const SceneFile f = parse(R"({"objects": [{"shape": "cube", "transform": [
      {"translate": [1, 2, 3]}, {"rotate": [90, 0, 0, 1]}, {"scale": [2, 3, 4]}, {"scale": 0.5},
      {"matrix": [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  7, 8, 9, 1]}]}]})");
  // glTranslate, glRotate, glScale, glScale, glMultMatrix: M = T R S S' X.
  const Mat4 want = math::translate(Vec3(1, 2, 3)) *
                    math::rotate(90.f * 3.14159265358979f / 180.f, Vec3(0, 0, 1)) *
                    math::scale(Vec3(2, 3, 4)) * math::scale(Vec3(0.5f)) *
                    math::translate(Vec3(7, 8, 9));  // the column-major matrix is a translation
  const Mat4& got = f.scene.objects[0].transform;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(got(r, c), want(r, c)) << r << "," << c;
}

TEST(SceneFile, ObjMaterialsBecomeRangesUnlessAMaterialIsGiven) {
  const auto dir = std::filesystem::temp_directory_path() / "vc_scene_file_test";
  std::filesystem::create_directories(dir / "m");
  std::ofstream(dir / "m" / "two.mtl") << "newmtl red\nKd 1 0 0\nNs 500\nnewmtl green\nKd 0 1 0\n";
  std::ofstream(dir / "m" / "two.obj") << "mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                          "usemtl red\nf 1 2 3\nusemtl green\nf 2 4 3\n";
  std::ofstream(dir / "s.json") << R"({"objects": [{"mesh": "m/two.obj"},
                                     {"mesh": "m/two.obj", "material": {"diffuse": [0, 0, 1]}}]})";
  const SceneFile f = read_scene((dir / "s.json").string());
  ASSERT_EQ(f.scene.objects.size(), 2u);
  const Object& a = f.scene.objects[0];
  EXPECT_EQ(a.name, "two");
  ASSERT_EQ(a.ranges.size(), 2u);
  EXPECT_EQ(a.ranges[0].first_face, 0);
  EXPECT_EQ(a.ranges[0].material.diffuse, Vec4(1, 0, 0, 1));
  EXPECT_FLOAT_EQ(a.ranges[0].material.shininess, 64.f);  // Ns 500 of 1000 -> 64 of 128
  EXPECT_EQ(a.ranges[1].first_face, 1);
  EXPECT_EQ(a.ranges[1].material.diffuse, Vec4(0, 1, 0, 1));
  EXPECT_TRUE(f.scene.objects[1].ranges.empty());
  EXPECT_EQ(f.scene.objects[1].material.diffuse, Vec4(0, 0, 1, 1));
  std::filesystem::remove_all(dir);
}

TEST(SceneFile, ErrorsNameTheFileAndThePath) {
  struct Case {
    const char* json;
    const char* says;
  };
  const Case cases[] = {
      {R"({"objects": [)", "not valid JSON"},
      {R"([1, 2])", "expected an object"},
      {R"({"objects": [{"shape": "cube", "material": {"shininess": 2e476}}]})",
       "not valid JSON"},  // a number beyond double's range (found by fuzz_scene)
      {R"({})", "missing key \"objects\""},
      {R"({"objects": []})", "objects: expected a non-empty array"},
      {R"({"objects": [{"shape": "cube", "materail": {}}]})", "objects[0].materail: unknown key"},
      {R"({"objects": [{"shape": "blob"}]})", "objects[0].shape: 'blob' is not a shape"},
      {R"({"objects": [{}]})", "objects[0]: needs exactly one of shape or mesh"},
      {R"({"objects": [{"shape": "cube", "mesh": "a.obj"}]})", "needs exactly one"},
      {R"({"objects": [{"shape": "cube", "material": {"diffuse": [1, 0]}}]})",
       "objects[0].material.diffuse: expected 3 or 4 numbers"},
      {R"({"objects": [{"shape": "cube", "material": {"diffuse": [2, 0, 0]}}]})",
       "must be in [0, 1]"},
      {R"({"objects": [{"shape": "cube", "material": {"shininess": 129}}]})",
       "objects[0].material.shininess: must be in [0, 128]"},
      {R"({"objects": [{"shape": "cube", "transform": [{"rotate": [10, 0, 0, 0]}]}]})",
       "objects[0].transform[0].rotate: the axis must not be zero"},
      {R"({"objects": [{"shape": "cube", "transform": [{"shear": 1}]}]})",
       "unknown transform step"},
      {R"({"objects": [{"shape": "cube", "transform": [{"scale": 1, "translate": [0, 0, 0]}]}]})",
       "objects[0].transform[0]: expected one of"},
      {R"({"camera": {"fov": 180}, "objects": [{"shape": "cube"}]})",
       "camera.fov: must be in (0, 180)"},
      {R"({"camera": {"near": 2, "far": 1}, "objects": [{"shape": "cube"}]})", "camera.far"},
      {R"({"camera": {"eye": [1, "a", 3]}, "objects": [{"shape": "cube"}]})",
       "camera.eye[1]: expected a number"},
      {R"({"camera": {"eye": [1, 1e300, 3]}, "objects": [{"shape": "cube"}]})", "finite float"},
      {R"({"render": {"size": [0, 10]}, "objects": [{"shape": "cube"}]})", "render.size"},
      {R"({"render": {"size": [10.5, 10]}, "objects": [{"shape": "cube"}]})", "whole numbers"},
      {R"({"render": {"samples": 3}, "objects": [{"shape": "cube"}]})", "render.samples"},
      {R"({"render": {"shading": "toon"}, "objects": [{"shape": "cube"}]})", "render.shading"},
      {R"({"render": {"cull": 1}, "objects": [{"shape": "cube"}]})", "expected true or false"},
      {R"({"lights": [{}, {}, {}, {}, {}, {}, {}, {}, {}], "objects": [{"shape": "cube"}]})",
       "lights: at most 8"},
      {R"({"lights": [{"spot_cutoff": 120}], "objects": [{"shape": "cube"}]})",
       "lights[0].spot_cutoff"},
      {R"({"lights": [{"attenuation": [1, -1, 0]}], "objects": [{"shape": "cube"}]})",
       "lights[0].attenuation: must be >= 0"},
  };
  for (const Case& c : cases) {
    const std::string what = error_of(c.json);
    EXPECT_NE(what.find("test.json"), std::string::npos) << what;
    EXPECT_NE(what.find(c.says), std::string::npos) << c.json << " -> " << what;
  }
}

TEST(SceneFile, AnObjectsTextureIsFoundBesideTheFileOrWarned) {
  const auto dir = std::filesystem::temp_directory_path() / "vc_scene_texture_test";
  std::filesystem::create_directories(dir / "img");
  // A 1×2 PGM: the top row 10, the bottom row 200 (loaded bottom row first, at t = 0).
  std::ofstream(dir / "img" / "Wood.pgm", std::ios::binary) << "P5\n1 2\n255\n\x0a\xc8";
  std::ofstream(dir / "s.json") << R"({"objects": [{"shape": "teapot", "texture": "img/wood.PGM"},
                                     {"shape": "cube", "texture": "img/none.png"}]})";
  const SceneFile f = read_scene((dir / "s.json").string());
  ASSERT_EQ(f.scene.objects.size(), 2u);
  const auto& t = f.scene.objects[0].material.texture;
  ASSERT_TRUE(t);
  EXPECT_EQ(t->width(), 1);
  // Texels are stored as u8 · (1 / 255): compare the byte they came from.
  EXPECT_EQ(std::lround(t->fetch(0, 0, 0).x * 255.f), 200);
  EXPECT_EQ(std::lround(t->fetch(0, 0, 1).x * 255.f), 10);
  EXPECT_FALSE(f.scene.objects[1].material.texture);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("objects[1].texture: 'img/none.png' not found"), std::string::npos)
      << f.warnings[0];
  EXPECT_NE(
      error_of(R"({"objects": [{"shape": "cube", "texture": 3}]})").find("objects[0].texture"),
      std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(SceneFile, MissingFilesAreIoErrorsNamingThem) {
  EXPECT_THROW(read_scene("/nonexistent/scene.json"), Error);
  try {
    parse(R"({"objects": [{"mesh": "/nonexistent/model.obj"}]})");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/model.obj"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vc::scene
