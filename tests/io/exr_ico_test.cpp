// OpenEXR against OpenCV 4.6 (same OpenEXR library) in both directions, half and float,
// every compression we write, and a tiled file written by OpenEXR's own tiled writer.
// ICO/CUR: several sizes, PNG and DIB entries, hand-made DIB entries with an AND mask.

#include <Imath/half.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfRgbaFile.h>
#include <ImfTiledRgbaFile.h>

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "io_test_util.hpp"

namespace vc::io::test::exr_ico_test {
namespace {

// OpenCV reads EXR only when the environment allows it (read before its first EXR decode).
void enable_opencv_exr() {
  ::setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 1);
}

Image<f32> through_half(const Image<f32>& img) {
  Image<f32> out = img.clone();
  for (Index y = 0; y < img.height(); ++y)
    for (Index i = 0; i < img.row_elements(); ++i) out.row(y)[i] = float(half(img.row(y)[i]));
  return out;
}

TEST(Exr, FloatAndHalfRoundTrip) {
  for (int ch : {1, 2, 3, 4}) {
    SCOPED_TRACE(ch);
    const Image<f32> img = make_float_pattern(27, 19, ch);
    WriteOptions o;
    o.exr_half = false;
    auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Exr, o);
    EXPECT_EQ(detect_format(bytes), ImageFormat::Exr);
    EXPECT_EQ(decode_info(bytes, "f.exr").bit_depth, 32);
    EXPECT_EQ(decode_info(bytes, "f.exr").channels, ch);
    EXPECT_EQ(count_differences<f32>(as<f32>(decode_image(bytes, "f.exr")).view(), img.view()), 0);
    o.exr_half = true;
    bytes = encode_image(AnyImage(img.clone()), ImageFormat::Exr, o);
    EXPECT_EQ(decode_info(bytes, "h.exr").bit_depth, 16);
    EXPECT_EQ(count_differences<f32>(as<f32>(decode_image(bytes, "h.exr")).view(),
                                     through_half(img).view()),
              0);
  }
}

TEST(Exr, EveryCompression) {
  const Image<f32> img = make_float_pattern(40, 37, 3, true);  // half-exact: lossless codecs
  for (Compression c : {Compression::None, Compression::Rle, Compression::Zips, Compression::Zip,
                        Compression::Piz, Compression::Pxr24, Compression::B44}) {
    SCOPED_TRACE(std::string(to_string(c)));
    WriteOptions o;
    o.compression = c;
    const auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Exr, o);
    const AnyImage back = decode_image(bytes, "c.exr");
    if (c == Compression::B44) {
      // B44 is lossy (4x4 blocks of halves in 14 bytes): the pixels must be those OpenEXR's
      // own C++ reader decodes from the same file.
      const auto dir = temp_dir("exr_b44");
      const std::string path = put_file(dir, "b44.exr", bytes);
      Imf::RgbaInputFile in(path.c_str());
      const auto dw = in.dataWindow();
      const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
      std::vector<Imf::Rgba> px(std::size_t(w * h));
      in.setFrameBuffer(px.data() - dw.min.x - dw.min.y * w, 1, std::size_t(w));
      in.readPixels(dw.min.y, dw.max.y);
      std::int64_t n = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const Imf::Rgba& p = px[std::size_t(y * w + x)];
          n += as<f32>(back).at(x, y, 0) != float(p.r) || as<f32>(back).at(x, y, 1) != float(p.g) ||
               as<f32>(back).at(x, y, 2) != float(p.b);
        }
      EXPECT_EQ(n, 0);
    } else {
      // PXR24 keeps 24 bits of floats, so halves survive it exactly.
      EXPECT_EQ(count_differences<f32>(as<f32>(back).view(), img.view()), 0);
    }
  }
  WriteOptions bad;
  bad.compression = Compression::Lzw;
  EXPECT_THROW(encode_image(AnyImage(img.clone()), ImageFormat::Exr, bad), Error);
  EXPECT_THROW(encode_image(AnyImage(make_pattern<u8>(4, 4, 3)), ImageFormat::Exr), Error);
}

