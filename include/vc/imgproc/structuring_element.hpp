#pragma once
// Structuring elements of the morphology operations: a width × height grid of values with an
// anchor (the pixel of the grid that sits on the output pixel). Values: 1 = in the element,
// 0 = not; hit-or-miss elements also use −1 = "must be background" (as OpenCV's MORPH_HITMISS
// kernels). For erosion and dilation every non-zero value is in the element, as in OpenCV.
//
// The shapes are cv::getStructuringElement's (odd or even sizes, any anchor) and
// scikit-image's disk and diamond; any grid can be given by values, by a mask image, or as
// text (parse_structuring_element).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vc/core/image.hpp"
#include "vc/raster/geometry.hpp"

namespace vc::imgproc {

struct StructuringElement {
  Index width = 0, height = 0;
  raster::Point anchor;             // 0 <= anchor.x < width, 0 <= anchor.y < height
  std::vector<std::int8_t> values;  // row-major, width × height

  std::int8_t at(Index x, Index y) const { return values[std::size_t(y * width + x)]; }
  Index count_nonzero() const;
  // True when every value is non-zero: the separable (rectangle) fast path applies.
  bool is_rectangle() const;
};

enum class MorphShape { Rect, Cross, Ellipse };

// As cv::getStructuringElement(shape, Size(width, height), anchor): Rect is all ones; Cross is
// the anchor's row and column; Ellipse is, for each row i, the columns c ± dx of
// dx = round(c · √(1 − (i − r)² / r²)), r = height / 2, c = width / 2 (OpenCV's rounding, so
// even sizes are OpenCV's too). 1 × 1 is always a rectangle. anchor (−1, −1) means the centre
// (width / 2, height / 2) (the anchor only moves the cross's arms). Sizes 1..kMaxElementSize.
StructuringElement structuring_element(MorphShape shape, Index width, Index height,
                                       raster::Point anchor = {-1, -1});
// skimage.morphology.disk(radius): x² + y² <= radius², (2r + 1)², anchor at the centre.
StructuringElement disk(Index radius);
// skimage.morphology.diamond(radius): |x| + |y| <= radius.
StructuringElement diamond(Index radius);
// Non-zero pixels of mask (u8, one channel) are in the element; anchor (−1, −1): the centre.
StructuringElement structuring_element_from_mask(ImageView<const u8> mask,
                                                 raster::Point anchor = {-1, -1});
// Text: one row of the grid per line, either values separated by spaces or commas (1, 0, −1)
// or one character per cell ('1', '#' or 'x' = 1; '0' or '.' = 0; 'o' = −1, "must be
// background" for hit-or-miss). All rows the same length; blank lines and lines starting with
// "//" are skipped; an optional line "anchor X Y" sets the anchor (else the centre). Throws
// BadFormat naming `source` for anything else.
StructuringElement parse_structuring_element(std::string_view text,
                                             std::string_view source = "structuring element");
std::string to_string(const StructuringElement& se);

// Elements are at most this wide and high: larger ones are an error, not a slow call.
inline constexpr Index kMaxElementSize = 4097;

}  // namespace vc::imgproc
