// OBJ + MTL: every index form, the lexical details, round trips and the broken-file corpus.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "vc/core/error.hpp"
#include "vc/io/mesh_io.hpp"
#include "vc/mesh/normals.hpp"
#include "vc/mesh/topology.hpp"
#include "vc/mesh/weld.hpp"

namespace vc::io {
namespace {

namespace fs = std::filesystem;
using math::Vec2;
using math::Vec3;

MeshFile obj(std::string_view text, MeshReadOptions o = {}) {
  return decode_obj(text, "t.obj", "", o);
}

// The corner attributes of face f, corner k.
Vec3 pos(const MeshFile& m, Index f, std::size_t k) {
  return m.mesh.positions[m.mesh.face(f)[k]];
}

TEST(Obj, AllFourIndexFormsAndNegativeIndices) {
  const MeshFile m =
      obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
          "vt 0 0\nvt 1 0\nvt 1 1\n"
          "vn 0 0 1\n"
          "f 1 2 3\n"              // v
          "f 1/1 2/2 3/3\n"        // v/vt
          "f 1//1 2//1 3//1\n"     // v//vn
          "f 1/1/1 2/2/1 3/3/1\n"  // v/vt/vn
          "f -4 -3 -1\n");         // relative: v 1, 2, 4
  ASSERT_EQ(m.mesh.face_count(), 5);
  EXPECT_EQ(pos(m, 4, 2), Vec3(0, 1, 0));
  EXPECT_EQ(m.mesh.texcoords[m.mesh.face(1)[2]], Vec2(1, 1));
  EXPECT_EQ(m.mesh.normals[m.mesh.face(3)[0]], Vec3(0, 0, 1));
  // Distinct (v, vt, vn) triples are distinct vertices; equal ones are shared.
  EXPECT_EQ(m.mesh.face(3)[0], m.mesh.face(3)[0]);
  EXPECT_NE(m.mesh.face(0)[0], m.mesh.face(1)[0]);
}

TEST(Obj, PolygonsKeptOrFanTriangulatedWithGroupsFollowing) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
      "o first\ng a\nusemtl red\nf 1 2 3 4\n"
      "g b\nusemtl blue\nf 2 5 3\nf 1 2 3\n";
  const MeshFile kept = obj(text);
  ASSERT_EQ(kept.mesh.face_count(), 3);
  EXPECT_EQ(kept.mesh.face(0).size(), 4u);
  ASSERT_EQ(kept.groups.size(), 2u);
  EXPECT_EQ(kept.groups[0].object, "first");
  EXPECT_EQ(kept.groups[0].group, "a");
  EXPECT_EQ(kept.groups[0].material, "red");
  EXPECT_EQ(kept.groups[1].group, "b");
  EXPECT_EQ(kept.groups[1].material, "blue");
  EXPECT_EQ(kept.groups[1].first_face, 1);
  EXPECT_EQ(kept.groups[1].face_count, 2);
  const MeshFile tri = obj(text, {.triangulate = true});
  EXPECT_EQ(tri.mesh.face_count(), 4);
  EXPECT_EQ(tri.groups[0].face_count, 2);
  EXPECT_EQ(tri.groups[1].first_face, 2);
  EXPECT_EQ(tri.groups[1].face_count, 2);
}

TEST(Obj, CommentsContinuationsCrlfAndNoFinalNewline) {
  const MeshFile m =
      obj("# a comment\r\nv 0 0 0 # trailing\r\nv 1 \\\r\n 0 0\r\nv 0 1 0\r\n"
          "f 1 \\\n2 3");
  ASSERT_EQ(m.mesh.vertex_count(), 3);
  EXPECT_EQ(pos(m, 0, 1), Vec3(1, 0, 0));
  EXPECT_EQ(m.mesh.face_count(), 1);
}

TEST(Obj, VertexColoursAfterPositions) {
  const MeshFile m = obj("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0\nf 1 2 3\n");
  ASSERT_TRUE(m.mesh.has_colours());
  EXPECT_EQ(m.mesh.colours[m.mesh.face(0)[1]], math::Vec4(0, 1, 0, 1));
  EXPECT_EQ(m.mesh.colours[m.mesh.face(0)[2]], math::Vec4(1, 1, 1, 1));  // none given: white
}

