// PLY (ascii, binary both endians) and STL (ascii, binary) readers, and their broken files.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "vc/core/error.hpp"
#include "vc/io/mesh_io.hpp"
#include "vc/mesh/topology.hpp"

namespace vc::io {
namespace {

using math::Vec3;

std::vector<std::byte> bytes(std::string_view s) {
  std::vector<std::byte> b(s.size());
  std::memcpy(b.data(), s.data(), s.size());
  return b;
}

// A binary writer for test files: values in the chosen byte order.
struct Bin {
  std::vector<std::byte> data;
  bool big = false;
  void raw(const void* p, std::size_t n) {
    const auto* c = static_cast<const std::byte*>(p);
    const std::size_t at = data.size();
    data.insert(data.end(), c, c + n);
    if (big == (std::endian::native == std::endian::little))
      std::reverse(data.begin() + std::ptrdiff_t(at), data.end());
  }
  template <class T>
  void put(T v) {
    raw(&v, sizeof v);
  }
  void text(std::string_view s) {
    const std::vector<std::byte> b = bytes(s);
    data.insert(data.end(), b.begin(), b.end());
  }
};

// The unit tetrahedron: 4 vertices with colours, 4 triangles (counter-clockwise outside).
const float kPos[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string ply_header(std::string_view format, int vertices = 4, int faces = 4) {
  return "ply\nformat " + std::string(format) + " 1.0\ncomment test\nelement vertex " +
         std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
         "property uchar green\nproperty uchar blue\nelement face " +
         std::to_string(faces) +
         "\nproperty list uchar int vertex_indices\nelement extra 1\nproperty short "
         "q\nend_header\n";
}

std::vector<std::byte> binary_ply(bool big) {
  Bin b;
  b.big = big;
  b.text(ply_header(big ? "binary_big_endian" : "binary_little_endian"));
  for (int v = 0; v < 4; ++v) {
    for (float c : kPos[v]) b.put(c);
    b.put(std::uint8_t(v * 60)), b.put(std::uint8_t(255)), b.put(std::uint8_t(0));
  }
  for (const auto& f : kFaces) {
    b.put(std::uint8_t(3));
    for (int i : f) b.put(std::int32_t(i));
  }
  b.put(std::int16_t(7));
  return b.data;
}

std::string ascii_ply() {
  std::string s = ply_header("ascii");
  for (int v = 0; v < 4; ++v)
    s += std::to_string(int(kPos[v][0])) + " " + std::to_string(int(kPos[v][1])) + " " +
         std::to_string(int(kPos[v][2])) + " " + std::to_string(v * 60) + " 255 0\n";
  for (const auto& f : kFaces)
    s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) +
         "\n";
  s += "7\n";
  return s;
}

void expect_tetrahedron(const MeshFile& m) {
  const mesh::PolygonMesh& p = m.mesh;
  ASSERT_EQ(p.face_count(), 4);
  for (Index f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k) {
      const float* want = kPos[kFaces[f][k]];
      EXPECT_EQ(p.positions[p.face(f)[std::size_t(k)]], Vec3(want[0], want[1], want[2]));
    }
  const mesh::MeshTopology t(p);
  EXPECT_TRUE(m.normals_computed);
}

TEST(Ply, AsciiAndBothBinaryEndiansReadTheSame) {
  for (int which = 0; which < 3; ++which) {
    SCOPED_TRACE(which);
    const std::vector<std::byte> data = which == 0 ? bytes(ascii_ply()) : binary_ply(which == 2);
    const MeshFile m = decode_ply(data, "t.ply", {.compute_missing_normals = false});
    ASSERT_EQ(m.mesh.vertex_count(), 4);
    EXPECT_EQ(m.mesh.positions[3], Vec3(0, 0, 1));
    ASSERT_TRUE(m.mesh.has_colours());
    EXPECT_FLOAT_EQ(m.mesh.colours[2].x, 120.0f / 255.0f);
    EXPECT_EQ(m.mesh.colours[2].y, 1.0f);
    const mesh::MeshTopology t(m.mesh);
    EXPECT_TRUE(t.is_closed());
    EXPECT_TRUE(t.is_consistently_oriented());
    expect_tetrahedron(decode_ply(data, "t.ply"));
  }
}

void expect_bad(const std::vector<std::byte>& data, std::string_view where, std::string_view word,
                bool stl = false) {
  try {
    if (stl)
      decode_stl(data, "t.stl");
    else
      decode_ply(data, "t.ply");
    ADD_FAILURE() << "no error, expected " << word;
  } catch (const std::out_of_range&) {
    ADD_FAILURE() << "test bug";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.code(), ErrorCode::BadFormat) << msg;
    EXPECT_NE(msg.find(where), std::string::npos) << msg;
    EXPECT_NE(msg.find(word), std::string::npos) << msg << " / expected " << word;
  }
}

TEST(Ply, BrokenFiles) {
  // A header that claims 10^12 vertices: rejected before any allocation.
  std::string huge = ply_header("binary_little_endian");
  huge.replace(huge.find("vertex 4"), 8, "vertex 1000000000000");
  expect_bad(bytes(huge), "t.ply", "claims 1000000000000");
  // Truncated data, in each format.
  std::vector<std::byte> bin = binary_ply(false);
  bin.resize(bin.size() - 5);
  expect_bad(bin, "t.ply:byte", "ends inside");
  std::string asc = ascii_ply();
  asc.resize(asc.find("3 0 2 1"));
  expect_bad(bytes(asc), "t.ply", "ends inside");
  // Face index out of range, NaN position, a two-corner face, garbage.
  std::string s = ascii_ply();
  s.replace(s.find("3 1 2 3"), 7, "3 1 2 9");
  expect_bad(bytes(s), "t.ply:", "out of range");
  s = ascii_ply();
  s.replace(s.find("1 0 0 60"), 8, "nan 0 0 60");
  expect_bad(bytes(s), "t.ply:", "not a finite");
  s = ascii_ply();
  s.replace(s.find("3 1 2 3"), 7, "2 1 2");
  expect_bad(bytes(s), "t.ply:", "at least 3");
  expect_bad(bytes("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                   "y\nproperty float z\nend_header\n1 2\n"),
             "t.ply", "claims 1");
  expect_bad(bytes("PLY?"), "t.ply", "not a PLY");
  expect_bad(bytes("ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n"),
             "t.ply:4", "unknown property type");
  // Every prefix of a binary file reads or throws, never crashes.
  const std::vector<std::byte> full = binary_ply(true);
  for (std::size_t n = 0; n < full.size(); ++n) {
    try {
      decode_ply(std::span(full).first(n), "t.ply");
    } catch (const Error&) {
    }
  }
}

std::string ascii_stl() {
  std::string s = "solid tet\n";
  for (const auto& f : kFaces) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int i : f)
      s += "      vertex " + std::to_string(kPos[i][0]) + " " + std::to_string(kPos[i][1]) + " " +
           std::to_string(kPos[i][2]) + "\n";
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid tet\n";
}

std::vector<std::byte> binary_stl() {
  Bin b;
  std::string header(80, ' ');
  header.replace(0, 5, "solid");  // binary files may start with "solid" too
  b.text(header);
  b.put(std::uint32_t(4));
  for (const auto& f : kFaces) {
    for (int k = 0; k < 3; ++k) b.put(0.0f);
    for (int i : f)
      for (float c : kPos[i]) b.put(c);
    b.put(std::uint16_t(0));
  }
  return b.data;
}

TEST(Stl, AsciiAndBinaryWeldIntoTheClosedTetrahedron) {
  for (const auto& data : {bytes(ascii_stl()), binary_stl()}) {
    const MeshFile m = decode_stl(data, "t.stl", {.compute_missing_normals = false});
    EXPECT_EQ(m.mesh.vertex_count(), 4);
    const mesh::MeshTopology t(m.mesh);
    EXPECT_TRUE(t.is_closed());
    EXPECT_TRUE(t.is_consistently_oriented());
    EXPECT_EQ(t.euler_characteristic(), 2);
    expect_tetrahedron(decode_stl(data, "t.stl"));
  }
}

TEST(Stl, BrokenFiles) {
  std::vector<std::byte> bin = binary_stl();
  bin.resize(bin.size() - 10);  // count says 4, data holds 3.8
  expect_bad(bin, "t.stl", "claims 4", true);
  std::string s = ascii_stl();
  s.resize(s.find("endsolid"));
  expect_bad(bytes(s), "t.stl:", "endsolid", true);
  s = ascii_stl();
  s.replace(s.find("vertex 1.000000"), 15, "vertex nan");
  expect_bad(bytes(s), "t.stl:", "not a finite", true);
  s = ascii_stl();
  s.erase(s.find("      vertex"),
          s.find('\n', s.find("      vertex")) - s.find("      vertex") + 1);
  expect_bad(bytes(s), "t.stl:", "exactly 3", true);
  expect_bad(bytes("short"), "t.stl", "too short", true);
}

}  // namespace
}  // namespace vc::io
