// BMP: round trips, files made field by field here (palettes of 1/4/8 bits, top-down,
// core/V4/V5 headers, bit fields), and agreement with OpenCV 4.6 in both directions.

#include <opencv2/imgcodecs.hpp>

#include "io_test_util.hpp"

namespace vc::io::test {
namespace {

// The parts of a BMP file a test varies; build() lays them out as the format says.
struct BmpSpec {
  std::uint32_t header_size = 40;
  std::int32_t width = 5;
  std::int32_t height = 3;  // negative: top-down
  int bpp = 24;
  std::uint32_t compression = 0;
  std::vector<std::uint32_t> masks;    // after a 40-byte header, or inside V4/V5
  std::vector<std::uint32_t> palette;  // 0x00RRGGBB
  std::uint32_t colours_used = 0;
  std::vector<std::uint8_t> pixels;  // the rows as stored, each padded to 4 bytes
};

void put16(std::vector<unsigned char>& o, std::uint32_t v) {
  o.push_back(std::uint8_t(v));
  o.push_back(std::uint8_t(v >> 8));
}
void put32(std::vector<unsigned char>& o, std::uint32_t v) {
  put16(o, v & 0xffff);
  put16(o, v >> 16);
}

std::vector<unsigned char> build(const BmpSpec& s) {
  std::vector<unsigned char> info;
  put32(info, s.header_size);
  if (s.header_size == 12) {
    put16(info, std::uint32_t(s.width));
    put16(info, std::uint32_t(s.height));
    put16(info, 1);
    put16(info, std::uint32_t(s.bpp));
  } else {
    put32(info, std::uint32_t(s.width));
    put32(info, std::uint32_t(s.height));
    put16(info, 1);
    put16(info, std::uint32_t(s.bpp));
    put32(info, s.compression);
    put32(info, std::uint32_t(s.pixels.size()));
    put32(info, 2835);
    put32(info, 2835);
    put32(info, s.colours_used);
    put32(info, 0);
    for (std::uint32_t m : s.masks) put32(info, m);
    while (info.size() < s.header_size) info.push_back(0);
  }
  std::vector<unsigned char> pal;
  for (std::uint32_t c : s.palette) {
    pal.push_back(std::uint8_t(c));
    pal.push_back(std::uint8_t(c >> 8));
    pal.push_back(std::uint8_t(c >> 16));
    if (s.header_size != 12) pal.push_back(0);
  }
  std::vector<unsigned char> f = {'B', 'M'};
  const std::uint32_t offset = std::uint32_t(14 + info.size() + pal.size());
  put32(f, offset + std::uint32_t(s.pixels.size()));
  put32(f, 0);
  put32(f, offset);
  f.insert(f.end(), info.begin(), info.end());
  f.insert(f.end(), pal.begin(), pal.end());
  f.insert(f.end(), s.pixels.begin(), s.pixels.end());
  return f;
}

std::vector<std::uint8_t> random_rows(std::size_t stride, std::size_t rows, std::uint32_t seed) {
  std::vector<std::uint8_t> p(stride * rows);
  for (auto& b : p) b = std::uint8_t((seed = seed * 1664525u + 1013904223u) >> 24);
  return p;
}

std::size_t stride_of(int width, int bpp) {
  return (std::size_t(width) * bpp + 31) / 32 * 4;
}

// Both decoders, OpenCV's BGR converted to RGB.
void expect_same_as_opencv(const std::vector<unsigned char>& file, int channels) {
  cv::Mat m = cv::imdecode(file, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(m.empty());
  const AnyImage ours = decode_image(to_bytes(file), "t.bmp");
  ASSERT_EQ(ours.channels(), channels);
  ASSERT_EQ(m.channels(), channels);
  EXPECT_EQ(count_differences<u8>(ours.get<u8>().view(), from_mat<u8>(m).view()), 0);
}

TEST(Bmp, RoundTripGreyRgbRgba) {
  for (int ch : {1, 3, 4}) {
    SCOPED_TRACE("channels " + std::to_string(ch));
    auto img = make_pattern<u8>(19, 7, ch, 9);  // 19: rows need padding
    const auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Bmp);
    EXPECT_EQ(detect_format(bytes), ImageFormat::Bmp);
    const AnyImage back = decode_image(bytes, "rt.bmp");
    ASSERT_TRUE(back.holds<u8>());
    EXPECT_EQ(count_differences<u8>(back.get<u8>().view(), img.view()), 0);
    EXPECT_EQ(decode_info(bytes, "rt.bmp").channels, ch);
  }
}

TEST(Bmp, OpenCvReadsOurFiles) {
  for (int ch : {1, 3, 4}) {
    SCOPED_TRACE("channels " + std::to_string(ch));
    auto img = make_pattern<u8>(21, 6, ch, 2);
    expect_same_as_opencv(to_uchars(encode_image(AnyImage(img.clone()), ImageFormat::Bmp)), ch);
  }
}

TEST(Bmp, ReadsOpenCvFiles) {
  for (int ch : {1, 3}) {
    SCOPED_TRACE("channels " + std::to_string(ch));
    auto img = make_pattern<u8>(17, 5, ch, 4);
    std::vector<unsigned char> buf;
    ASSERT_TRUE(cv::imencode(".bmp", to_mat<u8>(img.view()), buf));
    const AnyImage ours = decode_image(to_bytes(buf), "cv.bmp");
    EXPECT_EQ(count_differences<u8>(ours.get<u8>().view(), img.view()), 0);
  }
}

TEST(Bmp, PalettesOf1And4And8Bits) {
  for (int bpp : {1, 4, 8}) {
    SCOPED_TRACE("bpp " + std::to_string(bpp));
    BmpSpec s;
    s.width = 13;
    s.height = 4;
    s.bpp = bpp;
    for (int i = 0; i < (1 << bpp); ++i)
      s.palette.push_back(std::uint32_t(i * 0x0a1b3c + 0x102030) & 0xffffff);
    s.pixels = random_rows(stride_of(s.width, bpp), 4, std::uint32_t(bpp));
    expect_same_as_opencv(build(s), 3);
  }
}

TEST(Bmp, GreyPaletteGivesOneChannel) {
  BmpSpec s;
  s.bpp = 8;
  for (std::uint32_t i = 0; i < 256; ++i) s.palette.push_back(i * 0x010101u);
  s.pixels = random_rows(stride_of(5, 8), 3, 77);
  expect_same_as_opencv(build(s), 1);
}

TEST(Bmp, TopDownIsTheSamePictureUpsideDownInTheFile) {
  BmpSpec up;
  up.pixels = random_rows(stride_of(5, 24), 3, 5);
  BmpSpec down = up;
  down.height = -3;
  down.pixels.clear();
  const std::size_t st = stride_of(5, 24);
  for (int r = 2; r >= 0; --r)
    down.pixels.insert(down.pixels.end(), up.pixels.begin() + std::ptrdiff_t(r * st),
                       up.pixels.begin() + std::ptrdiff_t((r + 1) * st));
  const AnyImage a = decode_image(to_bytes(build(up)), "up.bmp");
  const AnyImage b = decode_image(to_bytes(build(down)), "down.bmp");
  EXPECT_EQ(count_differences<u8>(a.get<u8>().view(), b.get<u8>().view()), 0);
  expect_same_as_opencv(build(down), 3);
}

TEST(Bmp, HeaderVersionsGiveTheSamePixels) {
  BmpSpec info;
  info.pixels = random_rows(stride_of(5, 24), 3, 8);
  const AnyImage ref = decode_image(to_bytes(build(info)), "info.bmp");
  for (std::uint32_t size : {12u, 108u, 124u}) {
    SCOPED_TRACE("header " + std::to_string(size));
    BmpSpec s = info;
    s.header_size = size;
    if (size > 40) s.masks = {0xff0000, 0xff00, 0xff, 0};
    const AnyImage other = decode_image(to_bytes(build(s)), "v.bmp");
    EXPECT_EQ(count_differences<u8>(other.get<u8>().view(), ref.get<u8>().view()), 0);
  }
}

TEST(Bmp, BitFields32And16) {
  // 32-bit BGRA with masks after a 40-byte header (BI_BITFIELDS) and in a V5 header.
  for (std::uint32_t size : {40u, 124u}) {
    BmpSpec s;
    s.header_size = size;
    s.bpp = 32;
    s.compression = 3;
    s.masks = {0x00ff0000, 0x0000ff00, 0x000000ff};
    if (size > 40) s.masks.push_back(0xff000000);
    s.pixels = random_rows(stride_of(5, 32), 3, 21);
    const AnyImage img = decode_image(to_bytes(build(s)), "bf.bmp");
    ASSERT_EQ(img.channels(), size > 40 ? 4 : 3);
    // Pixel (0, 2) is the first stored pixel (bottom-up): bytes B, G, R, A.
    EXPECT_EQ(img.get<u8>().at(0, 2, 0), s.pixels[2]);
    EXPECT_EQ(img.get<u8>().at(0, 2, 1), s.pixels[1]);
    EXPECT_EQ(img.get<u8>().at(0, 2, 2), s.pixels[0]);
    if (size > 40) {
      EXPECT_EQ(img.get<u8>().at(0, 2, 3), s.pixels[3]);
    }
  }
  // 16-bit 5-6-5: 5-bit red 31 is 255, 6-bit green 32 is round(32 * 255 / 63) = 130.
  BmpSpec s;
  s.bpp = 16;
  s.width = 1;
  s.height = 1;
  s.compression = 3;
  s.masks = {0xf800, 0x07e0, 0x001f};
  const std::uint32_t px = (31u << 11) | (32u << 5) | 1u;
  s.pixels = {std::uint8_t(px), std::uint8_t(px >> 8), 0, 0};
  const AnyImage img = decode_image(to_bytes(build(s)), "565.bmp");
  EXPECT_EQ(img.get<u8>().at(0, 0, 0), 255);
  EXPECT_EQ(img.get<u8>().at(0, 0, 1), 130);
  EXPECT_EQ(img.get<u8>().at(0, 0, 2), 8);  // round(1 * 255 / 31)
}

ErrorCode error_code(const std::vector<unsigned char>& file) {
  try {
    decode_image(to_bytes(file), "bad.bmp");
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "no error";
  return ErrorCode::Io;
}

TEST(Bmp, BadFilesAreErrors) {
  BmpSpec pal;
  pal.bpp = 8;
  pal.palette = {0x112233, 0x445566};
  pal.colours_used = 2;
  pal.pixels = std::vector<std::uint8_t>(stride_of(5, 8) * 3, 1);
  pal.pixels[3] = 2;  // index 2 of a 2-colour palette
  EXPECT_EQ(error_code(build(pal)), ErrorCode::BadFormat);

  BmpSpec trunc;
  trunc.pixels = random_rows(stride_of(5, 24), 2, 1);  // 3 rows claimed
  EXPECT_EQ(error_code(build(trunc)), ErrorCode::BadFormat);

  BmpSpec zero;
  zero.width = 0;
  EXPECT_EQ(error_code(build(zero)), ErrorCode::BadFormat);

  BmpSpec huge;
  huge.width = 100000;
  huge.height = -100000;
  EXPECT_EQ(error_code(build(huge)), ErrorCode::LimitExceeded);

  BmpSpec rle;
  rle.bpp = 8;
  rle.compression = 1;
  rle.palette = {0, 0xffffff};
  EXPECT_EQ(error_code(build(rle)), ErrorCode::Unsupported);

  BmpSpec odd;
  odd.bpp = 7;
  EXPECT_EQ(error_code(build(odd)), ErrorCode::BadFormat);

  auto cut = build(BmpSpec{});
  cut.resize(20);
  EXPECT_EQ(error_code(cut), ErrorCode::BadFormat);
}

TEST(Bmp, WritesOnlyU8) {
  try {
    encode_image(AnyImage(make_pattern<u16>(3, 3, 3)), ImageFormat::Bmp);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Unsupported);
  }
}

}  // namespace
}  // namespace vc::io::test