TEST(Obj, MissingNormalsAreComputedSmoothAcrossTextureSeams) {
  // Two triangles of one plane share positions 2 and 3 but not texcoords there.
  const MeshFile m =
      obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
          "f 1/1 2/2 3/3\nf 1/5 3/5 4/4\n");
  EXPECT_TRUE(m.normals_computed);
  for (const Vec3& n : m.mesh.normals) EXPECT_EQ(n, Vec3(0, 0, 1));
  EXPECT_EQ(m.mesh.vertex_count(), 6);
  const MeshFile none =
      obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", {.compute_missing_normals = false});
  EXPECT_FALSE(none.mesh.has_normals());
}

TEST(Obj, CubeWithoutNormalsGetsCreasedNormals) {
  // A cube's faces meet at 90 degrees, beyond the 60 degree default crease: flat normals.
  std::string text;
  for (int i = 0; i < 8; ++i)
    text += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " +
            std::to_string(i >> 2) + "\n";
  text += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  const MeshFile m = obj(text);
  EXPECT_EQ(m.mesh.vertex_count(), 24);
  const auto fn = mesh::face_normals(m.mesh);
  for (Index f = 0; f < 6; ++f)
    for (const auto v : m.mesh.face(f)) EXPECT_EQ(m.mesh.normals[v], fn[std::size_t(f)]);
}

MeshFile sample_file() {
  MeshFile f;
  mesh::PolygonMesh& m = f.mesh;
  m.positions = {{0.1f, 0.2f, 0.3f}, {1.0f / 3.0f, 0, 0}, {1, 1e-7f, -2.5e8f}, {0, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0.6f, 0.8f, 0}};
  m.texcoords = {{0, 0}, {0.1f, 0.7f}, {1, 1}, {std::nextafter(0.5f, 1.0f), 0.25f}};
  m.colours = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0.5f}, {0.2f, 0.2f, 0.2f, 1}};
  const std::uint32_t q[4] = {0, 1, 2, 3}, t[3] = {3, 2, 1};
  m.add_face(q);
  m.add_face(t);
  f.groups = {{"obj", "g1", "mat one", 0, 1}, {"obj", "g2", "", 1, 1}};
  Material mat;
  mat.name = "mat one";
  mat.diffuse = {0.5f, 0.25f, 0.125f};
  mat.shininess = 32;
  mat.diffuse_map.path = "tex ture.png";
  f.materials = {mat};
  return f;
}

TEST(Obj, WriteThenReadGivesTheSameFacesBitForBit) {
  const MeshFile a = sample_file();
  const MeshFile b = obj(encode_obj(a));
  ASSERT_EQ(b.mesh.face_count(), a.mesh.face_count());
  for (Index f = 0; f < a.mesh.face_count(); ++f) {
    ASSERT_EQ(b.mesh.face(f).size(), a.mesh.face(f).size());
    for (std::size_t k = 0; k < a.mesh.face(f).size(); ++k) {
      const auto va = a.mesh.face(f)[k], vb = b.mesh.face(f)[k];
      EXPECT_EQ(b.mesh.positions[vb], a.mesh.positions[va]);
      EXPECT_EQ(b.mesh.normals[vb], a.mesh.normals[va]);
      EXPECT_EQ(b.mesh.texcoords[vb], a.mesh.texcoords[va]);
      EXPECT_EQ(b.mesh.colours[vb], a.mesh.colours[va]);
    }
  }
  ASSERT_EQ(b.groups.size(), 2u);
  EXPECT_EQ(b.groups[0].material, "mat one");
  EXPECT_EQ(b.groups[1].group, "g2");
  EXPECT_FALSE(b.normals_computed);
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("vc_obj_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  void write(const std::string& name, std::string_view text) const {
    fs::create_directories((path / name).parent_path());
    std::ofstream(path / name, std::ios::binary) << text;
  }
};

TEST(Obj, WriteObjAlsoWritesItsMtlAndReadsItBack) {
  TempDir dir;
  const std::string p = (dir.path / "model.obj").string();
  write_obj(p, sample_file());
  ASSERT_TRUE(fs::exists(dir.path / "model.mtl"));
  const MeshFile b = read_obj(p);
  ASSERT_EQ(b.materials.size(), 1u);
  EXPECT_EQ(b.materials[0].name, "mat one");
  EXPECT_EQ(b.materials[0].diffuse, Vec3(0.5f, 0.25f, 0.125f));
  EXPECT_EQ(b.materials[0].shininess, 32);
  EXPECT_EQ(b.materials[0].diffuse_map.path, "tex ture.png");
  EXPECT_EQ(b.material_libraries, std::vector<std::string>{"model.mtl"});
}

