// The fast paths of the rasteriser and front end against the scalar reference loops
// (detail::set_use_reference_rasteriser): the same frames, byte for byte, over random
// triangles of every size (1 pixel to beyond the screen, so both the int32 and the int64 edge
// paths run), crossing tile edges, in perspective, with every colour path (replace, the
// SrcAlpha blend, other blends, colour masks, a float attachment), depth functions, stencil,
// overdraw counting, a texture (derivatives of helper lanes) and a discarding program. The
// fast paths run on every Highway target this machine has (the 8×8 block kernels of
// rasterise_block_hwy.cpp are SIMD), the reference once.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <string>

#include "../support/hwy_targets.hpp"
#include "programs.hpp"
#include "vc/core/parallel.hpp"
#include "vc/pipeline/detail/rasterise_block.hpp"
#include "vc/pipeline/triangle_setup.hpp"

namespace vc::pipeline::test {
namespace {

struct TexVertex {
  Vec4 position;
  Vec4 colour;
  Vec2 st;
};

struct TexUniforms {
  const Texture2D* texture = nullptr;
  Sampler sampler;
};

// Modulates colour by a trilinear texture lookup; discards texels whose red is below 0.1 when
// kDiscard (late depth test).
template <bool kDiscard>
struct TexProgram {
  using Uniforms = TexUniforms;
  struct Varyings {
    Vec2 st;
    Vec4 colour;  // at float 2: colour_varying programs below say so
  };
  static constexpr bool may_discard = kDiscard;
  static constexpr bool writes_depth = false;
  Vec4 vertex(const TexVertex& v, Varyings& out, const Uniforms&) const {
    out.colour = v.colour;
    out.st = v.st;
    return v.position;
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>& ctx, const Uniforms& u,
                Vec4& colour) const {
    const Vec4 t =
        sample(*u.texture, u.sampler, in.st, ctx.dx(&Varyings::st), ctx.dy(&Varyings::st));
    colour = in.colour * t;
    return !kDiscard || t.x >= 0.1f;
  }
};

// The same program shading whole quads (fragment_quad, sample_quad): the fast rasteriser
// calls it, the reference calls fragment() per lane.
template <bool kDiscard>
struct TexQuadProgram : TexProgram<kDiscard> {
  using Varyings = typename TexProgram<kDiscard>::Varyings;
  using Uniforms = TexUniforms;
  unsigned fragment_quad(QuadContext<Varyings>& ctx, const Uniforms& u, Vec4 (&colour)[4]) const {
    const Vec2 st[4] = {ctx.quad[0].st, ctx.quad[1].st, ctx.quad[2].st, ctx.quad[3].st};
    Vec4 t[4];
    sample_quad(*u.texture, u.sampler, st, t);
    unsigned kept = 0;
    for (int k = 0; k < 4; ++k) {
      colour[k] = ctx.quad[k].colour * t[k];
      if (!kDiscard || t[k].x >= 0.1f) kept |= 1u << k;
    }
    return kept;
  }
};

// The same program shading a block's live quads in one call (fragment_quads, sample_quads),
// using the batch's positions and depths too: the fast rasteriser calls it, the reference
// calls fragment() per lane. With kInPlace the coordinates are read in place from the batch
// (sample_quads of a QuadBatch and a member: 6 floats a fragment, so the strided read), else
// copied into an array first.
template <bool kDiscard, bool kInPlace = false>
struct TexBatchProgram : TexProgram<kDiscard> {
  using Varyings = typename TexProgram<kDiscard>::Varyings;
  using Uniforms = TexUniforms;
  void fragment_quads(QuadBatch<Varyings>& b, const Uniforms& u) const {
    Vec4 t[QuadBatch<Varyings>::kMaxQuads][4];
    if constexpr (kInPlace) {
      sample_quads(*u.texture, u.sampler, b, &Varyings::st, t);
    } else {
      Vec2 st[QuadBatch<Varyings>::kMaxQuads][4];
      for (int q = 0; q < b.count; ++q)
        for (int k = 0; k < 4; ++k) st[q][k] = b.quad[q][k].st;
      sample_quads(*u.texture, u.sampler, b.count, st, t);
    }
    for (int q = 0; q < b.count; ++q)
      for (int k = 0; k < 4; ++k) {
        b.colour[q][k] = b.quad[q][k].colour * t[q][k];
        if (kDiscard && t[q][k].x < 0.1f) b.kept[q] &= ~(1u << k);
      }
  }
};
template <bool kDiscard>
using TexInPlaceBatchProgram = TexBatchProgram<kDiscard, true>;

// Texture only, with st the only varying (2 floats: the packed layout, as the bench's and an
// application's simplest textured program), and its batch entry sampling in place into the
// batch's colours.
struct StProgram {
  using Uniforms = TexUniforms;
  struct Varyings {
    Vec2 st;
  };
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;
  Vec4 vertex(const TexVertex& v, Varyings& out, const Uniforms&) const {
    out.st = v.st;
    return v.position;
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>& ctx, const Uniforms& u,
                Vec4& colour) const {
    colour = sample(*u.texture, u.sampler, in.st, ctx.dx(&Varyings::st), ctx.dy(&Varyings::st));
    return true;
  }
};
struct StBatchProgram : StProgram {
  void fragment_quads(QuadBatch<Varyings>& b, const Uniforms& u) const {
    sample_quads(*u.texture, u.sampler, b, &Varyings::st, b.colour);
  }
};

// Gouraud shading: the colour is the varying, unchanged; with kSays it tells the rasteriser so
// (colour_varying), which then writes the blocks of larger triangles without fragment().
template <bool kSays>
struct GouraudProgram : TexProgram<false> {
  bool fragment(const Varyings& in, FragmentContext<Varyings>&, const Uniforms&,
                Vec4& colour) const {
    colour = in.colour;
    return true;
  }
};
template <>
struct GouraudProgram<true> : GouraudProgram<false> {
  static constexpr int colour_varying = 2;
};

// fragment_quads' context against fragment()'s: colour from gl_FragCoord (x, y, z, w), so
// that a wrong position or depth of any lane in a batch changes the bytes.
struct CoordProgram : GouraudProgram<false> {
  static Vec4 shade(const Vec4& c, const Vec4& frag_coord) {
    return Vec4(frag_coord.x / 301.f, frag_coord.y / 203.f, frag_coord.z, frag_coord.w * c.w);
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>& ctx, const Uniforms&,
                Vec4& colour) const {
    colour = shade(in.colour, ctx.frag_coord);
    return true;
  }
};
struct CoordBatchProgram : CoordProgram {
  void fragment_quads(QuadBatch<Varyings>& b, const Uniforms&) const {
    for (int q = 0; q < b.count; ++q)
      for (int k = 0; k < 4; ++k) b.colour[q][k] = shade(b.quad[q][k].colour, b.frag_coord(q, k));
  }
};

Texture2D checker_texture() {
  Image<u8> img(64, 64, 4);
  for (Index y = 0; y < 64; ++y)
    for (Index x = 0; x < 64; ++x) {
      img.at(x, y, 0) = u8((x * 4) ^ (y * 3));
      img.at(x, y, 1) = u8(((x / 8 + y / 8) % 2) * 255);
      img.at(x, y, 2) = u8(x * 4);
      img.at(x, y, 3) = u8(128 + y);
    }
  Texture2D t = Texture2D::from_image(img.cview());
  t.generate_mipmaps();
  return t;
}

// Random triangles: many small ones, some large, a few far larger than the screen; w varies so
// interpolation is perspective-correct, z spreads so depth tests both pass and fail.
std::vector<TexVertex> random_triangles(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<TexVertex> v;
  for (int i = 0; i < count; ++i) {
    const float r = u(rng);
    const float size = r < 0.7f ? 0.01f + 0.05f * u(rng) : r < 0.95f ? 0.5f * u(rng) : 6.f;
    const float cx = 2.4f * u(rng) - 1.2f, cy = 2.4f * u(rng) - 1.2f, cz = 1.8f * u(rng) - 0.9f;
    for (int k = 0; k < 3; ++k) {
      const float w = 0.5f + 2.f * u(rng);
      const Vec4 p(cx + size * (u(rng) - 0.5f), cy + size * (u(rng) - 0.5f),
                   cz + 0.2f * (u(rng) - 0.5f), 1.f);
      v.push_back({Vec4(p.x * w, p.y * w, p.z * w, w),
                   Vec4(u(rng), u(rng), u(rng), 0.2f + 0.8f * u(rng)),
                   Vec2(4.f * u(rng) - 2.f, 4.f * u(rng) - 2.f)});
    }
  }
  return v;
}

struct Bytes {
  std::vector<u8> colour;
  std::vector<float> colour32;
  std::vector<float> depth;
  std::vector<u8> stencil;
  std::vector<u16> overdraw;
  bool operator==(const Bytes& o) const {
    const auto same_f = [](const std::vector<float>& a, const std::vector<float>& b) {
      // memcmp of an empty vector's data() would pass a null pointer (undefined behaviour).
      return a.size() == b.size() &&
             (a.empty() || std::memcmp(a.data(), b.data(), a.size() * 4) == 0);
    };
    return colour == o.colour && same_f(colour32, o.colour32) && same_f(depth, o.depth) &&
           stencil == o.stencil && overdraw == o.overdraw;
  }
};

template <class P>
Bytes render(const DrawState& s, bool float_attachment, bool overdraw, bool reference,
             unsigned seed, int threads) {
  detail::set_use_reference_rasteriser(reference);
  set_threads(threads);
  const int W = 301, H = 203;  // not multiples of the tile size
  FramebufferDesc desc{W, H};
  if (float_attachment) desc.colour = {ColourFormat::RGBA8, ColourFormat::RGBA32F};
  Framebuffer fb(desc);
  fb.clear_colour({0.2f, 0.3f, 0.4f, 0.5f});
  fb.enable_overdraw(overdraw);
  const Texture2D tex = checker_texture();
  TexUniforms u{&tex, {}};
  u.sampler.min_filter = Filter::Linear;
  const std::vector<TexVertex> v = random_triangles(seed, 1500);
  draw(fb, s, P{}, std::span<const TexVertex>(v), u);
  Bytes b;
  b.colour.assign(fb.colour8(0), fb.colour8(0) + W * H * 4);
  if (float_attachment) b.colour32.assign(fb.colour32(1), fb.colour32(1) + W * H * 4);
  b.depth.assign(fb.depth(), fb.depth() + W * H);
  b.stencil.assign(fb.stencil(), fb.stencil() + W * H);
  if (overdraw) b.overdraw.assign(fb.overdraw(), fb.overdraw() + W * H);
  detail::set_use_reference_rasteriser(false);
  set_threads(0);
  return b;
}

struct Case {
  const char* name;
  DrawState state;
  bool float_attachment = false;
  bool overdraw = false;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  DrawState base = full_viewport(301, 203);
  c.push_back({"replace, no depth", base});
  DrawState d = base;
  d.depth_test = true;
  for (CompareFunc f :
       {CompareFunc::Less, CompareFunc::LessEqual, CompareFunc::Greater, CompareFunc::NotEqual,
        CompareFunc::Always, CompareFunc::Never, CompareFunc::Equal, CompareFunc::GreaterEqual}) {
    d.depth_func = f;
    c.push_back({"depth", d});
  }
  d.depth_func = CompareFunc::Less;
  d.depth_write = false;
  c.push_back({"depth, no write", d});
  d.depth_write = true;
  DrawState b = d;
  b.blend.enabled = true;
  b.blend.src_rgb = b.blend.src_alpha = BlendFactor::SrcAlpha;
  b.blend.dst_rgb = b.blend.dst_alpha = BlendFactor::OneMinusSrcAlpha;
  c.push_back({"blend src alpha", b});
  DrawState b2 = b;
  b2.blend.dst_alpha = BlendFactor::One;
  c.push_back({"blend other alpha", b2});
  DrawState b3 = b;
  b3.blend.equation_rgb = BlendEquation::ReverseSubtract;
  c.push_back({"blend reverse subtract", b3});
  DrawState m = d;
  m.colour_mask = {true, false, true, true};
  c.push_back({"colour mask", m});
  DrawState st = d;
  st.stencil.enabled = true;
  st.stencil.func = CompareFunc::NotEqual;
  st.stencil.ref = 3;
  st.stencil.pass = StencilOp::IncrementWrap;
  st.stencil.depth_fail = StencilOp::Invert;
  c.push_back({"stencil", st});
  c.push_back({"float attachment", b, true});
  c.push_back({"overdraw", d, false, true});
  DrawState sc = b;
  sc.scissor = Rect{37, 21, 190, 130};
  sc.cull = CullMode::Back;
  c.push_back({"scissor and cull", sc});
  return c;
}

TEST(FastPath, SameBytesAsReference) {
  unsigned seed = 1;
  for (const Case& k : cases()) {
    SCOPED_TRACE(k.name);
    const Bytes ref =
        render<TexProgram<false>>(k.state, k.float_attachment, k.overdraw, true, seed, 1);
    vc::test::for_each_target([&] {
      const Bytes fast1 =
          render<TexProgram<false>>(k.state, k.float_attachment, k.overdraw, false, seed, 1);
      EXPECT_TRUE(ref == fast1);
    });
    const Bytes fast2 =
        render<TexProgram<false>>(k.state, k.float_attachment, k.overdraw, false, seed, 2);
    EXPECT_TRUE(ref == fast2);
    ++seed;
  }
}

// Every case drawn by the reference rasteriser with Ref, and on the fast path with Fast (a
// program with a fast entry Ref lacks; every target, 2 threads) and with Ref (7 threads):
// the same bytes.
template <class Ref, class Fast>
void expect_same_bytes_as_reference(unsigned seed) {
  for (const Case& k : cases()) {
    SCOPED_TRACE(k.name);
    const Bytes ref = render<Ref>(k.state, k.float_attachment, k.overdraw, true, seed, 1);
    vc::test::for_each_target([&] {
      EXPECT_TRUE(ref == render<Fast>(k.state, k.float_attachment, k.overdraw, false, seed, 2));
    });
    EXPECT_TRUE(ref == render<Ref>(k.state, k.float_attachment, k.overdraw, false, seed, 7));
    ++seed;
  }
}

// The discarding TexProgram drawn by the reference, and Fast (TexProgram<true> or one with a
// fast entry) on the fast path on every target: the same bytes, case by case.
template <class Fast>
void expect_discarding_same_bytes(const std::vector<Case>& which, int threads) {
  for (const Case& k : which) {
    SCOPED_TRACE(std::string("discarding, ") + k.name);
    const Bytes ref = render<TexProgram<true>>(k.state, k.float_attachment, k.overdraw, true, 9, 1);
    vc::test::for_each_target([&] {
      EXPECT_TRUE(ref == render<Fast>(k.state, k.float_attachment, k.overdraw, false, 9, threads));
    });
  }
}

// Discarding programs with a quad entry: a case without and one with stencil (late tests).
std::vector<Case> discarding_quad_cases() {
  const std::vector<Case> all = cases();
  EXPECT_EQ(std::string(all[14].name), "stencil");
  EXPECT_TRUE(all[1].state.depth_func == CompareFunc::Less);
  return {all[1], all[14]};
}

TEST(FastPath, DiscardingProgramSameBytesAsReference) {
  expect_discarding_same_bytes<TexProgram<true>>(cases(), 3);
}

TEST(FastPath, QuadProgramSameBytesAsReference) {
  static_assert(detail::has_fragment_quad<TexQuadProgram<false>>());
  static_assert(!detail::has_fragment_quad<TexProgram<false>>());
  expect_same_bytes_as_reference<TexProgram<false>, TexQuadProgram<false>>(21);
  expect_discarding_same_bytes<TexQuadProgram<true>>(discarding_quad_cases(), 1);
}

TEST(FastPath, BatchProgramSameBytesAsReference) {
  static_assert(detail::has_fragment_quads<TexBatchProgram<false>>());
  static_assert(!detail::has_fragment_quads<TexQuadProgram<false>>());
  expect_same_bytes_as_reference<TexProgram<false>, TexBatchProgram<false>>(41);
  expect_same_bytes_as_reference<CoordProgram, CoordBatchProgram>(51);
  expect_discarding_same_bytes<TexBatchProgram<true>>(discarding_quad_cases(), 1);
}

// The batch entry that reads st in place (sample_quads of a QuadBatch): the same bytes as the
// same program through fragment(), with st alone (packed) and beside a colour (strided).
TEST(FastPath, InPlaceSamplingBatchProgramSameBytesAsReference) {
  static_assert(detail::has_fragment_quads<StBatchProgram>());
  expect_same_bytes_as_reference<StProgram, StBatchProgram>(61);
  expect_same_bytes_as_reference<TexProgram<false>, TexInPlaceBatchProgram<false>>(71);
  expect_discarding_same_bytes<TexInPlaceBatchProgram<true>>(discarding_quad_cases(), 1);
}

TEST(FastPath, ColourVaryingProgramSameBytesAsReference) {
  static_assert(detail::colour_varying_of<GouraudProgram<true>>() == 2);
  static_assert(detail::colour_varying_of<GouraudProgram<false>>() == -1);
  expect_same_bytes_as_reference<GouraudProgram<false>, GouraudProgram<true>>(61);
}

// The blend of the block writes takes stored / 255 as c · hi + c · lo in float, with
// hi = 0x1.01p-8 and lo = float(1/255.0 - hi): the correctly rounded quotient for every byte
// (a float multiply by 1/255.f is not: it misses by an ulp for about half of them, which the
// test counts so that the check can fail).
TEST(FastPath, BlockBlendReadsEveryStoredByteExactly) {
  int float_misses = 0;
  for (int c = 0; c < 256; ++c) {
    // volatile: computed at run time, one rounding per operation, like the kernel
    const volatile float hi = 0x1.01p-8f, lo = float(1.0 / 255.0 - double(0x1.01p-8f));
    const volatile float kf = 1.f / 255.f;
    const volatile float c_hi = float(c) * hi, c_lo = float(c) * lo;
    EXPECT_EQ(float(c_hi + c_lo), float(c) / 255.f) << c;
    float_misses += float(c) * kf != float(c) / 255.f;
  }
  EXPECT_GT(float_misses, 0);
  // And the kernel over all 256 stored values (64 pixels × 4 channels) for a few source
  // alphas, against the scalar blend of rasterise.hpp's write_colour_fast.
  for (const float alpha : {0.f, 0.3f, 0.5f, 0.77f, 1.f}) {
    alignas(64) float colour[256];
    for (int i = 0; i < 256; ++i)
      colour[i] = i % 4 == 3 ? alpha : float((i * 37) % 101) / 100.f * 1.2f - 0.1f;
    u8 want[256];
    for (int i = 0; i < 256; ++i) {
      const float* src = colour + (i & ~3);
      const auto clamp01 = [](float v) { return std::min(std::max(v, 0.f), 1.f); };
      const float fs = clamp01(src[3]);
      want[i] = unorm8_branchless(clamp01(src[i & 3]) * fs + float(i) / 255.f * (1.f - fs));
    }
    vc::test::for_each_target([&] {
      u8 block[256];
      for (int i = 0; i < 256; ++i) block[i] = u8(i);  // rows of 32 bytes
      detail::write_block_rgba8(colour, ~std::uint64_t(0), block, 32, true);
      for (int i = 0; i < 256; ++i) ASSERT_EQ(block[i], want[i]) << "alpha " << alpha << " " << i;
    });
  }
}

// The scene really exercises both edge widths: a small triangle sets up with int32 edges, a
// screen-sized one with int64.
TEST(FastPath, BothEdgeWidthsOccur) {
  const detail::PixelRect clip{0, 0, 1919, 1079};
  detail::TriangleSetup t{};
  const WindowVertex small[3] = {
      {10.f, 10.f, 0.f, 1.f}, {40.f, 12.f, 0.f, 1.f}, {20.f, 50.f, 0.f, 1.f}};
  ASSERT_TRUE(setup_triangle(small, 0.f, clip, t));
  EXPECT_TRUE(t.small);
  const WindowVertex big[3] = {
      {0.f, 0.f, 0.f, 1.f}, {1920.f, 0.f, 0.f, 1.f}, {0.f, 1080.f, 0.f, 1.f}};
  ASSERT_TRUE(setup_triangle(big, 0.f, clip, t));
  EXPECT_FALSE(t.small);
  // The bound itself: 2 W H + 512 (W + H) < 2^30 in 1/256 pixels, about 90 × 90 pixels.
  const WindowVertex edge[3] = {{0.f, 0.f, 0.f, 1.f}, {85.f, 0.f, 0.f, 1.f}, {0.f, 85.f, 0.f, 1.f}};
  ASSERT_TRUE(setup_triangle(edge, 0.f, clip, t));
  EXPECT_TRUE(t.small);
  const WindowVertex over[3] = {{0.f, 0.f, 0.f, 1.f}, {95.f, 0.f, 0.f, 1.f}, {0.f, 95.f, 0.f, 1.f}};
  ASSERT_TRUE(setup_triangle(over, 0.f, clip, t));
  EXPECT_FALSE(t.small);
}

}  // namespace
}  // namespace vc::pipeline::test
