#pragma once
// gluBuild2DMipmaps (GLU 1.3 §3.2): a complete mipmap chain from one image.
//
// As Mesa's libGLU does it: a side that is not a power of two is first rescaled to
// glu_power_of_two(side) — the power of two nearest to it in GLU's sense: 3·2^k .. 4·2^k - 1
// round up to 4·2^k, others down (5 -> 4, 6 -> 8, 100 -> 128, 90 -> 64) — with an
// area-weighted box filter, truncated (gluScaleImage); then each level is the 2×2 box average of
// the one above, rounded ((a + b + c + d + 2) / 4); once a side reaches 1 the other is halved with
// pairs, truncated ((a + b) / 2, as libGLU's halve1Dimage), down to 1×1.
//
// Input u8 with 1, 2, 3 or 4 channels (3 become RGBA with alpha 255, as a GL_RGB texture
// reads alpha 1); image row 0 becomes t = 0 as with glTexImage2D. Throws vc::Error for an
// empty image or a side above pipeline::kMaxTextureSide.

#include <vector>

#include "vc/core/image.hpp"
#include "vc/pipeline/texture.hpp"

namespace vc::glu {

// GLU's power of two for a side n >= 1 (see above).
Index glu_power_of_two(Index n);

// The levels 0 .. log2(max side) as images of the texture's channel count (1, 2 or 4).
std::vector<Image<u8>> build_2d_mipmap_levels(ImageView<const u8> image);

// The same as a texture with every level set, ready for a mipmapped sampler.
pipeline::Texture2D build_2d_mipmaps(ImageView<const u8> image);

}  // namespace vc::glu