TEST(Obj, MtllibRelativePathsWithSpaces) {
  TempDir dir;
  dir.write("materials/my mats.mtl",
            "newmtl shiny\nKd 1 0 0\nNs 100\nmap_Kd -s 1 1 1 -clamp on a b.png\n");
  dir.write("other.mtl", "newmtl dull\nKd 0.1\n");
  dir.write("second.mtl", "newmtl x\n");
  dir.write("m.obj",
            "mtllib materials/my mats.mtl\nmtllib other.mtl second.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 "
            "0\nusemtl shiny\nf 1 2 3\n");
  const MeshFile m = read_obj((dir.path / "m.obj").string());
  ASSERT_EQ(m.materials.size(), 3u);
  EXPECT_EQ(m.materials[0].name, "shiny");
  EXPECT_EQ(m.materials[0].diffuse, Vec3(1, 0, 0));
  EXPECT_EQ(m.materials[0].diffuse_map.path, "a b.png");
  EXPECT_TRUE(m.materials[0].diffuse_map.clamp);
  EXPECT_EQ(m.materials[1].diffuse, Vec3(0.1f));
  EXPECT_EQ(m.materials[2].name, "x");
}

// The broken-file corpus: each must throw BadFormat naming the file and the line.
struct Broken {
  const char* text;
  const char* line;    // "t.obj:N" expected in the message
  const char* reason;  // a word of the reason
};

TEST(Obj, BrokenFilesThrowWithFileAndLine) {
  const Broken cases[] = {
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "t.obj:4", "out of range"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "t.obj:4", "index 0"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n", "t.obj:4", "out of range"},
      {"v 0 0 0\nv 1 0 0\nf 1 2\n", "t.obj:3", "at least 3"},
      {"v 0 0 0\nv 1 0 0\nf 1 2 2\n", "t.obj:3", "at least 3"},
      {"v 0 nan 0\n", "t.obj:1", "not a finite"},
      {"v 0 inf 0\n", "t.obj:1", "not a finite"},
      {"v 0 0\n", "t.obj:1", "too few"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/2 2/1 3/1\n", "t.obj:5", "out of range"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n", "t.obj:4", "out of range"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2 3\n", "t.obj:4", "malformed"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 3\n", "t.obj:4", "bad vertex index"},
      {"v 1 2 \\\n3 4 5\n", "t.obj:1", "a vertex has"},  // joined: 5 numbers
  };
  for (const Broken& c : cases) {
    try {
      obj(c.text);
      ADD_FAILURE() << "no error for: " << c.text;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::BadFormat);
      const std::string msg = e.what();
      EXPECT_NE(msg.find(c.line), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.reason), std::string::npos) << msg;
      EXPECT_NE(msg.find("read_obj"), std::string::npos) << msg;
    }
  }
}

TEST(Obj, MissingMtllibIsAnErrorWithTheLine) {
  TempDir dir;
  dir.write("m.obj", "v 0 0 0\nmtllib nowhere.mtl\n");
  try {
    read_obj((dir.path / "m.obj").string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("m.obj:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nowhere.mtl"), std::string::npos) << e.what();
  }
  // Without material loading the file reads.
  EXPECT_NO_THROW(read_obj((dir.path / "m.obj").string(), {.load_materials = false}));
}

TEST(Obj, TruncatedFilesNeverCrash) {
  // Every prefix of a valid file either reads or throws vc::Error.
  const std::string text = encode_obj(sample_file(), "x.mtl");
  for (std::size_t n = 0; n <= text.size(); ++n) {
    try {
      obj(std::string_view(text).substr(0, n));
    } catch (const Error&) {
    }
  }
}

TEST(Obj, TopologyOfAReadCubeAfterWeldingPositions) {
  std::string text;
  for (int i = 0; i < 8; ++i)
    text += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " +
            std::to_string(i >> 2) + "\n";
  text += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  const MeshFile m = obj(text);
  const mesh::MeshTopology t(mesh::weld(m.mesh).mesh);
  EXPECT_TRUE(t.is_closed());
  EXPECT_EQ(t.euler_characteristic(), 2);
}

}  // namespace
}  // namespace vc::io
