// Texture storage and sampling against a scalar reference written from the GL specification
// (OpenGL 4.5 §8.14–8.15) in double precision, for every wrap mode, both filters and every
// mipmap mode, at random coordinates and levels of detail.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "../support/hwy_targets.hpp"
#include "programs.hpp"
#include "vc/pipeline/detail/texture_filter.hpp"
#include "vc/pipeline/sampler.hpp"
#include "vc/pipeline/texture.hpp"

namespace vc::pipeline::test {
namespace {

// ---- The reference.
struct RefTexel {
  double c[4];
};

int ref_wrap(long i, long n, Wrap w) {
  switch (w) {
    case Wrap::Repeat:
      return int(((i % n) + n) % n);
    case Wrap::ClampToEdge:
      return int(std::min(std::max(i, 0L), n - 1));
    case Wrap::ClampToBorder:
    case Wrap::Clamp:  // the coordinate was clamped to [0, 1] first (ref_filter)
      return i < 0 || i >= n ? -1 : int(i);
    case Wrap::MirroredRepeat: {
      // mirror(a) = a >= 0 ? a : -(1 + a); i' = (n - 1) - mirror((i mod 2n) - n)
      const long m = ((i % (2 * n)) + 2 * n) % (2 * n);
      const long a = m - n;
      return int((n - 1) - (a >= 0 ? a : -(1 + a)));
    }
  }
  return 0;
}

RefTexel ref_texel(const Texture2D& t, const Sampler& s, int level, long i, long j) {
  const int x = ref_wrap(i, t.width(level), s.wrap_s), y = ref_wrap(j, t.height(level), s.wrap_t);
  if (x < 0 || y < 0)
    return {{s.border_colour.x, s.border_colour.y, s.border_colour.z, s.border_colour.w}};
  const Vec4 v = t.fetch(level, x, y);
  return {{v.x, v.y, v.z, v.w}};
}

RefTexel ref_filter(const Texture2D& t, const Sampler& s, int level, double u_n, double v_n,
                    Filter f) {
  // GL_CLAMP (GL 1.x): s and t clamped to [0, 1]; nearest at 1 takes the last texel.
  if (s.wrap_s == Wrap::Clamp) u_n = std::min(std::max(u_n, 0.0), 1.0);
  if (s.wrap_t == Wrap::Clamp) v_n = std::min(std::max(v_n, 0.0), 1.0);
  const double u = u_n * t.width(level), v = v_n * t.height(level);
  if (f == Filter::Nearest) {
    long i = long(std::floor(u)), j = long(std::floor(v));
    if (s.wrap_s == Wrap::Clamp) i = std::min(i, long(t.width(level)) - 1);
    if (s.wrap_t == Wrap::Clamp) j = std::min(j, long(t.height(level)) - 1);
    return ref_texel(t, s, level, i, j);
  }
  const long i0 = long(std::floor(u - 0.5)), j0 = long(std::floor(v - 0.5));
  const double a = (u - 0.5) - std::floor(u - 0.5), b = (v - 0.5) - std::floor(v - 0.5);
  const RefTexel t00 = ref_texel(t, s, level, i0, j0), t10 = ref_texel(t, s, level, i0 + 1, j0);
  const RefTexel t01 = ref_texel(t, s, level, i0, j0 + 1),
                 t11 = ref_texel(t, s, level, i0 + 1, j0 + 1);
  RefTexel r;
  for (int c = 0; c < 4; ++c)
    r.c[c] = (1 - a) * (1 - b) * t00.c[c] + a * (1 - b) * t10.c[c] + (1 - a) * b * t01.c[c] +
             a * b * t11.c[c];
  return r;
}

RefTexel ref_sample(const Texture2D& t, const Sampler& s, double u, double v, double lod) {
  double lambda = std::min(std::max(lod + s.lod_bias, double(s.min_lod)), double(s.max_lod));
  const double c = (s.mag_filter == Filter::Linear && s.min_filter == Filter::Nearest &&
                    s.mipmap != MipmapMode::None)
                       ? 0.5
                       : 0.0;
  if (lambda <= c) return ref_filter(t, s, 0, u, v, s.mag_filter);
  if (s.mipmap == MipmapMode::None) return ref_filter(t, s, 0, u, v, s.min_filter);
  const int q = t.levels() - 1;
  if (s.mipmap == MipmapMode::Nearest) {
    const int d = lambda <= 0.5 ? 0 : std::min(int(std::ceil(lambda + 0.5)) - 1, q);
    return ref_filter(t, s, d, u, v, s.min_filter);
  }
  if (lambda >= q) return ref_filter(t, s, q, u, v, s.min_filter);
  const int d1 = int(std::floor(lambda));
  const double f = lambda - d1;
  const RefTexel a = ref_filter(t, s, d1, u, v, s.min_filter),
                 b = ref_filter(t, s, d1 + 1, u, v, s.min_filter);
  RefTexel r;
  for (int k = 0; k < 4; ++k) r.c[k] = (1 - f) * a.c[k] + f * b.c[k];
  return r;
}

Texture2D random_texture(TextureFormat fmt, Index w, Index h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const int c = texture_channels(fmt);
  if (fmt == TextureFormat::R32F || fmt == TextureFormat::RGBA32F) {
    Image<f32> img(w, h, c);
    std::uniform_real_distribution<float> d(-1.f, 2.f);
    for (Index y = 0; y < h; ++y)
      for (Index x = 0; x < w * c; ++x) img.row(y)[x] = d(rng);
    Texture2D t = Texture2D::from_image(img.cview());
    t.generate_mipmaps();
    return t;
  }
  Image<u8> img(w, h, c);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w * c; ++x) img.row(y)[x] = u8(rng() & 255);
  Texture2D t = Texture2D::from_image(img.cview());
  t.generate_mipmaps();
  return t;
}

TEST(Texture, SamplingMatchesReferenceForEveryMode) {
  const Wrap wraps[5] = {Wrap::Repeat, Wrap::ClampToEdge, Wrap::MirroredRepeat, Wrap::ClampToBorder,
                         Wrap::Clamp};
  const Filter filters[2] = {Filter::Nearest, Filter::Linear};
  const MipmapMode mips[3] = {MipmapMode::None, MipmapMode::Nearest, MipmapMode::Linear};
  const TextureFormat fmts[5] = {TextureFormat::R8, TextureFormat::RG8, TextureFormat::RGBA8,
                                 TextureFormat::R32F, TextureFormat::RGBA32F};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-2.5, 3.5), lod(-2.0, 8.0);
  int checks = 0;
  for (TextureFormat fmt : fmts) {
    const Texture2D tex = random_texture(fmt, 37, 20, 3 + int(fmt));  // odd, non-square
    for (Wrap ws : wraps)
      for (Wrap wt : wraps)
        for (Filter mag : filters)
          for (Filter min : filters)
            for (MipmapMode mip : mips) {
              Sampler s;
              s.wrap_s = ws;
              s.wrap_t = wt;
              s.mag_filter = mag;
              s.min_filter = min;
              s.mipmap = mip;
              s.border_colour = Vec4(0.25f, 0.5f, 0.75f, 1.f);
              s.lod_bias = 0.25f;
              s.max_lod = 4.5f;
              for (int i = 0; i < 40; ++i) {
                // Coordinates on a 1/4096 grid keep the float and double floor() in step.
                const float u = float(std::round(coord(rng) * 4096) / 4096);
                const float v = float(std::round(coord(rng) * 4096) / 4096);
                const float l = float(lod(rng));
                const Vec4 got = sample_lod(tex, s, Vec2(u, v), l);
                const RefTexel want = ref_sample(tex, s, u, v, l);
                for (int c = 0; c < 4; ++c)
                  ASSERT_NEAR(got[c], want.c[c], 2e-5)  // float vs double weights
                      << "fmt " << int(fmt) << " wrap " << int(ws) << "," << int(wt) << " mag "
                      << int(mag) << " min " << int(min) << " mip " << int(mip) << " at " << u
                      << "," << v << " lod " << l << " c " << c;
                ++checks;
              }
            }
  }
  EXPECT_EQ(checks, 5 * 25 * 4 * 3 * 40);
}

