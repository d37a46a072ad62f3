#pragma once
// Colour palettes: building one for an image (median cut) and mapping pixels to their
// nearest palette colour, without or with dithering (dither.hpp).
//
// Images are u8 grey (1 channel, read as R = G = B), RGB or RGBA; alpha is carried through
// untouched and takes no part in the colours. Distances are squared RGB distances, as in
// Pillow and cv::kmeans.

#include <array>
#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

using Rgb8 = std::array<u8, 3>;

// 1..256 colours. Index i of a palette image refers to colours[i].
struct Palette {
  std::vector<Rgb8> colours;
};

// Median cut (Heckbert, "Color image quantization for frame buffer display", SIGGRAPH 1982),
// as Pillow's Image.quantize(method=MEDIANCUT) computes it: the box of the most pixels is
// split next (boxes of one colour are never split), across its axis of the largest range
// weighted by luminance (77 R, 150 G, 29 B), at the median pixel — pixels of the median value
// stay on one side. The palette is each box's mean colour, rounded to nearest. With more
// than 65536 distinct colours the histogram drops low bits until it has at most 65536 cells.
// colours: 1..256. Boxes are numbered from the high end of each split, as Pillow numbers them.
// Each pixel gets the nearest palette colour, ties going to its own box's colour and then as
// Pillow breaks them (the colour nearest to its box's colour, then the lower index).
struct Quantised {
  Palette palette;
  Image<u8> indices;  // 1 channel, src's size
};
Quantised median_cut(ImageView<const u8> src, int colours);

// The palette index of every pixel: its nearest colour (squared distance; ties to the lower
// index). Returns a 1-channel u8 image of src's size.
Image<u8> nearest_indices(ImageView<const u8> src, const Palette& palette);

// The colours of a palette-index image: 3 channels, or 1 (R) when `grey`; indices must be
// below palette.colours.size(). With `alpha` (src's size), its values are appended as the
// last channel.
Image<u8> palette_colours(ImageView<const u8> indices, const Palette& palette, bool grey = false,
                          ImageView<const u8> alpha = {});

// True when every colour of the palette is grey (R = G = B).
bool is_grey(const Palette& palette);

}  // namespace vc::imgproc
