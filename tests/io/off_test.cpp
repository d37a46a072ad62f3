// OFF reader: every header variant Geomview's manual defines ([ST][C][N][4][n]OFF, the keyword
// optional), vertex and face colours, the skipped faces, and the broken files.
#include <gtest/gtest.h>

#include "vc/core/error.hpp"
#include "vc/io/mesh_io.hpp"
#include "vc/mesh/topology.hpp"

namespace vc::io::off_test {
namespace {

using math::Vec2;
using math::Vec3;
using math::Vec4;

MeshFile off(std::string_view text, MeshReadOptions o = {.compute_missing_normals = false}) {
  return decode_off(text, "t.off", o);
}

// The unit cube of the manual's example: 8 vertices, 6 quads, counter-clockwise outside.
constexpr std::string_view kCubeBody =
    "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
    "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

TEST(Off, PlainCubeWithCommentsAndCountsOnTheKeywordLine) {
  for (const std::string& text :
       {"OFF\n# a cube\n\n8 6 12\n" + std::string(kCubeBody),
        "OFF 8 6 12  # counts on the keyword line\n" + std::string(kCubeBody),
        "8 6 12\n" + std::string(kCubeBody),  // the keyword is optional
        "OFF\r\n8 6 12\r\n" + std::string(kCubeBody)}) {
    SCOPED_TRACE(text.substr(0, 20));
    const MeshFile m = off(text);
    ASSERT_EQ(m.mesh.vertex_count(), 8);
    ASSERT_EQ(m.mesh.face_count(), 6);
    EXPECT_EQ(m.mesh.positions[6], Vec3(0, 1, 1));
    EXPECT_EQ(m.mesh.face(1)[2], 7u);
    EXPECT_FALSE(m.mesh.has_colours() || m.mesh.has_texcoords() || m.mesh.has_normals());
    EXPECT_TRUE(m.warnings.empty());
    const mesh::MeshTopology t(m.mesh);
    EXPECT_TRUE(t.is_closed());
    EXPECT_TRUE(t.is_consistently_oriented());
    EXPECT_EQ(t.euler_characteristic(), 2);
  }
  // Normals are computed by default, as for the other formats.
  const MeshFile n = decode_off("OFF\n8 6 0\n" + std::string(kCubeBody), "t.off");
  EXPECT_TRUE(n.normals_computed);
  EXPECT_TRUE(n.mesh.has_normals());
}

TEST(Off, VertexAttributesInTheManualsOrder) {
  // NOFF: normals (normalised); COFF: colours as 0..255 integers or 0..1 numbers, 3 or 4;
  // STOFF: texture coordinates; all of them: x y z nx ny nz r g b a s t.
  const MeshFile n = off("NOFF\n3 1 0\n0 0 0 0 0 2\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  ASSERT_TRUE(n.mesh.has_normals());
  EXPECT_EQ(n.mesh.normals[0], Vec3(0, 0, 1));
  EXPECT_FALSE(n.normals_computed);

  const MeshFile c =
      off("COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0 0 0.5 0 1\n0 1 0 0 0 51 102\n3 0 1 2\n");
  ASSERT_TRUE(c.mesh.has_colours());
  EXPECT_EQ(c.mesh.colours[0], Vec4(1, 0, 0, 1));
  EXPECT_EQ(c.mesh.colours[1], Vec4(0, 0.5f, 0, 1));
  EXPECT_EQ(c.mesh.colours[2], Vec4(0, 0, 0.2f, 0.4f));

  const MeshFile st = off("STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n");
  ASSERT_TRUE(st.mesh.has_texcoords());
  EXPECT_EQ(st.mesh.texcoords[1], Vec2(1, 0));

  const MeshFile all =
      off("STCNOFF\n3 1 0\n0 0 0 0 0 1 255 255 255 255 0.25 0.75\n1 0 0 0 0 1 0 0 0 1 1 0\n"
          "0 1 0 0 0 1 0.5 0.5 0.5 1 0 1\n3 0 1 2\n");
  EXPECT_EQ(all.mesh.normals[0], Vec3(0, 0, 1));
  EXPECT_EQ(all.mesh.colours[0], Vec4(1, 1, 1, 1));
  EXPECT_EQ(all.mesh.colours[2], Vec4(0.5f, 0.5f, 0.5f, 1));
  EXPECT_EQ(all.mesh.texcoords[0], Vec2(0.25f, 0.75f));

  // 4OFF: homogeneous positions divided by w; nOFF with dimension 3 is plain OFF.
  const MeshFile h = off("4OFF\n3 1 0\n0 0 0 1\n2 0 0 2\n0 4 0 4\n3 0 1 2\n");
  EXPECT_EQ(h.mesh.positions[1], Vec3(1, 0, 0));
  EXPECT_EQ(h.mesh.positions[2], Vec3(0, 1, 0));
  const MeshFile nd = off("nOFF\n3\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(nd.mesh.face_count(), 1);
}

TEST(Off, FaceColoursBecomeCornerColoursSplittingSharedVertices) {
  // Two triangles sharing an edge, one red (integers) and one blue (numbers): the shared
  // vertices are split so that each face keeps its colour.
  const MeshFile m =
      off("OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 255 0 0\n3 0 2 3 0 0 1.0 0.5\n");
  ASSERT_TRUE(m.mesh.has_colours());
  EXPECT_EQ(m.mesh.vertex_count(), 6);
  for (const std::uint32_t v : m.mesh.face(0)) EXPECT_EQ(m.mesh.colours[v], Vec4(1, 0, 0, 1));
  for (const std::uint32_t v : m.mesh.face(1)) EXPECT_EQ(m.mesh.colours[v], Vec4(0, 0, 1, 0.5f));
  EXPECT_EQ(m.mesh.positions[m.mesh.face(1)[2]], Vec3(0, 1, 0));

  // A colour-map index cannot be resolved (the map is Geomview's): ignored with a warning.
  const MeshFile idx = off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 7\n");
  EXPECT_FALSE(idx.mesh.has_colours());
  ASSERT_EQ(idx.warnings.size(), 1u);
  EXPECT_NE(idx.warnings[0].find("colour-map"), std::string::npos) << idx.warnings[0];
}

TEST(Off, QuirksAcceptedWithAWarning) {
  // Points, lines and collapsed faces are skipped; counts glued to the keyword (ModelNet);
  // a missing edge count.
  const MeshFile m =
      off("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 3\n2 0 1\n3 0 1 1\n4 0 1 2 3\n");
  EXPECT_EQ(m.mesh.face_count(), 1);
  ASSERT_EQ(m.warnings.size(), 2u);
  EXPECT_NE(m.warnings[0].find("t.off:7: 2 faces of one or two"), std::string::npos)
      << m.warnings[0];
  EXPECT_NE(m.warnings[1].find("t.off:9: 1 faces with fewer than 3 distinct"), std::string::npos)
      << m.warnings[1];

  const MeshFile glued = off("OFF8 6 12\n" + std::string(kCubeBody));
  EXPECT_EQ(glued.mesh.face_count(), 6);
  ASSERT_EQ(glued.warnings.size(), 1u);
  EXPECT_NE(glued.warnings[0].find("t.off:1"), std::string::npos) << glued.warnings[0];

  const MeshFile no_edges = off("OFF\n8 6\n" + std::string(kCubeBody));
  EXPECT_EQ(no_edges.mesh.face_count(), 6);
  EXPECT_EQ(no_edges.warnings.size(), 1u);
}

TEST(Off, BrokenFilesThrowWithFileAndLine) {
  struct Broken {
    std::string text;
    const char* where;
    const char* reason;
    ErrorCode code = ErrorCode::BadFormat;
  };
  const std::string tri = "0 0 0\n1 0 0\n0 1 0\n";
  const Broken cases[] = {
      {"", "t.off", "empty"},
      {"PLY\n3 1 0\n", "t.off:1", "not an OFF file"},
      {"OFFX 3 1 0\n", "t.off:1", "unknown keyword"},
      {"OFF\n3 1 0\n" + tri + "3 0 1 3\n", "t.off:6", "out of range"},
      {"OFF\n3 1 0\n" + tri + "3 0 1 -1\n", "t.off:6", "out of range"},
      {"OFF\n3 1 0\n" + tri + "4 0 1 2\n", "t.off:6", "lists 3"},
      {"OFF\n3 1 0\n" + tri + "3 0 1 2 1 0\n", "t.off:6", "face colour has 2"},
      {"OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "t.off:4", "not a finite"},
      {"OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "t.off:4", "expected 3"},
      {"COFF\n3 1 0\n0 0 0 300 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off:3", "0..255"},
      {"4OFF\n3 1 0\n0 0 0 0\n1 0 0 1\n0 1 0 1\n3 0 1 2\n", "t.off:3", "w = 0"},
      {"OFF\n3 2 0\n0.0 0.0 0.0\n1.0 0.0 0.0\n0.0 1.0 0.0\n3 0 1 2\n", "t.off:6", "1 of 2 faces"},
      {"OFF\n3 2 0\n" + tri + "3 0 1 2\n", "t.off:2", "bytes left"},
      {"OFF\n3 1 0\n" + tri + "3 0 1 2\n3 0 1 2\n", "t.off:7", "after the last face"},
      {"OFF\n3 x 0\n", "t.off:2", "counts"},
      {"OFF\n3 1 0 9\n", "t.off:2", "extra values"},
      // A count bomb: rejected before anything is reserved.
      {"OFF\n100000000000 1 0\n" + tri, "t.off:2", "bytes left"},
      {"OFF BINARY\n3 1 0\n", "t.off:1", "binary OFF", ErrorCode::Unsupported},
      {"nOFF\n4\n3 1 0\n", "t.off", "dimension 4", ErrorCode::Unsupported},
  };
  for (const Broken& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      off(c.text);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_EQ(e.code(), c.code) << msg;
      EXPECT_NE(msg.find("read_off"), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.where), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.reason), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
}

TEST(Off, EveryPrefixReadsOrThrows) {
  const std::string text =
      "CNOFF\n3 1 0\n0 0 0 0 0 1 1 0 0\n1 0 0 0 0 1 0 1 0\n"
      "0 1 0 0 0 1 0 0 1\n3 0 1 2 0.5 0.5 0.5\n";
  for (std::size_t n = 0; n <= text.size(); ++n) {
    try {
      off(std::string_view(text).substr(0, n));
    } catch (const Error&) {
    }
  }
}

}  // namespace
}  // namespace vc::io::off_test
