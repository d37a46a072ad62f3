// libFuzzer entry point for one decoder (VC_FUZZ_FORMAT = Png, Jpeg, Pnm, Bmp, Tiff, Gif, Webp,
// Exr or Ico): decode_info, decode_image and decode_images (every page or frame) with a small
// allocation limit. vc::Error is the expected answer to bad input; anything else (a crash, an
// ASan report, another exception, a hang) is a finding. A decoded image of a lossless format
// is encoded again in its format (WebP losslessly, EXR as float) and must decode to the same
// pixels, which checks the decoders against the encoders; an encoder may refuse with
// vc::Error what its format cannot hold (a GIF canvas of over 256 colours, an ICO entry over
// 256 pixels).

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>

#include "vc/io/image_io.hpp"

namespace {

constexpr vc::io::ImageFormat kFormat = vc::io::ImageFormat::VC_FUZZ_FORMAT;

bool same_pixels(const vc::AnyImage& a, const vc::AnyImage& b) {
  if (a.depth() != b.depth() || a.width() != b.width() || a.height() != b.height()) return false;
  if (a.channels() != b.channels() && a.holds<std::uint8_t>()) {
    // GIF reads each image with the channels its colour tables need: all-grey tables as grey,
    // a declared transparent index as RGBA. A re-encoded image whose colours are grey, or
    // whose pixels are all opaque, comes back with fewer channels of the same colours, so both
    // are compared as RGBA (grey g as (g, g, g, 255), RGB as (r, g, b, 255)).
    const auto& ia = a.get<std::uint8_t>();
    const auto& ib = b.get<std::uint8_t>();
    const auto rgba = [](const vc::Image<std::uint8_t>& im, vc::Index x, vc::Index y, int c) {
      const int n = im.channels();
      if (c == 3) return n == 4 || n == 2 ? im.at(x, y, n - 1) : std::uint8_t(255);
      return n >= 3 ? im.at(x, y, c) : im.at(x, y, 0);
    };
    for (vc::Index y = 0; y < ia.height(); ++y)
      for (vc::Index x = 0; x < ia.width(); ++x)
        for (int c = 0; c < 4; ++c)
          if (rgba(ia, x, y, c) != rgba(ib, x, y, c)) return false;
    return true;
  }
  if (a.channels() != b.channels()) return false;
  return a.visit([&](const auto& ia) {
    using I = std::remove_cvref_t<decltype(ia)>;
    const I& ib = b.get<typename I::value_type>();
    const std::size_t row = std::size_t(ia.row_elements()) * sizeof(typename I::value_type);
    for (vc::Index y = 0; y < ia.height(); ++y)
      if (std::memcmp(ia.row(y), ib.row(y), row) != 0) return false;
    return true;
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  // Inputs of other formats belong to the other fuzzers: keep them out of this corpus.
  if (vc::io::detect_format(bytes) != kFormat) return -1;
  vc::io::ReadOptions options;
  options.limit_bytes = std::size_t(16) << 20;
  try {
    (void)vc::io::decode_info(bytes, "fuzz");
  } catch (const vc::Error&) {
  }
  try {
    for (const vc::AnyImage& img : vc::io::decode_images(bytes, "fuzz", options))
      if (img.empty()) std::abort();
  } catch (const vc::Error&) {
  }
  vc::AnyImage img;
  try {
    img = vc::io::decode_image(bytes, "fuzz", options);
    if (img.empty()) std::abort();  // a decoder must not return an empty image
  } catch (const vc::Error&) {
    return 0;
  }
  if constexpr (kFormat != vc::io::ImageFormat::Jpeg) {
    vc::io::WriteOptions w;
    w.lossless = true;   // WebP
    w.exr_half = false;  // EXR: the decoded floats exactly
    std::vector<std::byte> again;
    try {
      again = vc::io::encode_image(img, kFormat, w);
    } catch (const vc::Error&) {
      return 0;  // a valid image this format's encoder does not write
    }
    vc::io::ReadOptions o = options;
    o.apply_orientation = false;  // our encoders write no orientation
    const vc::AnyImage back = vc::io::decode_image(again, "fuzz-again", o);
    if (!same_pixels(img, back)) std::abort();
  }
  return 0;
}
