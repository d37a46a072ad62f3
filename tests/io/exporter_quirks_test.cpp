// Exporters' quirks that assimp, Blender and MeshLab accept: accepted here with one warning
// naming the file and line; and MTL map statements with their options (MTL appendix B2).
#include <gtest/gtest.h>

#include <cstring>

#include "vc/core/error.hpp"
#include "vc/io/mesh_io.hpp"

namespace vc::io::quirks_test {
namespace {

using math::Vec3;

std::vector<std::byte> as_bytes(std::string_view s) {
  std::vector<std::byte> b(s.size());
  std::memcpy(b.data(), s.data(), s.size());
  return b;
}

TEST(ExporterQuirks, Blender24PlyHeaderLineWithoutComment) {
  // Blender 2.4x's PLY exporter wrote "Created by Blender3D 249 - www.blender.org, source file:"
  // as a bare header line.
  const std::string text =
      "ply\nformat ascii 1.0\nCreated by Blender3D 249 - www.blender.org, source file: 'a.blend'\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar uint vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const MeshFile m = decode_ply(as_bytes(text), "b.ply");
  EXPECT_EQ(m.mesh.face_count(), 1);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("b.ply:3"), std::string::npos) << m.warnings[0];
  EXPECT_NE(m.warnings[0].find("Created by Blender3D"), std::string::npos) << m.warnings[0];
  // A header line that is wrong in a known statement stays an error.
  std::string bad = text;
  bad.replace(bad.find("property float y"), 16, "property floot y");
  EXPECT_THROW(decode_ply(as_bytes(bad), "b.ply"), Error);
}

TEST(ExporterQuirks, MtlWithoutAMaterialNameAndUnknownStatements) {
  std::vector<std::string> warnings;
  const std::vector<Material> mats =
      decode_mtl("newmtl\nKd 1 0 0\nPBR_thing 1\nnewmtl b\nPBR_thing 2\nNi 1.5\nKd 0 1 0\n",
                 "m.mtl", &warnings);
  ASSERT_EQ(mats.size(), 2u);
  EXPECT_EQ(mats[0].name, "");
  EXPECT_EQ(mats[0].diffuse, Vec3(1, 0, 0));
  EXPECT_EQ(mats[1].diffuse, Vec3(0, 1, 0));
  // One warning for the nameless newmtl, one for the unknown keyword (its first line, counted);
  // Ni is a known statement this reader does not use: no warning.
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("m.mtl:1: newmtl without a name"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("m.mtl:3: unknown statement 'PBR_thing' ignored (2 lines)"),
            std::string::npos)
      << warnings[1];
  // Without a warnings list the same file reads.
  EXPECT_EQ(decode_mtl("newmtl\nKd 1 0 0\n", "m.mtl").size(), 1u);
  // A usemtl without a name selects the nameless material.
  const MeshFile o = decode_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl\nf 1 2 3\n", "t.obj", "");
  ASSERT_EQ(o.groups.size(), 1u);
  EXPECT_EQ(o.groups[0].material, "");
}

TEST(ExporterQuirks, MtlMapOptionsAreKept) {
  const std::vector<Material> mats = decode_mtl(
      "newmtl m\n"
      "map_Kd -o 0.5 0.25 -s 2 -clamp on -blendu off -mm 0 1 wood grain.png\n"
      "map_d -imfchan m alpha.png\n"
      "bump -bm 0.3 -texres 512 bump.png\n"
      "norm n.png\n"
      "d -halo 0.5\n",
      "m.mtl");
  ASSERT_EQ(mats.size(), 1u);
  const Material& m = mats[0];
  EXPECT_EQ(m.diffuse_map.path, "wood grain.png");
  EXPECT_EQ(m.diffuse_map.offset, Vec3(0.5f, 0.25f, 0));
  EXPECT_EQ(m.diffuse_map.scale, Vec3(2, 1, 1));
  EXPECT_TRUE(m.diffuse_map.clamp);
  EXPECT_EQ(m.alpha_map.path, "alpha.png");
  EXPECT_EQ(m.alpha_map.channel, 'm');
  EXPECT_EQ(m.bump_map.path, "bump.png");
  EXPECT_FLOAT_EQ(m.bump_map.bump_multiplier, 0.3f);
  EXPECT_EQ(m.normal_map.path, "n.png");
  EXPECT_FLOAT_EQ(m.opacity, 0.5f);
  // What encode_mtl writes reads back the same.
  const std::vector<Material> back = decode_mtl(encode_mtl(mats), "b.mtl");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].diffuse_map.path, m.diffuse_map.path);
  EXPECT_EQ(back[0].diffuse_map.offset, m.diffuse_map.offset);
  EXPECT_EQ(back[0].diffuse_map.scale, m.diffuse_map.scale);
  EXPECT_EQ(back[0].diffuse_map.clamp, true);
  EXPECT_EQ(back[0].alpha_map.channel, 'm');
  EXPECT_EQ(back[0].bump_map.bump_multiplier, m.bump_map.bump_multiplier);
  EXPECT_EQ(back[0].normal_map.path, "n.png");
}

TEST(ExporterQuirks, BadMapStatementsStayErrors) {
  for (const char* line : {"map_Kd -clamp maybe a.png", "map_Kd -s a.png", "map_Kd -q 1 a.png",
                           "map_Kd -imfchan x a.png", "map_Kd -o 1 2"}) {
    SCOPED_TRACE(line);
    try {
      decode_mtl(std::string("newmtl m\n") + line + "\n", "m.mtl");
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::BadFormat);
      EXPECT_NE(std::string(e.what()).find("m.mtl:2"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vc::io::quirks_test
