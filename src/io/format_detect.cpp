// Which codec a file belongs to: magic bytes on read, the extension (or a name) on write.

#include <algorithm>
#include <cctype>
#include <string>

#include "bmp_codec.hpp"
#include "jpeg_codec.hpp"
#include "png_codec.hpp"
#include "pnm_codec.hpp"
#include "vc/io/image_io.hpp"

namespace vc::io {

std::string_view to_string(ImageFormat f) {
  switch (f) {
    case ImageFormat::Png: return "png";
    case ImageFormat::Jpeg: return "jpeg";
    case ImageFormat::Pnm: return "pnm";
    case ImageFormat::Bmp: return "bmp";
  }
  return "unknown";
}

std::optional<ImageFormat> parse_image_format(std::string_view name) {
  std::string n(name);
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  if (n == "png") return ImageFormat::Png;
  if (n == "jpg" || n == "jpeg" || n == "jpe" || n == "jfif") return ImageFormat::Jpeg;
  if (n == "pnm" || n == "pbm" || n == "pgm" || n == "ppm") return ImageFormat::Pnm;
  if (n == "bmp" || n == "dib") return ImageFormat::Bmp;
  return std::nullopt;
}

std::optional<ImageFormat> format_from_extension(std::string_view path) {
  const auto slash = path.find_last_of('/');
  const auto base = slash == std::string_view::npos ? path : path.substr(slash + 1);
  const auto dot = base.find_last_of('.');
  if (dot == std::string_view::npos || dot == 0) return std::nullopt;
  return parse_image_format(base.substr(dot + 1));
}

std::optional<ImageFormat> detect_format(std::span<const std::byte> head) {
  if (detail::is_png(head)) return ImageFormat::Png;
  if (detail::is_jpeg(head)) return ImageFormat::Jpeg;
  if (detail::is_pnm(head)) return ImageFormat::Pnm;
  if (detail::is_bmp(head)) return ImageFormat::Bmp;
  return std::nullopt;
}

}  // namespace vc::io
