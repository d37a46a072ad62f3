// The public read/write entry points: find the codec, hand it the bytes, and turn the result
// upright by its EXIF orientation when asked.

#include "vc/io/image_io.hpp"

#include <algorithm>
#include <cctype>

#include "codec_common.hpp"
#include "codec_table.hpp"
#include "exif_block.hpp"
#include "orientation.hpp"

namespace vc::io {
namespace {

const detail::Codec& detect_or_throw(std::span<const std::byte> data, const detail::Source& src) {
  if (data.empty()) detail::bad_format(src, "the file is empty");
  if (auto f = detect_format(data)) return detail::codec_for(*f);
  detail::fail(ErrorCode::BadFormat, src,
               "not a PNG, JPEG, PNM, BMP, TIFF, GIF, WebP, EXR or ICO file (unknown magic bytes)");
}

detail::Source source(std::string_view op, std::string_view name, const ReadOptions& o) {
  return {op, name, o.limit_bytes, o.apply_orientation};
}

std::vector<AnyImage> decode_with(const detail::Codec& c, std::span<const std::byte> data,
                                  const detail::Source& src, bool all) {
  std::vector<AnyImage> images = c.decode(data, src, all);
  if (src.orient && c.has_exif) {
    const int o = detail::exif_orientation(detail::find_exif_block(data, c.format));
    for (AnyImage& img : images) img = detail::orient_upright(std::move(img), o);
  }
  return images;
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

// The format and options a path asks for: the extension chooses the format unless
// options.format does; ".pbm" asks for a bitmap and ".cur" for a cursor.
std::pair<ImageFormat, WriteOptions> target_of(const std::string& path, const WriteOptions& options,
                                               const detail::Target& dst) {
  std::optional<ImageFormat> f = options.format;
  WriteOptions o = options;
  if (!f) f = format_from_extension(path);
  if (!options.format && f == ImageFormat::Pnm && ends_with_ci(path, ".pbm")) o.pnm_bitmap = true;
  if (!options.format && f == ImageFormat::Ico && ends_with_ci(path, ".cur")) o.cursor = true;
  if (!f)
    detail::fail(ErrorCode::InvalidArgument, dst,
                 "unknown image format: use a .png, .jpg, .pnm/.pgm/.ppm/.pbm, .bmp, .tif, .gif, "
                 ".webp, .exr or .ico/.cur extension");
  return {*f, o};
}

}  // namespace

AnyImage decode_image(std::span<const std::byte> data, std::string_view name,
                      const ReadOptions& options) {
  const auto src = source("decode_image", name, options);
  return std::move(decode_with(detect_or_throw(data, src), data, src, false).front());
}

std::vector<AnyImage> decode_images(std::span<const std::byte> data, std::string_view name,
                                    const ReadOptions& options) {
  const auto src = source("decode_images", name, options);
  return decode_with(detect_or_throw(data, src), data, src, true);
}

ImageInfo decode_info(std::span<const std::byte> data, std::string_view name) {
  const detail::Source src{"decode_info", name, kDefaultImageLimitBytes};
  const detail::Codec& c = detect_or_throw(data, src);
  ImageInfo info = c.info(data, src);
  if (c.has_exif)
    info.orientation = detail::exif_orientation(detail::find_exif_block(data, c.format));
  return info;
}

AnyImage read_image(const std::string& path, const ReadOptions& options) {
  const auto data = read_file(path, file_limit(options));
  const auto src = source("read_image", display_name(path), options);
  return std::move(decode_with(detect_or_throw(data, src), data, src, false).front());
}

std::vector<AnyImage> read_images(const std::string& path, const ReadOptions& options) {
  const auto data = read_file(path, file_limit(options));
  const auto src = source("read_images", display_name(path), options);
  return decode_with(detect_or_throw(data, src), data, src, true);
}

std::vector<std::byte> encode_image(const AnyImage& image, ImageFormat format,
                                    const WriteOptions& options) {
  return detail::codec_for(format).encode({&image, 1}, options, detail::Target{"encode_image", {}});
}

std::vector<std::byte> encode_images(std::span<const AnyImage> images, ImageFormat format,
                                     const WriteOptions& options) {
  return detail::codec_for(format).encode(images, options, detail::Target{"encode_images", {}});
}

void write_image(const std::string& path, const AnyImage& image, const WriteOptions& options) {
  const detail::Target dst{"write_image", path == "-" ? std::string_view("<stdout>") : path};
  const auto [f, o] = target_of(path, options, dst);
  // Encode completely before touching the file system: a failed encode writes nothing.
  const auto bytes = detail::codec_for(f).encode({&image, 1}, o, dst);
  write_file_atomic(path, bytes);
}

void write_images(const std::string& path, std::span<const AnyImage> images,
                  const WriteOptions& options) {
  const detail::Target dst{"write_images", path == "-" ? std::string_view("<stdout>") : path};
  const auto [f, o] = target_of(path, options, dst);
  const auto bytes = detail::codec_for(f).encode(images, o, dst);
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
