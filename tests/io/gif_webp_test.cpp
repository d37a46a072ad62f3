// GIF and WebP: palettes and transparency, animations (frames, delays, loop count), lossless
// and lossy WebP against OpenCV 4.6 (the same libwebp) in both directions. Pillow's reading
// of our GIFs and ours of Pillow's (frames composed with disposal) is in pillow_test.cpp.

#include <opencv2/imgcodecs.hpp>

#include "io_test_util.hpp"

namespace vc::io::test::gif_webp_test {
namespace {

// An RGB(A) picture of `colours` distinct colours; with alpha, every 5th pixel transparent.
Image<u8> few_colours(Index w, Index h, int ch, int colours, std::uint32_t seed = 1) {
  Image<u8> img(w, h, ch);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) {
      const int k = int((x * 3 + y * 7 + seed) % std::uint32_t(colours));
      for (int c = 0; c < std::min(ch, 3); ++c)
        img.at(x, y, c) = u8((k * (37 + 50 * c) + 11) % 256);
      if (ch == 2 || ch == 4) img.at(x, y, ch - 1) = (x + 2 * y) % 5 == 0 ? 0 : 255;
    }
  return img;
}

// What GIF keeps of an image: transparent pixels (alpha < 128) become (0, 0, 0, 0).
Image<u8> as_gif_sees(const Image<u8>& img) {
  Image<u8> out = img.clone();
  if (img.channels() != 4) return out;
  for (Index y = 0; y < img.height(); ++y)
    for (Index x = 0; x < img.width(); ++x)
      if (img.at(x, y, 3) < 128)
        for (int c = 0; c < 4; ++c) out.at(x, y, c) = 0;
  return out;
}

TEST(Gif, SingleFramesRoundTrip) {
  // Grey stays grey (an all-grey colour table), RGB stays RGB, RGBA keeps its transparency.
  Image<u8> grey(23, 9, 1);
  for (Index y = 0; y < 9; ++y)
    for (Index x = 0; x < 23; ++x) grey.at(x, y) = u8((x * 11 + y * 40) % 256);
  for (const Image<u8>* img : {&grey}) {
    const auto bytes = encode_image(AnyImage(img->clone()), ImageFormat::Gif);
    EXPECT_EQ(detect_format(bytes), ImageFormat::Gif);
    EXPECT_EQ(count_differences<u8>(as<u8>(decode_image(bytes, "g.gif")).view(), img->view()), 0);
  }
  const Image<u8> rgb = few_colours(31, 17, 3, 256);
  auto bytes = encode_image(AnyImage(rgb.clone()), ImageFormat::Gif);
  EXPECT_EQ(count_differences<u8>(as<u8>(decode_image(bytes, "c.gif")).view(), rgb.view()), 0);
  const Image<u8> rgba = few_colours(31, 17, 4, 255);
  bytes = encode_image(AnyImage(rgba.clone()), ImageFormat::Gif);
  const ImageInfo info = decode_info(bytes, "t.gif");
  EXPECT_EQ(info.channels, 4);
  EXPECT_EQ(info.images, 1);
  EXPECT_EQ(
      count_differences<u8>(as<u8>(decode_image(bytes, "t.gif")).view(), as_gif_sees(rgba).view()),
      0);
}

TEST(Gif, MoreThan256ColoursIsUnsupported) {
  try {
    encode_image(AnyImage(make_pattern<u8>(40, 40, 3)), ImageFormat::Gif);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Unsupported);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("quantise"));
  }
  EXPECT_THROW(encode_image(AnyImage(make_pattern<u16>(4, 4, 1)), ImageFormat::Gif), Error);
}

TEST(Gif, AnimationFramesDelaysAndLoop) {
  // Three frames of 200 colours each: together over 256, so each frame gets its own table.
  std::vector<AnyImage> frames;
  for (std::uint32_t i = 0; i < 3; ++i) frames.emplace_back(few_colours(20, 12, 4, 200, 60 * i));
  WriteOptions o;
  o.frame_delays_ms = {100, 250, 40};
  o.loop_count = 3;
  const auto bytes = encode_images(frames, ImageFormat::Gif, o);
  const ImageInfo info = decode_info(bytes, "a.gif");
  EXPECT_EQ(info.images, 3);
  EXPECT_EQ(info.delays_ms, (std::vector<int>{100, 250, 40}));
  EXPECT_EQ(info.loop_count, 3);
  const auto back = decode_images(bytes, "a.gif");
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(
        count_differences<u8>(as<u8>(back[i]).view(), as_gif_sees(frames[i].get<u8>()).view()), 0)
        << "frame " << i;
  // The first frame alone is the same as the first of all.
  EXPECT_EQ(
      count_differences<u8>(as<u8>(decode_image(bytes, "a.gif")).view(), as<u8>(back[0]).view()),
      0);
  // Frames of two sizes, or a delay list of the wrong length, are refused.
  frames.emplace_back(few_colours(21, 12, 4, 10));
  EXPECT_THROW(encode_images(frames, ImageFormat::Gif, o), Error);
  frames.pop_back();
  o.frame_delays_ms = {1, 2};
  EXPECT_THROW(encode_images(frames, ImageFormat::Gif, o), Error);
}

