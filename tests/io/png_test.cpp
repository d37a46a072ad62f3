// PNG: round trips of every depth × channel layout, and agreement with OpenCV 4.6 (libpng)
// in both directions. Low-bit and palette files are made with libspng's encoder and decoded
// by both libraries.

#include <spng.h>

#include <opencv2/imgcodecs.hpp>

#include "io_test_util.hpp"

namespace vc::io::test::png_test {
namespace {

class PngRoundTrip : public ::testing::TestWithParam<std::tuple<Depth, int>> {};

TEST_P(PngRoundTrip, DecodesToTheSamePixels) {
  const auto [depth, channels] = GetParam();
  auto check = [&]<class T>(Image<T> img) {
    const auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Png);
    EXPECT_EQ(detect_format(bytes), ImageFormat::Png);
    const AnyImage back = decode_image(bytes, "rt.png");
    ASSERT_TRUE(back.holds<T>());
    EXPECT_EQ(count_differences<T>(back.get<T>().view(), img.view()), 0);
    const ImageInfo info = decode_info(bytes, "rt.png");
    EXPECT_EQ(info.width, img.width());
    EXPECT_EQ(info.channels, channels);
    EXPECT_EQ(info.bit_depth, int(sizeof(T) * 8));
  };
  if (depth == Depth::U8)
    check(make_pattern<u8>(37, 23, channels));
  else
    check(make_pattern<u16>(37, 23, channels));
}

INSTANTIATE_TEST_SUITE_P(AllLayouts, PngRoundTrip,
                         ::testing::Combine(::testing::Values(Depth::U8, Depth::U16),
                                            ::testing::Values(1, 2, 3, 4)));

// OpenCV reads what we write: same pixels after BGR <-> RGB conversion.
TEST(Png, OpenCvDecodesOurFiles) {
  for (int ch : {1, 3, 4}) {
    for (bool wide : {false, true}) {
      SCOPED_TRACE("channels " + std::to_string(ch) + (wide ? " u16" : " u8"));
      if (wide) {
        auto img = make_pattern<u16>(41, 17, ch, 7);
        const auto bytes = to_uchars(encode_image(AnyImage(img.clone()), ImageFormat::Png));
        cv::Mat m = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
        ASSERT_EQ(m.depth(), CV_16U);
        EXPECT_EQ(count_differences<u16>(from_mat<u16>(m).view(), img.view()), 0);
      } else {
        auto img = make_pattern<u8>(41, 17, ch, 7);
        const auto bytes = to_uchars(encode_image(AnyImage(img.clone()), ImageFormat::Png));
        cv::Mat m = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
        ASSERT_EQ(m.depth(), CV_8U);
        EXPECT_EQ(count_differences<u8>(from_mat<u8>(m).view(), img.view()), 0);
      }
    }
  }
}

// We read what OpenCV writes (8 and 16 bit, grey, BGR, BGRA).
TEST(Png, ReadsOpenCvFiles) {
  for (int ch : {1, 3, 4}) {
    SCOPED_TRACE("channels " + std::to_string(ch));
    auto img8 = make_pattern<u8>(29, 31, ch, 3);
    std::vector<unsigned char> buf;
    ASSERT_TRUE(cv::imencode(".png", to_mat<u8>(img8.view()), buf));
    AnyImage a = decode_image(to_bytes(buf), "cv8.png");
    ASSERT_TRUE(a.holds<u8>());
    EXPECT_EQ(count_differences<u8>(a.get<u8>().view(), img8.view()), 0);

    auto img16 = make_pattern<u16>(29, 31, ch, 4);
    ASSERT_TRUE(cv::imencode(".png", to_mat<u16>(img16.view()), buf));
    AnyImage b = decode_image(to_bytes(buf), "cv16.png");
    ASSERT_TRUE(b.holds<u16>());
    EXPECT_EQ(count_differences<u16>(b.get<u16>().view(), img16.view()), 0);
  }
}

// A PNG made by libspng from raw file-layout rows (low bit depths, palettes, tRNS).
struct RawPng {
  spng_ihdr ihdr{};
  std::vector<spng_plte_entry> palette;
  std::vector<std::uint8_t> alpha;  // tRNS for palette entries
  std::vector<unsigned char> rows;  // packed scanlines as in the file
};

std::vector<unsigned char> encode_raw(const RawPng& p) {
  spng_ctx* ctx = spng_ctx_new(SPNG_CTX_ENCODER);
  spng_set_option(ctx, SPNG_ENCODE_TO_BUFFER, 1);
  spng_ihdr h = p.ihdr;
  spng_set_ihdr(ctx, &h);
  if (!p.palette.empty()) {
    spng_plte plte{};
    plte.n_entries = std::uint32_t(p.palette.size());
    for (std::size_t i = 0; i < p.palette.size(); ++i) plte.entries[i] = p.palette[i];
    spng_set_plte(ctx, &plte);
  }
  if (!p.alpha.empty()) {
    spng_trns trns{};
    trns.n_type3_entries = std::uint32_t(p.alpha.size());
    for (std::size_t i = 0; i < p.alpha.size(); ++i) trns.type3_alpha[i] = p.alpha[i];
    spng_set_trns(ctx, &trns);
  }
  const int e =
      spng_encode_image(ctx, p.rows.data(), p.rows.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
  EXPECT_EQ(e, 0) << spng_strerror(e);
  std::size_t len = 0;
  int err = 0;
  auto* buf = static_cast<unsigned char*>(spng_get_png_buffer(ctx, &len, &err));
  std::vector<unsigned char> out(buf, buf + len);
  std::free(buf);
  spng_ctx_free(ctx);
  return out;
}

RawPng make_raw(std::uint32_t w, std::uint32_t h, int bits, int color_type, int samples) {
  RawPng p;
  p.ihdr = {w, h, std::uint8_t(bits), std::uint8_t(color_type), 0, 0, 0};
  const std::size_t row_bytes = (std::size_t(w) * samples * bits + 7) / 8;
  p.rows.resize(row_bytes * h);
  std::uint32_t s = 99;
  for (auto& b : p.rows) b = std::uint8_t((s = s * 1103515245u + 12345u) >> 16);
  return p;
}

// Decodes with both libraries; OpenCV's BGR(A) is converted to RGB(A).
void expect_same_as_opencv(const std::vector<unsigned char>& png, int expect_channels) {
  cv::Mat m = cv::imdecode(png, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(m.empty());
  AnyImage ours = decode_image(to_bytes(png), "raw.png");
  ASSERT_TRUE(ours.holds<u8>());
  EXPECT_EQ(ours.channels(), expect_channels);
  ASSERT_EQ(m.channels(), expect_channels);
  EXPECT_EQ(count_differences<u8>(ours.get<u8>().view(), from_mat<u8>(m).view()), 0);
}

TEST(Png, LowBitGreyIsScaledLikeLibpng) {
  for (int bits : {1, 2, 4}) {
    SCOPED_TRACE("bits " + std::to_string(bits));
    expect_same_as_opencv(encode_raw(make_raw(19, 7, bits, SPNG_COLOR_TYPE_GRAYSCALE, 1)), 1);
  }
}

TEST(Png, PaletteBecomesRgb) {
  for (int bits : {1, 2, 4, 8}) {
    SCOPED_TRACE("bits " + std::to_string(bits));
    RawPng p = make_raw(23, 9, bits, SPNG_COLOR_TYPE_INDEXED, 1);
    const int n = 1 << bits;
    for (int i = 0; i < n; ++i)
      p.palette.push_back({std::uint8_t(i * 37), std::uint8_t(255 - i), std::uint8_t(i * 11), 0});
    expect_same_as_opencv(encode_raw(p), 3);
  }
}

TEST(Png, PaletteWithTransparencyBecomesRgba) {
  RawPng p = make_raw(23, 9, 4, SPNG_COLOR_TYPE_INDEXED, 1);
  for (int i = 0; i < 16; ++i)
    p.palette.push_back({std::uint8_t(i * 16), std::uint8_t(i * 3), std::uint8_t(200 - i), 0});
  p.alpha = {0, 128, 255, 7};  // entries beyond the tRNS list are opaque
  expect_same_as_opencv(encode_raw(p), 4);
  AnyImage ours = decode_image(to_bytes(encode_raw(p)), "t.png");
  EXPECT_EQ(decode_info(to_bytes(encode_raw(p)), "t.png").channels, 4);
  EXPECT_EQ(ours.channels(), 4);
}

TEST(Png, InterlacedFileDecodes) {
  auto img = make_pattern<u8>(33, 21, 3, 5);
  // Re-encode the pattern as Adam7 through libspng directly.
  RawPng p;
  p.ihdr = {33, 21, 8, SPNG_COLOR_TYPE_TRUECOLOR, 0, 0, 1};
  for (Index y = 0; y < img.height(); ++y)
    p.rows.insert(p.rows.end(), img.row(y), img.row(y) + img.row_elements());
  AnyImage back = decode_image(to_bytes(encode_raw(p)), "adam7.png");
  ASSERT_TRUE(back.holds<u8>());
  EXPECT_EQ(count_differences<u8>(back.get<u8>().view(), img.view()), 0);
}

TEST(Png, CorruptAndTruncatedFilesAreBadFormat) {
  auto bytes = encode_image(AnyImage(make_pattern<u8>(64, 64, 3)), ImageFormat::Png);
  auto truncated = std::vector<std::byte>(bytes.begin(), bytes.begin() + bytes.size() / 2);
  try {
    decode_image(truncated, "half.png");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::BadFormat);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("decode_image: file 'half.png': truncated"));
  }
  auto flipped = bytes;
  flipped[40] ^= std::byte(0x55);  // inside IDAT: CRC mismatch
  EXPECT_THROW(decode_image(flipped, "crc.png"), Error);
}

// Rewrites IHDR's width and height and recomputes its CRC (CRC-32 of type + data, PNG 5.5).
void patch_size(std::vector<unsigned char>& png, std::uint32_t w, std::uint32_t h) {
  auto put32 = [&](std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) png[at + std::size_t(i)] = std::uint8_t(v >> (24 - 8 * i));
  };
  put32(16, w);
  put32(20, h);
  std::uint32_t crc = 0xffffffffu;
  for (std::size_t i = 12; i < 12 + 4 + 13; ++i) {
    crc ^= png[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  put32(29, ~crc);
}

TEST(Png, HugeHeaderIsLimitExceededBeforeAllocating) {
  auto png = encode_raw(make_raw(1, 1, 8, SPNG_COLOR_TYPE_GRAYSCALE, 1));
  // A mismatching CRC would be BadFormat, so LimitExceeded proves the header was accepted.
  patch_size(png, 100000, 100000);
  ReadOptions small;
  small.limit_bytes = 1 << 20;
  try {
    decode_image(to_bytes(png), "huge.png", small);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::LimitExceeded) << e.what();
  }
  // The default 1 GiB limit rejects 10 GB too.
  try {
    decode_image(to_bytes(png), "huge.png");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::LimitExceeded) << e.what();
  }
  EXPECT_EQ(decode_info(to_bytes(png), "huge.png").width, 100000);
}

// 20000 x 20000 grey is within the 1 GiB limit, but a few bytes of IDAT cannot inflate to
// 400 MB (deflate expands at most 1032:1): truncated, found before allocating.
TEST(Png, IdatTooSmallForTheImageIsTruncated) {
  auto png = encode_raw(make_raw(1, 1, 8, SPNG_COLOR_TYPE_GRAYSCALE, 1));
  patch_size(png, 20000, 20000);
  try {
    decode_image(to_bytes(png), "short.png");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::BadFormat);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("truncated IDAT"));
  }
}

TEST(Png, RejectsDepthsItCannotHold) {
  Image<f32> f(4, 4, 1);
  try {
    encode_image(AnyImage(std::move(f)), ImageFormat::Png);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Unsupported);
  }
}

}  // namespace
}  // namespace vc::io::test::png_test
