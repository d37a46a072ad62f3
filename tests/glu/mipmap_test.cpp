// build_2d_mipmaps against Mesa's libGLU gluBuild2DMipmaps: every level read back with
// glGetTexImage, byte for byte — power-of-two images (the rounded 2×2 box, the truncated
// 2×1 box once a side is 1) and non-power-of-two ones (gluScaleImage's truncated area
// average first).

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <vector>

#include "vc/core/error.hpp"
#include "vc/glu/mipmap.hpp"

namespace vc::glu::mipmap_test {
namespace {

struct Mesa {
  std::vector<unsigned char> buf = std::vector<unsigned char>(16 * 16 * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  bool ok = ctx && OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 16, 16);
  ~Mesa() {
    if (ctx) OSMesaDestroyContext(ctx);
  }
};

Image<u8> noise(Index w, Index h, int c, unsigned seed) {
  Image<u8> im(w, h, c);
  std::mt19937 rng(seed);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k) im.at(x, y, k) = u8(rng() & 255u);
  return im;
}

// Builds with GLU and returns the max channel difference over all levels (or -1 when the
// level sizes differ).
int compare_with_glu(const Image<u8>& im) {
  Mesa mesa;
  if (!mesa.ok) return -2;
  std::vector<u8> tight(std::size_t(im.width() * im.height() * 4));
  for (Index y = 0; y < im.height(); ++y)
    for (Index x = 0; x < im.width(); ++x)
      for (int k = 0; k < 4; ++k) tight[std::size_t((y * im.width() + x) * 4 + k)] = im.at(x, y, k);
  GLuint id;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, GLint(im.width()), GLint(im.height()), GL_RGBA,
                    GL_UNSIGNED_BYTE, tight.data());
  const std::vector<Image<u8>> ours = build_2d_mipmap_levels(im.cview());
  int worst = 0;
  for (std::size_t l = 0; l < ours.size(); ++l) {
    GLint w = 0, h = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, GLint(l), GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, GLint(l), GL_TEXTURE_HEIGHT, &h);
    if (w != ours[l].width() || h != ours[l].height()) return -1;
    std::vector<u8> gl(std::size_t(w * h * 4));
    glGetTexImage(GL_TEXTURE_2D, GLint(l), GL_RGBA, GL_UNSIGNED_BYTE, gl.data());
    for (Index y = 0; y < h; ++y)
      for (Index x = 0; x < w; ++x)
        for (int k = 0; k < 4; ++k)
          worst = std::max(
              worst, std::abs(int(ours[l].at(x, y, k)) - gl[std::size_t((y * w + x) * 4 + k)]));
  }
  // GLU stops at 1×1 too: one more level must not exist.
  GLint w = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, GLint(ours.size()), GL_TEXTURE_WIDTH, &w);
  if (w != 0) return -1;
  return worst;
}

TEST(Mipmap, PowerOfTwoMatchesGluExactly) {
  EXPECT_EQ(compare_with_glu(noise(64, 16, 4, 1)), 0);
  EXPECT_EQ(compare_with_glu(noise(8, 32, 4, 2)), 0);
  EXPECT_EQ(compare_with_glu(noise(1, 8, 4, 3)), 0);
}

TEST(Mipmap, NonPowerOfTwoScaledAsGlu) {
  for (auto [w, h] : {std::pair<Index, Index>{48, 20}, {100, 37}, {5, 6}, {3, 3}}) {
    const int d = compare_with_glu(noise(w, h, 4, unsigned(w * h)));
    EXPECT_GE(d, 0) << w << "x" << h << ": level sizes differ from GLU's";
    EXPECT_EQ(d, 0) << w << "x" << h;
  }
}

TEST(Mipmap, PowerOfTwoRuleAndTexture) {
  EXPECT_EQ(glu_power_of_two(1), 1);
  EXPECT_EQ(glu_power_of_two(3), 4);
  EXPECT_EQ(glu_power_of_two(5), 4);
  EXPECT_EQ(glu_power_of_two(6), 8);
  EXPECT_EQ(glu_power_of_two(90), 64);
  EXPECT_EQ(glu_power_of_two(100), 128);
  const pipeline::Texture2D t = build_2d_mipmaps(noise(16, 4, 3, 7).cview());
  EXPECT_EQ(t.levels(), 5);
  EXPECT_EQ(t.width(4), 1);
  EXPECT_EQ(t.format(), pipeline::TextureFormat::RGBA8);
  EXPECT_THROW(build_2d_mipmap_levels(ImageView<const u8>()), Error);
}

}  // namespace
}  // namespace vc::glu::mipmap_test
