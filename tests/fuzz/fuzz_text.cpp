// libFuzzer target for put_text and text_size: any bytes (UTF-8 or not) in any font, at any
// scale, position and thickness, must draw (boxes for what a font lacks) or throw vc::Error,
// never crash or read out of bounds. The first bytes choose the font and the pen.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vc/core/error.hpp"
#include "vc/raster/text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 6) return 0;
  const auto names = vc::raster::font_names();
  const auto font = *vc::raster::font_by_name(names[data[0] % names.size()]);
  const double scale = (data[1] + 1) / 64.0;
  const int thickness = 1 + data[2] % 5;
  const auto type = vc::raster::LineType(data[3] % 3);
  const vc::raster::Point at{vc::Index(std::int8_t(data[4])) * 4,
                             vc::Index(std::int8_t(data[5])) * 2};
  const std::string_view text(reinterpret_cast<const char*>(data + 6), size - 6);
  try {
    auto img = vc::Image<vc::u8>::zeros(48, 24, 3);
    vc::raster::put_text(img.view(), text, at, font, scale, {255, 128, 0}, thickness, type,
                         (data[3] & 8) != 0);
    (void)vc::raster::text_size(text, font, scale, thickness);
  } catch (const vc::Error&) {
  }
  return 0;
}
