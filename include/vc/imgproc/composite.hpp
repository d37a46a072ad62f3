#pragma once
// Porter & Duff's compositing ("Compositing Digital Images", 1984): the twelve operators and
// "plus", with straight or premultiplied alpha, as pixman and Cairo define them.
//
// Every operator is  result = A·Fa + B·Fb  on premultiplied colours (alpha likewise), with
//   Fa ∈ {0, 1, αB, 1 − αB} and Fb ∈ {0, 1, αA, 1 − αA}:
//   clear 0,0   src 1,0   dst 0,1   over 1,1−αA   dst-over 1−αB,1   in αB,0   dst-in 0,αA
//   out 1−αB,0   dst-out 0,1−αA   atop αB,1−αA   dst-atop 1−αB,αA   xor 1−αB,1−αA   plus 1,1
// and the sum saturates at full scale. Integer types compute each product rounded to nearest
// (x·f / 255 for u8, / 65535 for u16) and then add, as pixman does, so premultiplied u8
// results equal pixman's bit for bit. Straight alpha computes in float and rounds once:
//   αR = αA·Fa + αB·Fb,  cR = (cA·αA·Fa + cB·αB·Fb) / αR  (0 where αR = 0).

#include <optional>
#include <string_view>

#include "vc/core/image.hpp"
#include "vc/raster/geometry.hpp"

namespace vc::imgproc {

enum class CompositeOp {
  Clear,
  Src,
  Dst,
  Over,
  DstOver,
  In,
  DstIn,
  Out,
  DstOut,
  Atop,
  DstAtop,
  Xor,
  Plus
};
enum class AlphaMode { Straight, Premultiplied };

// "clear", "src", "dst", "over", "dst-over", "in", "dst-in", "out", "dst-out", "atop",
// "dst-atop", "xor", "plus".
std::optional<CompositeOp> parse_composite_op(std::string_view name);
std::string_view composite_op_name(CompositeOp op);

// dst = a OP b. Layouts: grey (1), grey+alpha (2), RGB (3), RGBA (4); a layout without
// alpha is opaque, grey is R = G = B. a is placed with its top-left corner at `at` in b's
// frame and may lie partly or wholly outside it; where a does not cover b it is transparent,
// so the operators that clear where A is absent (src, in, out, dst-in, dst-atop, clear) act
// on the whole of b, as Porter and Duff (and Cairo's unbounded operators) define them.
// dst has b's size and 1..4 channels: colour (3, 4) unless a and b are both grey; without an
// alpha channel dst receives the result over black (the premultiplied colour). dst may be b
// when it has b's channels.
template <class T>
void composite(ImageView<const T> a, ImageView<const T> b, ImageView<T> dst, CompositeOp op,
               raster::Point at = {}, AlphaMode alpha = AlphaMode::Straight);
// The result in composite_channels' layout.
template <class T>
Image<T> composite(ImageView<const T> a, ImageView<const T> b, CompositeOp op,
                   raster::Point at = {}, AlphaMode alpha = AlphaMode::Straight);
// Colour if a or b is; with alpha if b has it, or if op can make an opaque b transparent (all
// but over, dst-over, atop, dst and plus, which leave an opaque b opaque whatever a is).
int composite_channels(int a_channels, int b_channels, CompositeOp op);

// Straight ↔ premultiplied alpha for grey+alpha and RGBA images (dst may be src). Integer
// types round to nearest; unpremultiply saturates colours above their alpha and gives 0
// where alpha is 0.
template <class T>
void premultiply(ImageView<const T> src, ImageView<T> dst);
template <class T>
void unpremultiply(ImageView<const T> src, ImageView<T> dst);

}  // namespace vc::imgproc
