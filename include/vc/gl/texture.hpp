#pragma once
// Texture objects of fixed-function GL (OpenGL 2.1 §3.8): 1D and 2D images with their mipmap
// levels in GL's base internal formats, the parameters glTexParameter sets, and what a draw
// samples (a pipeline::Texture2D and pipeline::Sampler built from them when first needed after a
// change).
//
// Texels are kept as RGBA8 holding what GL's texture fetch returns for the base format
// (table 3.20): ALPHA (0, 0, 0, A), LUMINANCE (L, L, L, 1), LUMINANCE_ALPHA (L, L, L, A),
// INTENSITY (I, I, I, I), RGB (R, G, B, 1), RGBA. The texture environment (TexEnv) then treats
// each base format as GL's table 3.22 says, so it also needs the base format. Every internal
// format keeps 8 bits per component; a 1D texture is a 2D texture of height 1 sampled at t = 1/2.

#include <memory>
#include <span>
#include <vector>

#include "vc/core/image.hpp"
#include "vc/math/vec.hpp"
#include "vc/pipeline/sampler.hpp"
#include "vc/pipeline/texture.hpp"

namespace vc::gl {

enum class TexTarget { Tex1D, Tex2D };
enum class BaseFormat { Alpha, Luminance, LuminanceAlpha, Intensity, RGB, RGBA };
// GL's six minification filters.
enum class MinFilter {
  Nearest,
  Linear,
  NearestMipmapNearest,
  LinearMipmapNearest,
  NearestMipmapLinear,
  LinearMipmapLinear
};

// The largest level: log2(kMaxTextureSide).
inline constexpr int kMaxTextureLevel = 14;

// Whether a base format has colour (R, G, B or L, I) and alpha (A or I) components.
constexpr bool has_colour(BaseFormat f) {
  return f != BaseFormat::Alpha;
}
constexpr bool has_alpha(BaseFormat f) {
  return f == BaseFormat::Alpha || f == BaseFormat::LuminanceAlpha || f == BaseFormat::Intensity ||
         f == BaseFormat::RGBA;
}

// One level's image: width × height texels (height 1 for 1D); width 0 when the level has none.
struct TexImage {
  Index width = 0, height = 0;
  BaseFormat base = BaseFormat::RGBA;
  int internal_format = 0;  // the caller's name for the format (GL's enum), kept for queries
  std::vector<u8> texels;   // RGBA8 as the fetch returns it (see above), row 0 first
};

struct TexParams {
  pipeline::Wrap wrap_s = pipeline::Wrap::Repeat, wrap_t = pipeline::Wrap::Repeat;
  MinFilter min_filter = MinFilter::NearestMipmapLinear;
  pipeline::Filter mag_filter = pipeline::Filter::Linear;
  math::Vec4 border{0.f, 0.f, 0.f, 0.f};  // clamped to [0, 1]
  float min_lod = -1000.f, max_lod = 1000.f;
  int base_level = 0, max_level = 1000;
  float priority = 1.f;  // [0, 1], kept (every texture is resident)
};

struct TextureObject {
  TexTarget target = TexTarget::Tex2D;
  TexParams params;
  std::vector<TexImage> levels;  // index = level; missing levels have width 0

  const TexImage* level(int l) const {
    return l >= 0 && l < int(levels.size()) && levels[std::size_t(l)].width > 0
               ? &levels[std::size_t(l)]
               : nullptr;
  }
  // The texture as a draw samples it: the levels from the base level to the last one GL's
  // completeness rule takes (§3.8.10), with the sampler of the parameters. texture is null when
  // the object is incomplete for its filters (GL then draws as if texturing were off).
  struct Sampled {
    std::shared_ptr<const pipeline::Texture2D> texture;
    pipeline::Sampler sampler;
    BaseFormat base = BaseFormat::RGBA;
  };
  const Sampled& sampled() const;
  // A level or a parameter changed: sampled() builds again.
  void changed() { sampled_valid_ = false; }

 private:
  mutable Sampled sampled_;
  mutable bool sampled_valid_ = false;
};

// Stores one texel given as RGBA after GL's unpacking (§3.6) in base format f, as the fetch
// returns it: L and I take R, A takes A (table 3.15), the rest as above.
void store_texel(BaseFormat f, const u8* rgba, u8* out);

// glGetTexImage's RGBA of a stored texel (§6.1.4, table 6.1): L and I come back as R with
// G = B = 0, missing alpha as 1.
void fetch_for_query(BaseFormat f, const u8* stored, float* rgba);

}  // namespace vc::gl
