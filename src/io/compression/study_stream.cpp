// The container of viscomp compress (study_stream.hpp).
#include "vc/io/compression/study_stream.hpp"

#include <cstring>

#include "vc/core/error.hpp"

namespace vc::io::compression {
namespace {

constexpr char kMagic[4] = {'V', 'C', 'Z', '1'};
constexpr Index kMaxSide = Index(1) << 20;

[[noreturn]] void bad(std::string_view why) {
  throw Error(ErrorCode::BadFormat, "read_study_stream", "file", why);
}

std::uint32_t u32le(std::span<const std::uint8_t> s, std::size_t at) {
  return std::uint32_t(s[at]) | std::uint32_t(s[at + 1]) << 8 | std::uint32_t(s[at + 2]) << 16 |
         std::uint32_t(s[at + 3]) << 24;
}

}  // namespace

std::vector<std::uint8_t> pixel_bytes(const AnyImage& image) {
  return image.visit([](const auto& img) {
    using T = typename std::decay_t<decltype(img)>::value_type;
    const std::size_t row = std::size_t(img.width() * img.channels()) * sizeof(T);
    std::vector<std::uint8_t> out(row * std::size_t(img.height()));
    for (Index y = 0; y < img.height(); ++y)
      std::memcpy(out.data() + std::size_t(y) * row, img.cview().row(y), row);
    return out;
  });
}

AnyImage image_from_bytes(std::span<const std::uint8_t> bytes, Index width, Index height,
                          int channels, Depth depth) {
  const auto make = [&](auto tag) -> AnyImage {
    using T = decltype(tag);
    const std::size_t row = std::size_t(width * channels) * sizeof(T);
    check_arg(bytes.size() == row * std::size_t(height), "image_from_bytes", "bytes",
              "do not hold width × height × channels elements");
    Image<T> img(width, height, channels);
    for (Index y = 0; y < height; ++y)
      std::memcpy(img.view().row(y), bytes.data() + std::size_t(y) * row, row);
    return AnyImage(std::move(img));
  };
  switch (depth) {
    case Depth::U8:
      return make(u8{});
    case Depth::U16:
      return make(u16{});
    case Depth::S16:
      return make(s16{});
    case Depth::F32:
      return make(f32{});
    default:
      throw_invalid("image_from_bytes", "depth", "is not an image file depth");
  }
}

std::vector<std::uint8_t> write_study_stream(Method m, std::span<const std::uint8_t> data,
                                             const AnyImage* image) {
  std::vector<std::uint8_t> out(kMagic, kMagic + 4);
  out.push_back(std::uint8_t(m));
  out.push_back(image ? 1 : 0);
  if (image) {
    for (Index v : {image->width(), image->height()})
      for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(std::uint64_t(v) >> (8 * i)));
    out.push_back(std::uint8_t(image->channels()));
    out.push_back(std::uint8_t(image->depth()));
  }
  const std::vector<std::uint8_t> coded = encode(m, data);
  out.insert(out.end(), coded.begin(), coded.end());
  return out;
}

StudyStream read_study_stream(std::span<const std::uint8_t> f, std::size_t max_bytes) {
  if (f.size() < 6 || std::memcmp(f.data(), kMagic, 4) != 0)
    bad("is not a viscomp compress stream (no VCZ1 header)");
  StudyStream s;
  if (f[4] > 2) bad("names an unknown method");
  s.method = Method(f[4]);
  if (f[5] > 1) bad("names an unknown kind");
  s.is_image = f[5] == 1;
  std::size_t at = 6;
  Index w = 0, h = 0;
  int c = 0;
  Depth d = Depth::U8;
  if (s.is_image) {
    if (f.size() < at + 10) bad("is truncated in its image header");
    w = Index(u32le(f, at)), h = Index(u32le(f, at + 4));
    c = f[at + 8];
    if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide) bad("has an image size out of range");
    if (c < 1 || c > 4) bad("has a channel count outside 1..4");
    if (f[at + 9] > 3) bad("has an unknown depth");
    d = Depth(f[at + 9]);
    at += 10;
    const double need = double(w) * double(h) * c * double(depth_bytes(d));
    if (need > double(max_bytes))
      throw Error(ErrorCode::LimitExceeded, "read_study_stream", "file",
                  "its image exceeds the limit");
  }
  s.bytes = decode(s.method, f.subspan(at), max_bytes);
  if (s.is_image) {
    if (s.bytes.size() != std::size_t(w * h * c) * depth_bytes(d))
      bad("decodes to a length other than its image's");
    s.image = image_from_bytes(s.bytes, w, h, c, d);
  }
  return s;
}

}  // namespace vc::io::compression
