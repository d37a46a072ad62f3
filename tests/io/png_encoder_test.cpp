// The PNG encoder (png_encoder.cpp) at every compression level, held to libpng (through
// OpenCV 4.6) and zlib's own inflate: the pixels come back exactly, images big enough for
// several deflate segments (each primed with the 32 KiB before it) and rows wider than a
// segment stay one valid zlib stream, and the bytes do not depend on the thread count.

#include <zlib.h>

#include <opencv2/imgcodecs.hpp>

#include "io_test_util.hpp"
#include "vc/core/parallel.hpp"

namespace vc::io::test::png_encoder_test {
namespace {

std::vector<std::byte> encode_at(const AnyImage& img, int level) {
  WriteOptions o;
  o.png_compression = level;
  return encode_image(img, ImageFormat::Png, o);
}

// libpng's pixels, in our channel order.
template <class T>
Image<T> libpng_decode(const std::vector<std::byte>& png) {
  cv::Mat m = cv::imdecode(to_uchars(png), cv::IMREAD_UNCHANGED);
  EXPECT_FALSE(m.empty());
  return from_mat<T>(m);
}

// The chunks' types in order and the IDAT data inflated by zlib (uncompress checks the zlib
// header and the Adler-32 of the whole stream).
struct Parsed {
  std::vector<std::string> types;
  std::vector<unsigned char> inflated;
};
Parsed parse(const std::vector<std::byte>& png, std::size_t expect_inflated) {
  Parsed p;
  std::vector<unsigned char> idat;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    std::uint32_t len = 0;
    for (int k = 0; k < 4; ++k) len = len << 8 | std::uint32_t(png[at + std::size_t(k)]);
    p.types.emplace_back(reinterpret_cast<const char*>(png.data() + at + 4), 4);
    if (p.types.back() == "IDAT")
      for (std::size_t k = 0; k < len; ++k) idat.push_back((unsigned char)png[at + 8 + k]);
    at += 12 + len;
  }
  p.inflated.resize(expect_inflated + 1);  // one spare byte: more data would show
  uLongf n = uLongf(p.inflated.size());
  EXPECT_EQ(uncompress(p.inflated.data(), &n, idat.data(), uLong(idat.size())), Z_OK);
  p.inflated.resize(n);
  return p;
}

TEST(PngEncoder, EveryLevelDecodesWithLibpng) {
  for (int level = 0; level <= 9; ++level)
    for (int ch : {1, 3, 4}) {
      SCOPED_TRACE("level " + std::to_string(level) + " channels " + std::to_string(ch));
      const auto img8 = make_pattern<u8>(53, 29, ch, std::uint32_t(level + 1));
      EXPECT_EQ(
          count_differences<u8>(libpng_decode<u8>(encode_at(AnyImage(img8.clone()), level)).view(),
                                img8.view()),
          0);
      const auto img16 = make_pattern<u16>(31, 19, ch, std::uint32_t(level + 2));
      EXPECT_EQ(
          count_differences<u16>(
              libpng_decode<u16>(encode_at(AnyImage(img16.clone()), level)).view(), img16.view()),
          0);
    }
}

// Levels above 9 are InvalidArgument; a negative level is the default, 1.
TEST(PngEncoder, LevelAboveNineIsInvalidArgumentNegativeIsTheDefault) {
  const AnyImage img(make_pattern<u8>(4, 4, 1));
  try {
    encode_at(img, 10);
    FAIL() << "no error at level 10";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
  }
  EXPECT_TRUE(encode_at(img, -1) == encode_at(img, 1));
  EXPECT_TRUE(encode_image(img, ImageFormat::Png) == encode_at(img, 1));
}

// 420x260 RGB (328 KB of rows) and 190x180 RGBA u16 (274 KB) make two segments; rows of
// 140001 bytes make one segment per row. Each is one IDAT per segment, inflates to exactly
// the filtered rows with a valid filter type on each, decodes to the same pixels in libpng,
// and is the same file at 1 and 2 threads.
TEST(PngEncoder, SegmentsMakeOneStreamAtAnyThreadCount) {
  const AnyImage images[3] = {AnyImage(make_pattern<u8>(420, 260, 3, 3)),
                              AnyImage(make_pattern<u16>(190, 180, 4, 4)),
                              AnyImage(make_pattern<u8>(140000, 3, 1, 5))};
  const std::size_t segments[3] = {2, 2, 3};
  for (int i = 0; i < 3; ++i)
    for (int level : {1, 6}) {
      SCOPED_TRACE("image " + std::to_string(i) + " level " + std::to_string(level));
      const AnyImage& img = images[i];
      set_threads(1);
      const auto one = encode_at(img, level);
      set_threads(2);
      const auto two = encode_at(img, level);
      set_threads(0);
      EXPECT_TRUE(one == two) << "bytes depend on the thread count";

      const std::size_t line =
          std::size_t(img.width() * img.channels()) * (img.depth() == Depth::U16 ? 2 : 1) + 1;
      const Parsed p = parse(one, line * std::size_t(img.height()));
      ASSERT_EQ(p.inflated.size(), line * std::size_t(img.height()));
      for (Index y = 0; y < img.height(); ++y) EXPECT_LE(p.inflated[std::size_t(y) * line], 4);
      EXPECT_EQ(std::count(p.types.begin(), p.types.end(), "IDAT"), std::ptrdiff_t(segments[i]));
      EXPECT_EQ(p.types.front(), "IHDR");
      EXPECT_EQ(p.types.back(), "IEND");

      if (img.depth() == Depth::U16)
        EXPECT_EQ(count_differences<u16>(libpng_decode<u16>(one).view(), img.get<u16>().view()), 0);
      else
        EXPECT_EQ(count_differences<u8>(libpng_decode<u8>(one).view(), img.get<u8>().view()), 0);
    }
}

}  // namespace
}  // namespace vc::io::test::png_encoder_test
