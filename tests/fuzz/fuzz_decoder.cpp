// libFuzzer entry point for one decoder (VC_FUZZ_FORMAT = Png, Jpeg, Pnm or Bmp): decode_info
// and decode_image with a small allocation limit. vc::Error is the expected answer to bad
// input; anything else (a crash, an ASan report, another exception, a hang) is a finding.
// A decoded PNG/PNM/BMP image is encoded again in its format and must decode to the same
// pixels (a lossless round trip), which checks the decoders against the encoders.

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>

#include "vc/io/image_io.hpp"

namespace {

constexpr vc::io::ImageFormat kFormat = vc::io::ImageFormat::VC_FUZZ_FORMAT;

bool same_pixels(const vc::AnyImage& a, const vc::AnyImage& b) {
  if (a.depth() != b.depth() || a.width() != b.width() || a.height() != b.height() ||
      a.channels() != b.channels())
    return false;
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
    const vc::AnyImage img = vc::io::decode_image(bytes, "fuzz", options);
    if (img.empty()) std::abort();  // a decoder must not return an empty image
    if constexpr (kFormat != vc::io::ImageFormat::Jpeg) {
      const auto again = vc::io::encode_image(img, kFormat);
      const vc::AnyImage back = vc::io::decode_image(again, "fuzz-again", options);
      if (!same_pixels(img, back)) std::abort();
    }
  } catch (const vc::Error&) {
  }
  return 0;
}
