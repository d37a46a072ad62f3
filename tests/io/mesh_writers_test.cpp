// PLY, STL and OFF writers: what each writes reads back through our reader as the same mesh
// (bit for bit where the format keeps floats), and write_mesh picks the format by extension.
#include <gtest/gtest.h>
#include <cstring>

#include <unistd.h>
#include <filesystem>

#include "vc/core/error.hpp"
#include "vc/io/mesh_io.hpp"

namespace vc::io::writers_test {
namespace {

namespace fs = std::filesystem;
using math::Vec3;
using math::Vec4;

// A quad and a triangle with every attribute; values chosen to need all float digits.
MeshFile sample(bool colours = true, bool texcoords = true, bool normals = true) {
  MeshFile f;
  mesh::PolygonMesh& m = f.mesh;
  m.positions = {{0.1f, 0.2f, 0.3f}, {1.0f / 3.0f, 0, 0}, {1, 1e-7f, -2.5e8f}, {0, 1, 0}};
  if (normals) m.normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0.6f, 0.8f, 0}};
  if (texcoords) m.texcoords = {{0, 0}, {0.1f, 0.7f}, {1, 1}, {std::nextafter(0.5f, 1.0f), 0.25f}};
  // Multiples of 1/255 survive PLY's uchar colours; 1 and 0 must not be read back as 0..255.
  if (colours)
    m.colours = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0}, {51 / 255.f, 102 / 255.f, 1, 1}};
  const std::uint32_t q[4] = {0, 1, 2, 3}, t[3] = {3, 2, 1};
  m.add_face(q);
  m.add_face(t);
  return f;
}

void expect_same_faces(const MeshFile& a, const MeshFile& b, bool exact_colours) {
  ASSERT_EQ(b.mesh.face_count(), a.mesh.face_count());
  EXPECT_EQ(b.mesh.has_normals(), a.mesh.has_normals());
  EXPECT_EQ(b.mesh.has_texcoords(), a.mesh.has_texcoords());
  EXPECT_EQ(b.mesh.has_colours(), a.mesh.has_colours());
  for (Index f = 0; f < a.mesh.face_count(); ++f) {
    ASSERT_EQ(b.mesh.face(f).size(), a.mesh.face(f).size());
    for (std::size_t k = 0; k < a.mesh.face(f).size(); ++k) {
      const auto va = a.mesh.face(f)[k], vb = b.mesh.face(f)[k];
      EXPECT_EQ(b.mesh.positions[vb], a.mesh.positions[va]);
      if (a.mesh.has_normals()) {
        EXPECT_EQ(b.mesh.normals[vb], a.mesh.normals[va]);
      }
      if (a.mesh.has_texcoords()) {
        EXPECT_EQ(b.mesh.texcoords[vb], a.mesh.texcoords[va]);
      }
      if (a.mesh.has_colours()) {
        if (exact_colours) {
          EXPECT_EQ(b.mesh.colours[vb], a.mesh.colours[va]);
        } else {
          for (int c = 0; c < 4; ++c)  // through uchar: one rounding step of 1/255
            EXPECT_NEAR(b.mesh.colours[vb][c], a.mesh.colours[va][c], 0.5f / 255.f);
        }
      }
    }
  }
}

const MeshReadOptions kAsIs{.compute_missing_normals = false};

TEST(MeshWriters, OffRoundTripsEveryAttributeCombination) {
  for (int bits = 0; bits < 8; ++bits) {
    SCOPED_TRACE(bits);
    const MeshFile a = sample(bits & 1, bits & 2, bits & 4);
    const std::string text = encode_off(a);
    const MeshFile b = decode_off(text, "t.off", kAsIs);
    expect_same_faces(a, b, true);
    EXPECT_TRUE(b.warnings.empty());
  }
  EXPECT_TRUE(encode_off(sample()).starts_with("STCNOFF\n"));
  EXPECT_TRUE(encode_off(sample(false, false, false)).starts_with("OFF\n"));
}

TEST(MeshWriters, PlyBinaryAndAsciiRoundTrip) {
  for (const bool ascii : {false, true}) {
    SCOPED_TRACE(ascii);
    const MeshFile a = sample();
    const MeshFile b = decode_ply(encode_ply(a, ascii), "t.ply", kAsIs);
    expect_same_faces(a, b, false);
    EXPECT_TRUE(b.warnings.empty());
  }
}

TEST(MeshWriters, StlHoldsTheFanTrianglesWithTheirNormals) {
  const MeshFile a = sample(false, false, false);
  const std::vector<std::byte> data = encode_stl(a);
  ASSERT_EQ(data.size(), 84u + 3 * 50);  // a quad is two triangles, plus the triangle
  const MeshFile b = decode_stl(data, "t.stl", kAsIs);
  EXPECT_EQ(b.mesh.face_count(), 3);
  EXPECT_EQ(b.mesh.vertex_count(), 4);  // welded back on exact positions
  // The first facet (0, 1, 2) and its stored normal.
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(b.mesh.positions[b.mesh.face(0)[std::size_t(k)]], a.mesh.positions[std::size_t(k)]);
  float n[3];
  std::memcpy(n, data.data() + 84, sizeof n);
  const Vec3 e1 = a.mesh.positions[1] - a.mesh.positions[0];
  const Vec3 e2 = a.mesh.positions[2] - a.mesh.positions[0];
  const Vec3 want = math::normalize(math::cross(e1, e2));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(n[c], want[c], 1e-6f);
}

TEST(MeshWriters, WriteMeshPicksTheFormatByExtension) {
  const fs::path dir = fs::temp_directory_path() / ("vc_writers_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const MeshFile a = sample();
  for (const char* ext : {".off", ".PLY", ".stl", ".obj"}) {
    SCOPED_TRACE(ext);
    const std::string p = (dir / (std::string("m") + ext)).string();
    write_mesh(p, a);
    const MeshFile b = read_mesh(p, kAsIs);
    EXPECT_EQ(b.mesh.face_count(), std::string(ext) == ".stl" ? 3 : 2);
  }
  EXPECT_THROW(write_mesh((dir / "m.3ds").string(), a), Error);
  EXPECT_FALSE(fs::exists(dir / "m.3ds"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vc::io::writers_test
