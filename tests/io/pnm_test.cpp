// PNM (P1–P6): round trips in ASCII and binary, header comments, maxval handling, streams of
// several images, bitmaps, and agreement with OpenCV 4.6 in both directions.

#include <opencv2/imgcodecs.hpp>

#include "io_test_util.hpp"

namespace vc::io::test {
namespace {

std::vector<std::byte> bytes_of(std::string_view s) {
  std::vector<std::byte> out(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) out[i] = std::byte(s[i]);
  return out;
}

ErrorCode error_code(std::string_view file) {
  try {
    decode_image(bytes_of(file), "bad.pnm");
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "no error for " << file;
  return ErrorCode::Io;
}

class PnmRoundTrip : public ::testing::TestWithParam<std::tuple<Depth, int, bool>> {};

TEST_P(PnmRoundTrip, DecodesToTheSamePixels) {
  const auto [depth, channels, ascii] = GetParam();
  WriteOptions o;
  o.pnm_ascii = ascii;
  auto check = [&]<class T>(Image<T> img) {
    const auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Pnm, o);
    EXPECT_EQ(char(bytes[1]), char('0' + (channels == 1 ? 2 : 3) + (ascii ? 0 : 3)));
    const AnyImage back = decode_image(bytes, "rt.pnm");
    ASSERT_TRUE(back.holds<T>());
    EXPECT_EQ(count_differences<T>(back.get<T>().view(), img.view()), 0);
  };
  if (depth == Depth::U8)
    check(make_pattern<u8>(31, 9, channels));
  else
    check(make_pattern<u16>(31, 9, channels));
}

INSTANTIATE_TEST_SUITE_P(AllLayouts, PnmRoundTrip,
                         ::testing::Combine(::testing::Values(Depth::U8, Depth::U16),
                                            ::testing::Values(1, 3), ::testing::Bool()));

TEST(Pnm, BitmapRoundTripAndOneIsBlack) {
  Image<u8> img(13, 3, 1);
  for (Index y = 0; y < 3; ++y)
    for (Index x = 0; x < 13; ++x) img.at(x, y) = ((x + y) % 3 == 0) ? 0 : 255;
  for (bool ascii : {false, true}) {
    WriteOptions o;
    o.pnm_bitmap = true;
    o.pnm_ascii = ascii;
    const auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Pnm, o);
    EXPECT_EQ(char(bytes[1]), ascii ? '1' : '4');
    const AnyImage back = decode_image(bytes, "b.pbm");
    EXPECT_EQ(count_differences<u8>(back.get<u8>().view(), img.view()), 0);
  }
  // pbm(5): 1 is black. Digits need no separators in P1.
  const AnyImage a = decode_image(bytes_of("P1\n3 1\n101"), "a.pbm");
  EXPECT_EQ(a.get<u8>().at(0, 0), 0);
  EXPECT_EQ(a.get<u8>().at(1, 0), 255);
  EXPECT_EQ(a.get<u8>().at(2, 0), 0);
  // P4 rows are padded to whole bytes, most significant bit first.
  const AnyImage b = decode_image(bytes_of("P4 3 2\n\xa0\x40"), "b.pbm");
  EXPECT_EQ(b.get<u8>().at(0, 0), 0);
  EXPECT_EQ(b.get<u8>().at(1, 0), 255);
  EXPECT_EQ(b.get<u8>().at(2, 0), 0);
  EXPECT_EQ(b.get<u8>().at(1, 1), 0);
}

TEST(Pnm, CommentsAnywhereInTheHeader) {
  const AnyImage img =
      decode_image(bytes_of("P2\n# made by hand\n3 # width\n# height next\n2\n255\n"
                            "1 2 3\n4 5 # comment in the raster\n 6\n"),
                   "c.pgm");
  ASSERT_TRUE(img.holds<u8>());
  EXPECT_EQ(img.width(), 3);
  EXPECT_EQ(img.height(), 2);
  EXPECT_EQ(img.get<u8>().at(2, 1), 6);
  const AnyImage bin = decode_image(bytes_of("P5#x\n2#y\n1\n#z\n255\nAB"), "c.pgm");
  EXPECT_EQ(bin.get<u8>().at(1, 0), 'B');
}

// Samples are kept as stored (see pnm_codec.cpp): maxval 1000 gives u16 0..1000.
TEST(Pnm, MaxvalKeepsRawSamples) {
  const AnyImage a = decode_image(bytes_of("P2 3 1 1000\n0 500 1000\n"), "m.pgm");
  ASSERT_TRUE(a.holds<u16>());
  EXPECT_EQ(a.get<u16>().at(1, 0), 500);
  EXPECT_EQ(a.get<u16>().at(2, 0), 1000);
  const AnyImage b = decode_image(bytes_of("P5 2 1 100\n\x32\x64"), "m.pgm");
  ASSERT_TRUE(b.holds<u8>());
  EXPECT_EQ(b.get<u8>().at(1, 0), 100);
  EXPECT_EQ(decode_info(bytes_of("P5 2 1 100\n\x32\x64"), "m.pgm").bit_depth, 7);
  EXPECT_EQ(decode_info(bytes_of("P5 2 1 65535\n"), "m.pgm").bit_depth, 16);
}

TEST(Pnm, OpenCvAgreesOnBinaryMaxvalFiles) {
  // OpenCV 4.6 keeps raw samples for binary files (its ASCII 8-bit path rescales to 255,
  // which we do not follow: see docs/io.md).
  for (std::string_view file : {std::string_view("P5 2 1 100\n\x32\x64"),
                                std::string_view("P5 2 1 1000\n\x01\xf4\x03\xe8", 16)}) {
    const auto bytes = bytes_of(file);
    cv::Mat m = cv::imdecode(to_uchars(bytes), cv::IMREAD_UNCHANGED);
    const AnyImage ours = decode_image(bytes, "m.pgm");
    if (ours.holds<u8>()) {
      EXPECT_EQ(count_differences<u8>(ours.get<u8>().view(), from_mat<u8>(m).view()), 0);
    } else {
      ASSERT_EQ(m.depth(), CV_16U);
      EXPECT_EQ(count_differences<u16>(ours.get<u16>().view(), from_mat<u16>(m).view()), 0);
    }
  }
}

TEST(Pnm, SeveralImagesInOneStream) {
  auto a = make_pattern<u8>(5, 4, 1, 1);
  auto b = make_pattern<u16>(3, 2, 3, 2);
  auto c = make_pattern<u8>(7, 1, 3, 3);
  std::vector<std::byte> stream = encode_image(AnyImage(a.clone()), ImageFormat::Pnm);
  auto append = [&](std::vector<std::byte> more) {
    stream.insert(stream.end(), more.begin(), more.end());
  };
  append(encode_image(AnyImage(b.clone()), ImageFormat::Pnm));
  WriteOptions ascii;
  ascii.pnm_ascii = true;
  append(encode_image(AnyImage(c.clone()), ImageFormat::Pnm, ascii));
  const auto dir = temp_dir("pnm_stream");
  const std::string path = (dir / "three.pnm").string();
  write_file_atomic(path, stream);
  const auto images = read_images(path);
  ASSERT_EQ(images.size(), 3u);
  EXPECT_EQ(count_differences<u8>(images[0].get<u8>().view(), a.view()), 0);
  EXPECT_EQ(count_differences<u16>(images[1].get<u16>().view(), b.view()), 0);
  EXPECT_EQ(count_differences<u8>(images[2].get<u8>().view(), c.view()), 0);
  // read_image gives the first.
  EXPECT_EQ(read_image(path).width(), 5);
}

TEST(Pnm, ReadsOpenCvFilesAndOpenCvReadsOurs) {
  for (int ch : {1, 3}) {
    SCOPED_TRACE("channels " + std::to_string(ch));
    const char* ext = ch == 1 ? ".pgm" : ".ppm";
    auto img8 = make_pattern<u8>(23, 11, ch, 5);
    auto img16 = make_pattern<u16>(23, 11, ch, 6);
    std::vector<unsigned char> buf;
    ASSERT_TRUE(cv::imencode(ext, to_mat<u8>(img8.view()), buf));
    EXPECT_EQ(
        count_differences<u8>(decode_image(to_bytes(buf), "cv.pnm").get<u8>().view(), img8.view()),
        0);
    ASSERT_TRUE(cv::imencode(ext, to_mat<u16>(img16.view()), buf));
    EXPECT_EQ(count_differences<u16>(decode_image(to_bytes(buf), "cv.pnm").get<u16>().view(),
                                     img16.view()),
              0);
    for (bool ascii : {false, true}) {
      WriteOptions o;
      o.pnm_ascii = ascii;
      cv::Mat m8 =
          cv::imdecode(to_uchars(encode_image(AnyImage(img8.clone()), ImageFormat::Pnm, o)),
                       cv::IMREAD_UNCHANGED);
      EXPECT_EQ(count_differences<u8>(from_mat<u8>(m8).view(), img8.view()), 0);
      cv::Mat m16 =
          cv::imdecode(to_uchars(encode_image(AnyImage(img16.clone()), ImageFormat::Pnm, o)),
                       cv::IMREAD_UNCHANGED);
      ASSERT_EQ(m16.depth(), CV_16U);
      EXPECT_EQ(count_differences<u16>(from_mat<u16>(m16).view(), img16.view()), 0);
    }
  }
}

TEST(Pnm, BadFilesAreErrors) {
  EXPECT_EQ(error_code("P5 2 1 0\n\x01\x02"), ErrorCode::BadFormat);          // maxval 0
  EXPECT_EQ(error_code("P5 2 1 70000\n\x01\x02"), ErrorCode::BadFormat);      // maxval too big
  EXPECT_EQ(error_code("P2 2 1 10\n5 11\n"), ErrorCode::BadFormat);           // sample > maxval
  EXPECT_EQ(error_code("P5 2 1 10\n\x05\x0b"), ErrorCode::BadFormat);         // binary too
  EXPECT_EQ(error_code("P5 0 1 255\n"), ErrorCode::BadFormat);                // zero width
  EXPECT_EQ(error_code("P5 4 4 255\nabc"), ErrorCode::BadFormat);             // truncated
  EXPECT_EQ(error_code("P2 3 1 255\n1 2"), ErrorCode::BadFormat);             // truncated ASCII
  EXPECT_EQ(error_code("P1 3 1\n1 2 1"), ErrorCode::BadFormat);               // not a bit
  EXPECT_EQ(error_code("P5 x 1 255\n"), ErrorCode::BadFormat);                // not a number
  EXPECT_EQ(error_code("P5 99999999999 1 255\n"), ErrorCode::BadFormat);      // overflow
  EXPECT_EQ(error_code("P6 100000 100000 255\n"), ErrorCode::LimitExceeded);  // 30 GB claimed
  EXPECT_EQ(error_code("P6 2 2 255"), ErrorCode::BadFormat);                  // no separator
}

TEST(Pnm, AlphaAndOtherDepthsAreUnsupported) {
  std::vector<AnyImage> images;
  images.emplace_back(make_pattern<u8>(3, 3, 4));
  images.emplace_back(make_pattern<u8>(3, 3, 2));
  images.emplace_back(Image<s16>(3, 3, 1));
  for (const auto& img : images) {
    try {
      encode_image(img, ImageFormat::Pnm);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Unsupported);
    }
  }
}

}  // namespace
}  // namespace vc::io::test
