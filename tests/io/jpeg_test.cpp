// JPEG: round trips with quality, and agreement with OpenCV 4.6. Both sides use the same
// system libjpeg-turbo (libjpeg.so.62) with default decoding settings (islow IDCT, fancy
// upsampling), so decoding the same bytes must give the same pixels exactly.

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>

#include "io_test_util.hpp"

namespace vc::io::test {
namespace {

// A smooth picture (JPEG's intended content); the noise of make_pattern would hide quality.
Image<u8> smooth_picture(Index w, Index h, int channels) {
  Image<u8> img(w, h, channels);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c)
        img.at(x, y, c) = u8(127.5 + 120 * std::sin(0.07 * double(x) * (c + 1) + 0.05 * double(y)));
  return img;
}

TEST(Jpeg, RoundTripKeepsShapeAndQuality) {
  for (int ch : {1, 3}) {
    SCOPED_TRACE("channels " + std::to_string(ch));
    auto img = smooth_picture(67, 45, ch);
    WriteOptions o;
    o.quality = 95;
    const auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Jpeg, o);
    EXPECT_EQ(detect_format(bytes), ImageFormat::Jpeg);
    const AnyImage back = decode_image(bytes, "rt.jpg");
    ASSERT_TRUE(back.holds<u8>());
    ASSERT_EQ(back.channels(), ch);
    ASSERT_EQ(back.width(), 67);
    // A regression guard, not a tolerance on a comparison: quality 95 on a smooth picture
    // is far above 40 dB with libjpeg-turbo (measured about 45 dB for RGB with 4:2:0).
    const double p = psnr(back.get<u8>().view(), img.view());
    RecordProperty("psnr_q95_channels_" + std::to_string(ch), std::to_string(p));
    EXPECT_GT(p, 40.0);
    const ImageInfo info = decode_info(bytes, "rt.jpg");
    EXPECT_EQ(info.channels, ch);
    EXPECT_EQ(info.bit_depth, 8);
  }
}

TEST(Jpeg, LowerQualityGivesSmallerFilesAndLowerPsnr) {
  auto img = smooth_picture(64, 64, 3);
  WriteOptions lo, hi;
  lo.quality = 10;
  hi.quality = 95;
  const auto a = encode_image(AnyImage(img.clone()), ImageFormat::Jpeg, lo);
  const auto b = encode_image(AnyImage(img.clone()), ImageFormat::Jpeg, hi);
  EXPECT_LT(a.size(), b.size());
  EXPECT_LT(psnr(decode_image(a, "lo.jpg").get<u8>().view(), img.view()),
            psnr(decode_image(b, "hi.jpg").get<u8>().view(), img.view()));
}

// OpenCV decodes our file to exactly the pixels we decode (same libjpeg, same settings).
TEST(Jpeg, OpenCvDecodesOurFilesExactlyAsWeDo) {
  for (int ch : {1, 3}) {
    SCOPED_TRACE("channels " + std::to_string(ch));
    auto img = make_pattern<u8>(53, 38, ch, 11);
    const auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Jpeg);
    cv::Mat m = cv::imdecode(to_uchars(bytes), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(m.channels(), ch);
    const AnyImage ours = decode_image(bytes, "ours.jpg");
    EXPECT_EQ(count_differences<u8>(ours.get<u8>().view(), from_mat<u8>(m).view()), 0);
  }
}

// We decode OpenCV's file to exactly the pixels OpenCV decodes. And encoding the same
// picture at the same quality, ours-decoded and OpenCV-decoded pictures agree: both call
// jpeg_set_quality with baseline tables and 4:2:0 chroma, so the PSNR between them is
// infinite (identical); the test states it as such.
TEST(Jpeg, ReadsOpenCvFilesAndMatchesItsEncoder) {
  for (int ch : {1, 3}) {
    SCOPED_TRACE("channels " + std::to_string(ch));
    auto img = smooth_picture(61, 40, ch);
    std::vector<unsigned char> buf;
    ASSERT_TRUE(cv::imencode(".jpg", to_mat<u8>(img.view()), buf, {cv::IMWRITE_JPEG_QUALITY, 90}));
    const AnyImage ours = decode_image(to_bytes(buf), "cv.jpg");
    cv::Mat m = cv::imdecode(buf, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(ours.channels(), ch);
    EXPECT_EQ(count_differences<u8>(ours.get<u8>().view(), from_mat<u8>(m).view()), 0);

    WriteOptions o;
    o.quality = 90;
    const AnyImage ours_enc =
        decode_image(encode_image(AnyImage(img.clone()), ImageFormat::Jpeg, o), "o.jpg");
    const double p = psnr(ours_enc.get<u8>().view(), ours.get<u8>().view());
    RecordProperty("psnr_ours_vs_opencv_channels_" + std::to_string(ch), std::to_string(p));
    EXPECT_TRUE(std::isinf(p)) << "PSNR " << p << " dB";
  }
}

// A CMYK JPEG made with libjpeg itself: Unsupported, with the reason.
TEST(Jpeg, CmykIsUnsupported) {
  jpeg_compress_struct c{};
  jpeg_error_mgr err{};
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  unsigned char* out = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &out, &size);
  c.image_width = 16;
  c.image_height = 8;
  c.input_components = 4;
  c.in_color_space = JCS_CMYK;
  jpeg_set_defaults(&c);
  jpeg_start_compress(&c, TRUE);
  std::vector<unsigned char> row(16 * 4, 100);
  while (c.next_scanline < c.image_height) {
    JSAMPROW r = row.data();
    jpeg_write_scanlines(&c, &r, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  std::vector<unsigned char> bytes(out, out + size);
  std::free(out);
  try {
    decode_image(to_bytes(bytes), "cmyk.jpg");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Unsupported);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cmyk.jpg"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("CMYK"));
  }
}

TEST(Jpeg, TruncatedFileIsBadFormatAndSilent) {
  const auto bytes = encode_image(AnyImage(make_pattern<u8>(64, 48, 3)), ImageFormat::Jpeg);
  for (std::size_t cut : {std::size_t(2), std::size_t(20), bytes.size() / 3, bytes.size() - 2}) {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    std::vector<std::byte> part(bytes.begin(), bytes.begin() + std::ptrdiff_t(cut));
    ::testing::internal::CaptureStderr();
    try {
      decode_image(part, "cut.jpg");
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::BadFormat);
      EXPECT_THAT(e.what(), ::testing::HasSubstr("decode_image: file 'cut.jpg': JPEG"));
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");  // libjpeg printed nothing
  }
}

TEST(Jpeg, RejectsWhatItCannotHold) {
  auto code_of = [](auto&& fn) {
    try {
      fn();
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::Io;  // "no error" never expected below
  };
  EXPECT_EQ(code_of([] { encode_image(AnyImage(Image<f32>(4, 4, 3)), ImageFormat::Jpeg); }),
            ErrorCode::Unsupported);
  EXPECT_EQ(code_of([] { encode_image(AnyImage(make_pattern<u8>(4, 4, 4)), ImageFormat::Jpeg); }),
            ErrorCode::Unsupported);
  WriteOptions bad;
  bad.quality = 0;
  EXPECT_EQ(
      code_of([&] { encode_image(AnyImage(make_pattern<u8>(4, 4, 3)), ImageFormat::Jpeg, bad); }),
      ErrorCode::InvalidArgument);
}

}  // namespace
}  // namespace vc::io::test