TEST(Exr, OpenCvReadsOursAndWeReadOpenCvs) {
  enable_opencv_exr();
  for (int ch : {1, 3, 4}) {
    SCOPED_TRACE(ch);
    const Image<f32> img = make_float_pattern(25, 14, ch);
    WriteOptions o;
    o.exr_half = false;
    const cv::Mat m = cv::imdecode(
        to_uchars(encode_image(AnyImage(img.clone()), ImageFormat::Exr, o)), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(m.empty());
    EXPECT_EQ(count_differences<f32>(from_mat<f32>(m).view(), img.view()), 0);
    for (int type : {cv::IMWRITE_EXR_TYPE_FLOAT, cv::IMWRITE_EXR_TYPE_HALF}) {
      std::vector<unsigned char> buf;
      ASSERT_TRUE(cv::imencode(".exr", to_mat<f32>(img.view()), buf, {cv::IMWRITE_EXR_TYPE, type}));
      const Image<f32> want = type == cv::IMWRITE_EXR_TYPE_HALF ? through_half(img) : img.clone();
      EXPECT_EQ(count_differences<f32>(as<f32>(decode_image(to_bytes(buf), "cv.exr")).view(),
                                       want.view()),
                0);
    }
  }
}

TEST(Exr, TiledFileOfOpenExrsOwnWriter) {
  const auto dir = temp_dir("exr_tiled");
  const std::string path = (dir / "tiled.exr").string();
  const int w = 37, h = 21;
  std::vector<Imf::Rgba> px(std::size_t(w * h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      px[std::size_t(y * w + x)] =
          Imf::Rgba(half(0.25f * x), half(-0.5f * y), half(float(x * y) / 64.f), half(1.f));
  {
    Imf::TiledRgbaOutputFile out(path.c_str(), w, h, 16, 8, Imf::ONE_LEVEL, Imf::ROUND_DOWN,
                                 Imf::WRITE_RGBA);
    out.setFrameBuffer(px.data(), 1, std::size_t(w));
    out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
  }
  const AnyImage img = read_image(path);
  const Image<f32>& f = as<f32>(img);
  ASSERT_EQ(f.channels(), 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Imf::Rgba& p = px[std::size_t(y * w + x)];
      EXPECT_EQ(f.at(x, y, 0), float(p.r));
      EXPECT_EQ(f.at(x, y, 1), float(p.g));
      EXPECT_EQ(f.at(x, y, 2), float(p.b));
      EXPECT_EQ(f.at(x, y, 3), 1.f);
    }
}

// A channel the image does not use ("F", here sorted before B, G, R) is decoded aside:
// OpenEXRCore 3.1 crashed when it was skipped with a null pointer (found by fuzz_exr).
TEST(Exr, ChannelsOutsideTheImageAreDecodedAside) {
  const auto dir = temp_dir("exr_extra");
  const std::string path = (dir / "extra.exr").string();
  const int w = 5, h = 4;
  std::vector<half> planes(4 * std::size_t(w * h));
  for (std::size_t i = 0; i < planes.size(); ++i) planes[i] = half(float(i % 97) / 8.f);
  {
    Imf::Header header(w, h);
    Imf::FrameBuffer fb;
    const char* names[4] = {"F", "R", "G", "B"};
    for (int c = 0; c < 4; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::HALF));
      fb.insert(names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(planes.data() + c * w * h),
                                     sizeof(half), sizeof(half) * std::size_t(w)));
    }
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(h);
  }
  const AnyImage img = read_image(path);
  const Image<f32>& f = as<f32>(img);
  ASSERT_EQ(f.channels(), 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(f.at(x, y, c), float(planes[std::size_t((c + 1) * w * h + y * w + x)]));
}

// ---- ICO / CUR ----

TEST(Ico, SeveralSizesPngAndDibEntries) {
  std::vector<AnyImage> sizes;
  for (int s : {16, 32, 48, 256}) {
    Image<u8> img = make_pattern<u8>(s, s, 4, std::uint32_t(s));
    for (Index x = 0; x < s; ++x) img.at(x, 0, 3) = 0;  // a transparent top row
    sizes.emplace_back(std::move(img));
  }
  sizes.emplace_back(make_pattern<u8>(24, 20, 3, 5));  // RGB: opaque RGBA
  const auto bytes = encode_images(sizes, ImageFormat::Ico);
  EXPECT_EQ(detect_format(bytes), ImageFormat::Ico);
  const ImageInfo info = decode_info(bytes, "i.ico");
  EXPECT_EQ(info.images, 5);
  EXPECT_EQ(info.width, 256);  // the largest
  const auto back = decode_images(bytes, "i.ico");
  ASSERT_EQ(back.size(), 5u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(count_differences<u8>(as<u8>(back[i]).view(), sizes[i].get<u8>().view()), 0);
  const Image<u8>& rgb = sizes[4].get<u8>();
  for (Index y = 0; y < rgb.height(); ++y)
    for (Index x = 0; x < rgb.width(); ++x) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(as<u8>(back[4]).at(x, y, c), rgb.at(x, y, c));
      EXPECT_EQ(as<u8>(back[4]).at(x, y, 3), 255);
    }
  // read_image takes the largest; the 256 entry is a PNG, the others are DIBs.
  EXPECT_EQ(decode_image(bytes, "i.ico").width(), 256);
  const std::uint32_t offset_256 = std::uint32_t(bytes[6 + 3 * 16 + 12]) |
                                   std::uint32_t(bytes[6 + 3 * 16 + 13]) << 8 |
                                   std::uint32_t(bytes[6 + 3 * 16 + 14]) << 16;
  EXPECT_EQ(char(bytes[offset_256 + 1]), 'P');
  EXPECT_EQ(std::uint32_t(bytes[6 + 12]), 6u + 5 * 16);  // first entry right after the directory
  EXPECT_THROW(encode_image(AnyImage(make_pattern<u8>(257, 4, 4)), ImageFormat::Ico), Error);
}

TEST(Ico, CursorHotSpot) {
  WriteOptions o;
  o.cursor = true;
  o.hotspot_x = 5;
  o.hotspot_y = 40;  // clamped into the 32x32 entry
  const auto bytes = encode_image(AnyImage(make_pattern<u8>(32, 32, 4)), ImageFormat::Ico, o);
  EXPECT_EQ(int(bytes[2]), 2);       // type 2: cursor
  EXPECT_EQ(int(bytes[6 + 4]), 5);   // hot spot x
  EXPECT_EQ(int(bytes[6 + 6]), 31);  // hot spot y
  EXPECT_EQ(decode_image(bytes, "c.cur").width(), 32);
  // write_image makes a cursor from the .cur extension.
  const auto dir = temp_dir("ico_cur");
  write_image((dir / "x.cur").string(), AnyImage(make_pattern<u8>(8, 8, 4)));
  EXPECT_EQ(int(read_file((dir / "x.cur").string())[2]), 2);
}

// A 2x2 4-bit palette DIB entry and a 24-bit one, with AND masks, as older icons store them.
TEST(Ico, HandMadeDibEntriesWithAndMask) {
  auto le16 = [](std::vector<unsigned char>& v, unsigned x) {
    v.push_back(x & 255), v.push_back(x >> 8);
  };
  auto le32 = [&](std::vector<unsigned char>& v, unsigned x) {
    le16(v, x & 0xffff), le16(v, x >> 16);
  };
  auto dib = [&](int bpp, const std::vector<unsigned char>& palette,
                 const std::vector<unsigned char>& rows, const std::vector<unsigned char>& mask) {
    std::vector<unsigned char> d;
    le32(d, 40), le32(d, 2), le32(d, 4), le16(d, 1), le16(d, unsigned(bpp));
    for (int i = 0; i < 6; ++i) le32(d, 0);
    d.insert(d.end(), palette.begin(), palette.end());
    d.insert(d.end(), rows.begin(), rows.end());
    d.insert(d.end(), mask.begin(), mask.end());
    return d;
  };
  // Rows bottom-up: row 1 first. The mask marks pixel (1, 0) transparent.
  const std::vector<unsigned char> mask = {0x00, 0, 0, 0, 0x40, 0, 0, 0};
  std::vector<unsigned char> palette(16 * 4, 0);
  palette[4] = 10, palette[5] = 20, palette[6] = 30;  // index 1: BGR (10, 20, 30)
  palette[8] = 200;                                   // index 2: blue 200
  const auto pal = dib(4, palette, {0x21, 0, 0, 0, 0x12, 0, 0, 0}, mask);
  const auto rgb = dib(24, {}, {1, 2, 3, 4, 5, 6, 0, 0, 7, 8, 9, 10, 11, 12, 0, 0}, mask);
  std::vector<unsigned char> file;
  le16(file, 0), le16(file, 1), le16(file, 2);
  const unsigned off1 = 6 + 32, off2 = off1 + unsigned(pal.size());
  for (auto [off, size, bpp] :
       {std::tuple{off1, pal.size(), 4u}, std::tuple{off2, rgb.size(), 24u}}) {
    file.push_back(2), file.push_back(2), file.push_back(bpp == 4 ? 16 : 0), file.push_back(0);
    le16(file, 1), le16(file, bpp), le32(file, unsigned(size)), le32(file, off);
  }
  file.insert(file.end(), pal.begin(), pal.end());
  file.insert(file.end(), rgb.begin(), rgb.end());
  const auto back = decode_images(to_bytes(file), "hand.ico");
  ASSERT_EQ(back.size(), 2u);
  const Image<u8>& p = as<u8>(back[0]);
  // Top row (file row 1) is 0x12: indices 1, 2; bottom row 0x21: 2, 1.
  EXPECT_EQ(p.at(0, 0, 0), 30);
  EXPECT_EQ(p.at(0, 0, 2), 10);
  EXPECT_EQ(p.at(1, 0, 2), 200);
  EXPECT_EQ(p.at(0, 0, 3), 255);
  EXPECT_EQ(p.at(1, 0, 3), 0);  // masked
  EXPECT_EQ(p.at(0, 1, 2), 200);
  const Image<u8>& c = as<u8>(back[1]);
  EXPECT_EQ(c.at(0, 0, 0), 9);  // BGR 7, 8, 9
  EXPECT_EQ(c.at(1, 1, 2), 4);
  EXPECT_EQ(c.at(1, 0, 3), 0);
  // Truncating the second entry is an error naming the file.
  file.resize(file.size() - 3);
  try {
    decode_images(to_bytes(file), "cut.ico");
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cut.ico"));
  }
}

}  // namespace
}  // namespace vc::io::test::exr_ico_test