// sample_quad (one λ per quad; RGBA8 bilinear footprints four at a time in SIMD) gives each
// fragment the bits sample() gives it with the quad's coarse derivatives, on every Highway
// target: every format, wrap, filter and mipmap mode, with quads spanning from magnified to
// heavily minified (so footprints fall inside levels, across their edges and beyond the
// texture), a power-of-two and an odd size, and NaN and huge coordinates.
TEST(Texture, SampleQuadSameBitsAsPerFragment) {
  const Wrap wraps[5] = {Wrap::Repeat, Wrap::ClampToEdge, Wrap::MirroredRepeat, Wrap::ClampToBorder,
                         Wrap::Clamp};
  const Filter filters[2] = {Filter::Nearest, Filter::Linear};
  const MipmapMode mips[3] = {MipmapMode::None, MipmapMode::Nearest, MipmapMode::Linear};
  const TextureFormat fmts[3] = {TextureFormat::RGBA8, TextureFormat::R8, TextureFormat::RGBA32F};
  const Index sizes[2][2] = {{64, 32}, {37, 20}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> coord(-1.5f, 2.5f), unit(0.f, 1.f);
  int checks = 0, quads = 0;
  for (TextureFormat fmt : fmts)
    for (const auto& size : sizes) {
      const Texture2D tex = random_texture(fmt, size[0], size[1], 7 + int(fmt));
      for (Wrap ws : wraps)
        for (Wrap wt : wraps)
          for (Filter min : filters)
            for (MipmapMode mip : mips) {
              Sampler s;
              s.wrap_s = ws;
              s.wrap_t = wt;
              s.mag_filter = Filter::Linear;
              s.min_filter = min;
              s.mipmap = mip;
              s.border_colour = Vec4(0.25f, 0.5f, 0.75f, 1.f);
              for (int i = 0; i < 12; ++i) {
                // Derivatives from 1/64 texel to 8 texels per pixel.
                const float scale = std::exp2(9.f * unit(rng) - 6.f);
                const Vec2 dx(scale * (unit(rng) - 0.3f) / float(size[0]),
                              scale * (unit(rng) - 0.3f) / float(size[1]));
                const Vec2 dy(scale * (unit(rng) - 0.3f) / float(size[0]),
                              scale * (unit(rng) - 0.3f) / float(size[1]));
                Vec2 st[4];
                st[0] = Vec2(coord(rng), coord(rng));
                if (i == 10) st[0].x = std::numeric_limits<float>::quiet_NaN();
                if (i == 11) st[0].y = 3.0e9f;
                st[1] = st[0] + dx;
                st[2] = st[0] + dy;
                st[3] = st[0] + dx + dy;
                Vec4 want[4];
                for (int k = 0; k < 4; ++k)
                  want[k] = sample(tex, s, st[k], st[1] - st[0], st[2] - st[0]);
                vc::test::for_each_target([&] {
                  Vec4 got[4];
                  sample_quad(tex, s, st, got);
                  for (int k = 0; k < 4; ++k)
                    for (int c = 0; c < 4; ++c)
                      // Bits, not values: NaN coordinates must give the same channel too.
                      ASSERT_EQ(std::memcmp(&got[k][c], &want[k][c], sizeof(float)), 0)
                          << "fmt " << int(fmt) << " " << size[0] << "x" << size[1] << " wrap "
                          << int(ws) << "," << int(wt) << " min " << int(min) << " mip " << int(mip)
                          << " fragment " << k << " at " << st[k].x << "," << st[k].y << " channel "
                          << c << ": " << got[k][c] << " vs " << want[k][c];
                  ++checks;
                });
                ++quads;
              }
            }
    }
  EXPECT_EQ(quads, 3 * 2 * 25 * 2 * 3 * 12);
  EXPECT_GE(checks, quads);  // at least one target each
}

// sample_quads over batches that cross the kernel's groups of four quads and its 16-quad
// calls, each quad with its own λ (so one group mixes levels, one and two of them, and
// magnified quads), to the bits of sample() per fragment, on every target.
TEST(Texture, SampleQuadsSameBitsAsPerFragment) {
  const Wrap wraps[3] = {Wrap::Repeat, Wrap::ClampToEdge, Wrap::MirroredRepeat};
  const MipmapMode mips[3] = {MipmapMode::None, MipmapMode::Nearest, MipmapMode::Linear};
  const TextureFormat fmts[2] = {TextureFormat::RGBA8, TextureFormat::R8};
  const Index sizes[2][2] = {{64, 32}, {37, 20}};
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coord(-1.5f, 2.5f), unit(0.f, 1.f);
  int quads = 0, checks = 0;
  constexpr int kQuads = 19;
  for (TextureFormat fmt : fmts)
    for (const auto& size : sizes) {
      const Texture2D tex = random_texture(fmt, size[0], size[1], 3 + int(fmt));
      for (Wrap w : wraps)
        for (MipmapMode mip : mips)
          for (Filter min : {Filter::Linear, Filter::Nearest}) {
            Sampler s;
            s.wrap_s = w;
            s.wrap_t = w == Wrap::Repeat ? Wrap::ClampToEdge : Wrap::Repeat;
            s.mag_filter = Filter::Linear;
            s.min_filter = min;
            s.mipmap = mip;
            Vec2 st[kQuads][4];
            for (int q = 0; q < kQuads; ++q) {
              // Derivatives from 1/16 texel to 16 texels per pixel; the middle of the texture
              // half the time, so that most quads' footprints are inside their levels.
              const float scale = std::exp2(8.f * unit(rng) - 4.f);
              const Vec2 dx(scale * (unit(rng) - 0.3f) / float(size[0]),
                            scale * (unit(rng) - 0.3f) / float(size[1]));
              const Vec2 dy(scale * (unit(rng) - 0.3f) / float(size[0]),
                            scale * (unit(rng) - 0.3f) / float(size[1]));
              st[q][0] = q % 2 ? Vec2(0.3f + 0.4f * unit(rng), 0.3f + 0.4f * unit(rng))
                               : Vec2(coord(rng), coord(rng));
              if (q == 5) st[q][0].y = std::numeric_limits<float>::quiet_NaN();
              st[q][1] = st[q][0] + dx;
              st[q][2] = st[q][0] + dy;
              st[q][3] = st[q][0] + dx + dy;
            }
            for (int count : {kQuads, 3, 1}) {
              vc::test::for_each_target([&] {
                Vec4 got[kQuads][4];
                sample_quads(tex, s, count, st, got);
                for (int q = 0; q < count; ++q)
                  for (int k = 0; k < 4; ++k) {
                    const Vec4 want =
                        sample(tex, s, st[q][k], st[q][1] - st[q][0], st[q][2] - st[q][0]);
                    for (int c = 0; c < 4; ++c)
                      ASSERT_EQ(std::memcmp(&got[q][k][c], &want[c], sizeof(float)), 0)
                          << "fmt " << int(fmt) << " " << size[0] << "x" << size[1] << " wrap "
                          << int(w) << " mip " << int(mip) << " quad " << q << " of " << count
                          << " fragment " << k << " channel " << c << ": " << got[q][k][c] << " vs "
                          << want[c];
                  }
                ++checks;
              });
              quads += count;
            }
          }
    }
  EXPECT_EQ(quads, 2 * 2 * 3 * 3 * 2 * (kQuads + 3 + 1));
  EXPECT_GE(checks, 2 * 2 * 3 * 3 * 2 * 3);  // at least one target each
}

// The SIMD kernel really filters interior footprints (on every target with 4-lane vectors),
// to the scalar filter's bits, declines a quad with a footprint across the level's edge and
// leaves a quad of count 0 alone, also in the second group of four.
TEST(Texture, QuadKernelFiltersInteriorFootprints) {
  const Texture2D tex = random_texture(TextureFormat::RGBA8, 64, 32, 3);
  detail::QuadLevels one{};
  one.level[0] = {tex.texels8(0), 64, 32};
  one.count = 1;
  const float inside[8] = {0.3f, 0.4f, 0.31f, 0.4f, 0.3f, 0.43f, 0.31f, 0.43f};
  float edge[8];
  std::copy(inside, inside + 8, edge);
  edge[6] = 0.001f;  // fragment 3's footprint starts at texel -1 (ClampToEdge)
  // Quads 0, 2, 5 inside, 1 and 4 across the edge, 3 of count 0.
  detail::QuadLevels levels[6] = {one, one, one, one, one, one};
  levels[3].count = 0;
  float st[6 * 8];
  for (int q = 0; q < 6; ++q) std::copy(inside, inside + 8, st + 8 * q);
  std::copy(edge, edge + 8, st + 8);
  std::copy(edge, edge + 8, st + 32);
  Sampler s;
  s.min_filter = s.mag_filter = Filter::Linear;
  s.mipmap = MipmapMode::None;
  vc::test::for_each_target([&] {
    const bool simd = hwy::SupportedTargets() != HWY_SCALAR;
    float out[6 * 16] = {};
    ASSERT_EQ(detail::bilinear_quads_rgba8(levels, 6, false, false, st, out),
              simd ? 0b100101u : 0u);
    if (simd)
      for (int q : {0, 2, 5})
        for (int k = 0; k < 4; ++k) {
          const Vec4 want = sample_lod(tex, s, Vec2(inside[2 * k], inside[2 * k + 1]), 0.f);
          for (int c = 0; c < 4; ++c)
            EXPECT_EQ(out[16 * q + 4 * k + c], want[c]) << q << " " << k << " " << c;
        }
    for (int i = 16; i < 32; ++i) EXPECT_EQ(out[i], 0.f);  // quad 1 left alone
  });
  // Under Repeat a footprint from the last column (row) to the first is the kernel's too.
  float wrap[8];
  std::copy(inside, inside + 8, wrap);
  wrap[2] = 0.999f;            // fragment 1: texel 63 and texel 0
  wrap[5] = 0.995f;            // fragment 2: row 31 and row 0
  wrap[6] = wrap[7] = 0.999f;  // fragment 3: both
  Sampler r = s;
  r.wrap_s = r.wrap_t = Wrap::Repeat;
  vc::test::for_each_target([&] {
    const bool simd = hwy::SupportedTargets() != HWY_SCALAR;
    float out[16] = {};
    ASSERT_EQ(detail::bilinear_quads_rgba8(&one, 1, true, true, wrap, out), simd ? 1u : 0u);
    if (simd)
      for (int k = 0; k < 4; ++k) {
        const Vec4 want = sample_lod(tex, r, Vec2(wrap[2 * k], wrap[2 * k + 1]), 0.f);
        for (int c = 0; c < 4; ++c) EXPECT_EQ(out[4 * k + c], want[c]) << k << " " << c;
      }
  });
}

TEST(Texture, LevelOfDetailFromDerivatives) {
  const Texture2D t(TextureFormat::RGBA8, 256, 128);
  // One texel per pixel along x: rho = 1, lambda = 0.
  EXPECT_FLOAT_EQ(texture_lod(t, Vec2(1.f / 256, 0), Vec2(0, 1.f / 128)), 0.f);
  // Four texels per pixel in y dominates: lambda = 2.
  EXPECT_FLOAT_EQ(texture_lod(t, Vec2(1.f / 256, 0), Vec2(0, 4.f / 128)), 2.f);
  // Diagonal: |(3, 4)| = 5 texels.
  EXPECT_NEAR(texture_lod(t, Vec2(3.f / 256, 4.f / 128), Vec2(0, 0)), std::log2(5.f), 1e-6f);
}

TEST(Texture, MipmapChainSizesAndBoxFilter) {
  Image<u8> img(5, 3, 1);
  for (Index y = 0; y < 3; ++y)
    for (Index x = 0; x < 5; ++x) img.at(x, y) = u8(10 * (y * 5 + x));
  Texture2D t = Texture2D::from_image(img.cview());
  t.generate_mipmaps();
  ASSERT_EQ(t.levels(), 3);  // 5×3, 2×1, 1×1
  EXPECT_EQ(t.width(1), 2);
  EXPECT_EQ(t.height(1), 1);
  EXPECT_EQ(t.width(2), 1);
  // Level 1 texel 0 averages (0,0),(1,0),(0,1),(1,1): (0 + 10 + 50 + 60) / 4 = 30.
  EXPECT_NEAR(t.fetch(1, 0, 0).x * 255.f, 30.f, 1e-3f);
}

TEST(Texture, FormatsExpandLikeGl) {
  Image<u8> rg(1, 1, 2);
  rg.at(0, 0, 0) = 51;
  rg.at(0, 0, 1) = 102;
  const Texture2D t = Texture2D::from_image(rg.cview());
  EXPECT_EQ(t.format(), TextureFormat::RG8);
  const Vec4 c = t.fetch(0, 0, 0);
  EXPECT_FLOAT_EQ(c.x, 0.2f);
  EXPECT_FLOAT_EQ(c.y, 0.4f);
  EXPECT_EQ(c.z, 0.f);
  EXPECT_EQ(c.w, 1.f);
}

TEST(Texture, BadSizesThrow) {
  EXPECT_THROW(Texture2D(TextureFormat::RGBA8, 0, 4), Error);
  EXPECT_THROW(Texture2D(TextureFormat::RGBA8, 4, -1), Error);
  EXPECT_THROW(Texture2D(TextureFormat::RGBA8, 100000, 4), Error);
  EXPECT_THROW(Texture2D(TextureFormat::RGBA32F, 16384, 16384), Error);  // 4 GiB > limit
  Texture2D t(TextureFormat::R8, 4, 4);
  std::vector<u8> small(3);
  EXPECT_THROW(t.set_level(0, small.data(), small.size()), Error);
  EXPECT_THROW(t.set_level(5, small.data(), small.size()), Error);
  Image<u8> empty;
  EXPECT_THROW(Texture2D::from_image(empty.cview()), Error);
}

}  // namespace
}  // namespace vc::pipeline::test
