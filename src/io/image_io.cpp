// The public read/write entry points: find the codec, then hand the bytes to it.

#include "vc/io/image_io.hpp"

#include <algorithm>
#include <cctype>

#include "bmp_codec.hpp"
#include "codec_common.hpp"
#include "jpeg_codec.hpp"
#include "png_codec.hpp"
#include "pnm_codec.hpp"

namespace vc::io {
namespace {

ImageFormat detect_or_throw(std::span<const std::byte> data, const detail::Source& src) {
  if (data.empty()) detail::bad_format(src, "the file is empty");
  if (auto f = detect_format(data)) return *f;
  detail::fail(ErrorCode::BadFormat, src, "not a PNG, JPEG, PNM or BMP file (unknown magic bytes)");
}

AnyImage decode_as(ImageFormat f, std::span<const std::byte> data, const detail::Source& src) {
  switch (f) {
    case ImageFormat::Png:
      return detail::decode_png(data, src);
    case ImageFormat::Jpeg:
      return detail::decode_jpeg(data, src);
    case ImageFormat::Pnm:
      return detail::decode_pnm(data, src);
    case ImageFormat::Bmp:
      return detail::decode_bmp(data, src);
  }
  detail::bad_format(src, "unknown format");
}

std::vector<std::byte> encode_as(const AnyImage& image, ImageFormat f, const WriteOptions& o,
                                 const detail::Target& dst) {
  switch (f) {
    case ImageFormat::Png:
      return detail::encode_png(image, o, dst);
    case ImageFormat::Jpeg:
      return detail::encode_jpeg(image, o, dst);
    case ImageFormat::Pnm:
      return detail::encode_pnm(image, o, dst);
    case ImageFormat::Bmp:
      return detail::encode_bmp(image, o, dst);
  }
  detail::fail(ErrorCode::InvalidArgument, dst, "unknown format");
}

// A file read with a bound: the limit for pixels plus room for headers and compression
// worst cases (an uncompressed PNM/BMP is about the pixel size; PNG/JPEG are smaller).
std::size_t file_limit(const ReadOptions& o) {
  const std::size_t slack = std::size_t(64) << 20;
  return o.limit_bytes > std::size_t(-1) - slack ? std::size_t(-1) : o.limit_bytes + slack;
}

bool ends_with_ci(std::string_view s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i])
      return false;
  return true;
}

std::string_view display_name(const std::string& path) {
  return path == "-" ? std::string_view("<stdin>") : std::string_view(path);
}

}  // namespace

AnyImage decode_image(std::span<const std::byte> data, std::string_view name,
                      const ReadOptions& options) {
  const detail::Source src{"decode_image", name, options.limit_bytes};
  return decode_as(detect_or_throw(data, src), data, src);
}

ImageInfo decode_info(std::span<const std::byte> data, std::string_view name) {
  const detail::Source src{"decode_info", name, kDefaultImageLimitBytes};
  switch (detect_or_throw(data, src)) {
    case ImageFormat::Png:
      return detail::png_info(data, src);
    case ImageFormat::Jpeg:
      return detail::jpeg_info(data, src);
    case ImageFormat::Pnm:
      return detail::pnm_info(data, src);
    case ImageFormat::Bmp:
      return detail::bmp_info(data, src);
  }
  detail::bad_format(src, "unknown format");
}

AnyImage read_image(const std::string& path, const ReadOptions& options) {
  const auto data = read_file(path, file_limit(options));
  const detail::Source src{"read_image", display_name(path), options.limit_bytes};
  return decode_as(detect_or_throw(data, src), data, src);
}

std::vector<AnyImage> read_images(const std::string& path, const ReadOptions& options) {
  const auto data = read_file(path, file_limit(options));
  const detail::Source src{"read_images", display_name(path), options.limit_bytes};
  const ImageFormat f = detect_or_throw(data, src);
  if (f == ImageFormat::Pnm) return detail::decode_pnm_all(data, src);
  std::vector<AnyImage> out;
  out.push_back(decode_as(f, data, src));
  return out;
}

std::vector<std::byte> encode_image(const AnyImage& image, ImageFormat format,
                                    const WriteOptions& options) {
  return encode_as(image, format, options, detail::Target{"encode_image", {}});
}

void write_image(const std::string& path, const AnyImage& image, const WriteOptions& options) {
  const detail::Target dst{"write_image", path == "-" ? std::string_view("<stdout>") : path};
  std::optional<ImageFormat> f = options.format;
  WriteOptions o = options;
  if (!f) f = format_from_extension(path);
  if (!options.format && f == ImageFormat::Pnm && ends_with_ci(path, ".pbm"))
    o.pnm_bitmap = true;  // the extension asks for a bitmap
  if (!f)
    detail::fail(ErrorCode::InvalidArgument, dst,
                 "unknown image format: use a .png, .jpg, .pnm/.pgm/.ppm/.pbm or .bmp extension");
  // Encode completely before touching the file system: a failed encode writes nothing.
  const auto bytes = encode_as(image, *f, o, dst);
  write_file_atomic(path, bytes);
}

template <PixelType T>
void write_image(const std::string& path, ImageView<const T> image, const WriteOptions& options) {
  Image<T> copy(image.width(), image.height(), image.channels());
  for (Index y = 0; y < image.height(); ++y)
    std::copy_n(image.row(y), image.row_elements(), copy.row(y));
  write_image(path, AnyImage(std::move(copy)), options);
}

template void write_image<u8>(const std::string&, ImageView<const u8>, const WriteOptions&);
template void write_image<u16>(const std::string&, ImageView<const u16>, const WriteOptions&);
template void write_image<s16>(const std::string&, ImageView<const s16>, const WriteOptions&);
template void write_image<f32>(const std::string&, ImageView<const f32>, const WriteOptions&);

}  // namespace vc::io
