// The table of codecs, with adapters for the single-image codecs (PNG, JPEG, BMP) and the
// PNM stream.

#include "codec_table.hpp"

#include "bmp_codec.hpp"
#include "exr_codec.hpp"
#include "gif_codec.hpp"
#include "ico_codec.hpp"
#include "jpeg_codec.hpp"
#include "png_codec.hpp"
#include "pnm_codec.hpp"
#include "tiff_codec.hpp"
#include "webp_codec.hpp"

namespace vc::io::detail {
namespace {

template <AnyImage (*Decode)(std::span<const std::byte>, const Source&)>
std::vector<AnyImage> decode_one(std::span<const std::byte> data, const Source& src, bool) {
  std::vector<AnyImage> out;
  out.push_back(Decode(data, src));
  return out;
}

template <std::vector<std::byte> (*Encode)(const AnyImage&, const WriteOptions&, const Target&)>
std::vector<std::byte> encode_one(std::span<const AnyImage> images, const WriteOptions& o,
                                  const Target& dst) {
  if (images.size() != 1)
    fail(ErrorCode::Unsupported, dst,
         "this format holds one image, not " + std::to_string(images.size()));
  return Encode(images[0], o, dst);
}

std::vector<AnyImage> decode_pnm_images(std::span<const std::byte> data, const Source& src,
                                        bool all) {
  if (all) return decode_pnm_all(data, src);
  std::vector<AnyImage> out;
  out.push_back(decode_pnm(data, src));
  return out;
}

// PNM images one after another make a stream.
std::vector<std::byte> encode_pnm_images(std::span<const AnyImage> images, const WriteOptions& o,
                                         const Target& dst) {
  if (images.empty()) fail(ErrorCode::InvalidArgument, dst, "no images to write");
  std::vector<std::byte> out;
  for (const AnyImage& img : images) {
    const auto one = encode_pnm(img, o, dst);
    out.insert(out.end(), one.begin(), one.end());
  }
  return out;
}

// ICO's magic is the weakest (four bytes, three of them zero): tried last.
constexpr Codec kCodecs[] = {
    {ImageFormat::Png, "PNG", is_png, png_info, decode_one<decode_png>, encode_one<encode_png>,
     false, true},
    {ImageFormat::Jpeg, "JPEG", is_jpeg, jpeg_info, decode_one<decode_jpeg>,
     encode_one<encode_jpeg>, false, true},
    {ImageFormat::Pnm, "PNM", is_pnm, pnm_info, decode_pnm_images, encode_pnm_images, true, false},
    {ImageFormat::Bmp, "BMP", is_bmp, bmp_info, decode_one<decode_bmp>, encode_one<encode_bmp>,
     false, false},
    {ImageFormat::Tiff, "TIFF", is_tiff, tiff_info, decode_tiff, encode_tiff, true, false},
    {ImageFormat::Gif, "GIF", is_gif, gif_info, decode_gif, encode_gif, true, false},
    {ImageFormat::Webp, "WebP", is_webp, webp_info, decode_webp, encode_webp, true, true},
    {ImageFormat::Exr, "EXR", is_exr, exr_info, decode_exr, encode_exr, false, false},
    {ImageFormat::Ico, "ICO", is_ico, ico_info, decode_ico, encode_ico, true, false},
};

}  // namespace

std::span<const Codec> codecs() {
  return kCodecs;
}

const Codec& codec_for(ImageFormat f) {
  for (const Codec& c : kCodecs)
    if (c.format == f) return c;
  throw Error(ErrorCode::InvalidArgument, "codec_for", "argument 'format'", "unknown format");
}

}  // namespace vc::io::detail
