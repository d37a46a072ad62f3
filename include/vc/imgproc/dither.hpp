#pragma once
// Dithering: mapping an image to a palette (or to black and white) so that the average colour
// of an area is kept, by diffusing each pixel's error to its neighbours (Floyd–Steinberg
// 1976, Atkinson's 3/4 diffusion) or by an ordered threshold pattern (Bayer 1973).
//
// Error diffusion is integer arithmetic in sixteenths (eighths for Atkinson), as Pillow's
// libImaging computes Floyd–Steinberg: the value a pixel is mapped from is
//   clip(I + (7 e_left + 3 e_up_right + 5 e_up + 1 e_up_left) / 16)   (division toward zero)
// where e is the difference between the dithered value and the palette colour chosen.
// Scanning is left to right on every row, or alternately right to left (serpentine, which
// breaks the diagonal "worms" of raster order). Error diffusion is sequential by nature and
// runs on one thread.

#include "vc/core/image.hpp"
#include "vc/imgproc/palette.hpp"

namespace vc::imgproc {

enum class Dither { None, FloydSteinberg, Atkinson, Bayer2, Bayer4, Bayer8 };

struct DitherOptions {
  Dither method = Dither::FloydSteinberg;
  bool serpentine = false;  // error diffusion: alternate the direction of the rows
};

// Palette indices of src (u8, 1 grey / 3 RGB / 4 RGBA channels; alpha ignored) under
// dithering; Dither::None is nearest_indices.
Image<u8> dither_indices(ImageView<const u8> src, const Palette& palette,
                         const DitherOptions& options = {});

// src reduced to `palette`, in src's channel layout (grey stays grey when the palette is
// grey; alpha is kept).
Image<u8> dither_to_palette(ImageView<const u8> src, const Palette& palette,
                            const DitherOptions& options = {});

}  // namespace vc::imgproc
