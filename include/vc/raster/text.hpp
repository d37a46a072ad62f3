#pragma once
// Text on images (cv::putText, cv::getTextSize) with the fonts of font.hpp.
//
// With a Hershey font the text is OpenCV's: each glyph's strokes are polylines in 16.16 fixed
// point, scaled by round(scale * 2^16), drawn with the thickness and line type of `line`, the pen
// starting at `origin` (the left end of the baseline) and moving by each glyph's advance.
// cv::putText gives the same pixels for the characters whose glyphs are in Debian's Hershey data
// (docs/raster.md lists the rest). Characters a face lacks (anything but ASCII 32..126 in UTF-8,
// or an invalid byte) are drawn as a box of the width of a digit, never skipped or an error.
// With a bitmap font the glyphs are copied at an integer scale (1 pixel = scale x scale) with
// the baseline at origin.y; thickness and line type do not apply.

#include <string_view>

#include "vc/core/image.hpp"
#include "vc/raster/drawing.hpp"
#include "vc/raster/font.hpp"

namespace vc::raster {

struct TextSize {
  Index width = 0;
  Index height = 0;    // above the baseline
  Index baseline = 0;  // below it
};

// cv::putText. bottom_left_origin draws upside down (y up), as OpenCV's flag. scale > 0 and at
// most 1000 (bitmap fonts round it to an integer >= 1).
template <PixelType T>
void put_text(ImageView<T> image, std::string_view utf8, Point origin, const FontChoice& font,
              double scale, const Colour& colour, int thickness = 1,
              LineType type = LineType::Eight, bool bottom_left_origin = false);

// cv::getTextSize: for Hershey fonts width = round(sum of advances * scale + thickness),
// height = round((cap + base) * scale + (thickness + 1) / 2), baseline = round(base * scale +
// thickness / 2); for bitmap fonts the advances, ascent and descent times the integer scale.
TextSize text_size(std::string_view utf8, const FontChoice& font, double scale, int thickness = 1);

}  // namespace vc::raster