TEST(Gif, HugeScreenIsRefusedBeforeAllocation) {
  // GIF89a header of a 65535 x 65535 screen and one 1x1 frame.
  std::vector<unsigned char> f = {'G', 'I', 'F', '8', '9', 'a', 0xff, 0xff, 0xff, 0xff, 0x80, 0,
                                  0,   0,   0,   0,   255, 255, 255,  ',',  0,    0,    0,    0,
                                  1,   0,   1,   0,   0,   2,   2,    0x44, 0x01, 0,    ';'};
  ReadOptions small;
  small.limit_bytes = 64 << 20;
  try {
    decode_image(to_bytes(f), "huge.gif", small);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::LimitExceeded) << e.what();
  }
  // The same frame on a 1x1 screen decodes.
  f[6] = 1, f[7] = 0, f[8] = 1, f[9] = 0;
  const AnyImage img = decode_image(to_bytes(f), "small.gif");
  EXPECT_EQ(img.width(), 1);
}

// ---- WebP ----

TEST(Webp, LosslessIsExact) {
  WriteOptions o;
  o.lossless = true;
  for (int ch : {3, 4}) {
    // Random colours, and (RGBA) colour under transparent pixels, which `exact` keeps.
    Image<u8> img = make_pattern<u8>(33, 21, ch, 4);
    const auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Webp, o);
    EXPECT_EQ(detect_format(bytes), ImageFormat::Webp);
    EXPECT_EQ(count_differences<u8>(as<u8>(decode_image(bytes, "l.webp")).view(), img.view()), 0);
    // OpenCV decodes the same pixels.
    const cv::Mat m = cv::imdecode(to_uchars(bytes), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(count_differences<u8>(from_mat<u8>(m).view(), img.view()), 0);
  }
  // Grey is written as RGB (WebP has no grey), grey+alpha as RGBA.
  const Image<u8> grey = make_pattern<u8>(9, 5, 1);
  const AnyImage g = decode_image(encode_image(AnyImage(grey.clone()), ImageFormat::Webp, o), "g");
  ASSERT_EQ(g.channels(), 3);
  for (Index x = 0; x < 9; ++x) EXPECT_EQ(as<u8>(g).at(x, 2, 1), grey.at(x, 2));
}

// Lossy at one quality: ours and cv::imencode use libwebp with the same settings, so the
// files decode to the same pixels; and OpenCV decodes our file to the pixels we do.
TEST(Webp, LossyMatchesOpenCv) {
  for (int ch : {3, 4}) {
    SCOPED_TRACE(ch);
    const Image<u8> img = make_pattern<u8>(48, 32, ch, 8);
    WriteOptions o;
    o.quality = 70;
    const auto ours = encode_image(AnyImage(img.clone()), ImageFormat::Webp, o);
    std::vector<unsigned char> theirs;
    ASSERT_TRUE(
        cv::imencode(".webp", to_mat<u8>(img.view()), theirs, {cv::IMWRITE_WEBP_QUALITY, 70}));
    const AnyImage a = decode_image(ours, "ours.webp");
    const AnyImage b = decode_image(to_bytes(theirs), "cv.webp");
    EXPECT_EQ(count_differences<u8>(as<u8>(a).view(), as<u8>(b).view()), 0);
    const cv::Mat m = cv::imdecode(to_uchars(ours), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(count_differences<u8>(from_mat<u8>(m).view(), as<u8>(a).view()), 0);
  }
}

TEST(Webp, AnimationRoundTrip) {
  std::vector<AnyImage> frames;
  for (std::uint32_t i = 0; i < 3; ++i) frames.emplace_back(make_pattern<u8>(16, 10, 4, 20 + i));
  WriteOptions o;
  o.lossless = true;
  o.frame_delays_ms = {80, 120, 200};
  o.loop_count = 2;
  const auto bytes = encode_images(frames, ImageFormat::Webp, o);
  const ImageInfo info = decode_info(bytes, "a.webp");
  EXPECT_EQ(info.images, 3);
  EXPECT_EQ(info.delays_ms, (std::vector<int>{80, 120, 200}));
  EXPECT_EQ(info.loop_count, 2);
  const auto back = decode_images(bytes, "a.webp");
  ASSERT_EQ(back.size(), 3u);
  // Frames of partly transparent pixels are blended over the previous canvas by the
  // decoder; fully opaque frames come back exactly.
  std::vector<AnyImage> opaque;
  for (std::uint32_t i = 0; i < 3; ++i) {
    Image<u8> f = make_pattern<u8>(16, 10, 3, 30 + i);
    opaque.emplace_back(std::move(f));
  }
  const auto b2 = decode_images(encode_images(opaque, ImageFormat::Webp, o), "o.webp");
  ASSERT_EQ(b2.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(count_differences<u8>(as<u8>(b2[i]).view(), opaque[i].get<u8>().view()), 0);
}

TEST(Webp, LimitsAndBadInput) {
  EXPECT_THROW(encode_image(AnyImage(make_pattern<u8>(16384, 1, 3)), ImageFormat::Webp), Error);
  EXPECT_THROW(encode_image(AnyImage(make_pattern<u16>(4, 4, 3)), ImageFormat::Webp), Error);
  const auto bytes = encode_image(AnyImage(make_pattern<u8>(64, 64, 3)), ImageFormat::Webp);
  ReadOptions tiny;
  tiny.limit_bytes = 1000;
  try {
    decode_image(bytes, "x.webp", tiny);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
  }
  const std::vector<std::byte> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(bytes.size() / 2));
  EXPECT_THROW(decode_image(cut, "cut.webp"), Error);
}

}  // namespace
}  // namespace vc::io::test::gif_webp_test
