// Which codec a file belongs to: magic bytes on read, the extension (or a name) on write.

#include <algorithm>
#include <cctype>
#include <string>

#include "codec_table.hpp"
#include "vc/io/image_io.hpp"

namespace vc::io {

std::string_view to_string(ImageFormat f) {
  switch (f) {
    case ImageFormat::Png:
      return "png";
    case ImageFormat::Jpeg:
      return "jpeg";
    case ImageFormat::Pnm:
      return "pnm";
    case ImageFormat::Bmp:
      return "bmp";
    case ImageFormat::Tiff:
      return "tiff";
    case ImageFormat::Gif:
      return "gif";
    case ImageFormat::Webp:
      return "webp";
    case ImageFormat::Exr:
      return "exr";
    case ImageFormat::Ico:
      return "ico";
  }
  return "unknown";
}

namespace {
std::string lower(std::string_view s) {
  std::string n(s);
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  return n;
}
}  // namespace

std::optional<ImageFormat> parse_image_format(std::string_view name) {
  const std::string n = lower(name);
  if (n == "png") return ImageFormat::Png;
  if (n == "jpg" || n == "jpeg" || n == "jpe" || n == "jfif") return ImageFormat::Jpeg;
  if (n == "pnm" || n == "pbm" || n == "pgm" || n == "ppm") return ImageFormat::Pnm;
  if (n == "bmp" || n == "dib") return ImageFormat::Bmp;
  if (n == "tif" || n == "tiff") return ImageFormat::Tiff;
  if (n == "gif") return ImageFormat::Gif;
  if (n == "webp") return ImageFormat::Webp;
  if (n == "exr") return ImageFormat::Exr;
  if (n == "ico" || n == "cur") return ImageFormat::Ico;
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
  for (const detail::Codec& c : detail::codecs())
    if (c.detect(head)) return c.format;
  return std::nullopt;
}

bool holds_several_images(ImageFormat f) {
  return detail::codec_for(f).several;
}

std::string_view to_string(Compression c) {
  switch (c) {
    case Compression::Default:
      return "default";
    case Compression::None:
      return "none";
    case Compression::Lzw:
      return "lzw";
    case Compression::Deflate:
      return "deflate";
    case Compression::PackBits:
      return "packbits";
    case Compression::Jpeg:
      return "jpeg";
    case Compression::Rle:
      return "rle";
    case Compression::Zips:
      return "zips";
    case Compression::Zip:
      return "zip";
    case Compression::Piz:
      return "piz";
    case Compression::Pxr24:
      return "pxr24";
    case Compression::B44:
      return "b44";
  }
  return "unknown";
}

std::optional<Compression> parse_compression(std::string_view name) {
  const std::string n = lower(name);
  for (Compression c :
       {Compression::Default, Compression::None, Compression::Lzw, Compression::Deflate,
        Compression::PackBits, Compression::Jpeg, Compression::Rle, Compression::Zips,
        Compression::Zip, Compression::Piz, Compression::Pxr24, Compression::B44})
    if (n == to_string(c)) return c;
  return std::nullopt;
}

}  // namespace vc::io
