// TIFF: round trips of every depth × channel layout, compression and strips vs tiles; several
// pages; palettes; agreement with OpenCV 4.6 (which reads and writes TIFF through the same
// libtiff) in both directions; files that libtiff writes in layouts we never write (1-bit
// min-is-white, 4-bit palettes, separate planes, big-endian, tiles of an odd-sized image),
// each read by OpenCV too.

#include <tiffio.h>

#include <opencv2/imgcodecs.hpp>

#include "io_test_util.hpp"

namespace vc::io::test::tiff_test {
namespace {

template <PixelType T>
Image<T> pattern(Index w, Index h, int ch) {
  if constexpr (std::is_same_v<T, f32>) {
    return make_float_pattern(w, h, ch);
  } else if constexpr (std::is_same_v<T, s16>) {
    Image<s16> img(w, h, ch);
    for (Index y = 0; y < h; ++y)
      for (Index x = 0; x < w; ++x)
        for (int c = 0; c < ch; ++c)
          img.at(x, y, c) = s16((x * 997 + y * 131 + c * 7919) % 65536 - 32768);
    return img;
  } else {
    return make_pattern<T>(w, h, ch);
  }
}

template <PixelType T>
void expect_round_trip(int ch, const WriteOptions& o) {
  const Image<T> img = pattern<T>(37, 23, ch);
  const auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Tiff, o);
  EXPECT_EQ(detect_format(bytes), ImageFormat::Tiff);
  const AnyImage back = decode_image(bytes, "rt.tif");
  EXPECT_EQ(count_differences<T>(as<T>(back).view(), img.view()), 0);
  const ImageInfo info = decode_info(bytes, "rt.tif");
  EXPECT_EQ(info.channels, ch);
  EXPECT_EQ(info.bit_depth, int(sizeof(T) * 8));
}

class TiffRoundTrip : public ::testing::TestWithParam<std::tuple<Depth, int>> {};

TEST_P(TiffRoundTrip, EveryDepthAndLayout) {
  const auto [depth, ch] = GetParam();
  for (Compression c : {Compression::Lzw, Compression::Deflate, Compression::None}) {
    SCOPED_TRACE(std::string(to_string(c)));
    WriteOptions o;
    o.compression = c;
    switch (depth) {
      case Depth::U8:
        expect_round_trip<u8>(ch, o);
        break;
      case Depth::U16:
        expect_round_trip<u16>(ch, o);
        break;
      case Depth::S16:
        expect_round_trip<s16>(ch, o);
        break;
      case Depth::F32:
        expect_round_trip<f32>(ch, o);
        break;
      case Depth::S32:  // labels, not a file depth: never a parameter here
        FAIL() << "no TIFF round trip for s32";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllLayouts, TiffRoundTrip,
                         ::testing::Combine(::testing::Values(Depth::U8, Depth::U16, Depth::S16,
                                                              Depth::F32),
                                            ::testing::Values(1, 2, 3, 4)));

TEST(Tiff, PackBitsAndTilesRoundTrip) {
  WriteOptions o;
  o.compression = Compression::PackBits;
  expect_round_trip<u8>(3, o);
  expect_round_trip<u16>(1, o);
  o.compression = Compression::Deflate;
  o.tiff_tile = 16;  // 37x23 is 3x2 tiles, the edge ones partly outside
  expect_round_trip<u8>(4, o);
  expect_round_trip<f32>(3, o);
  o.tiff_tile = 20;
  EXPECT_THROW(encode_image(AnyImage(make_pattern<u8>(8, 8, 1)), ImageFormat::Tiff, o), Error);
}

TEST(Tiff, PalettePagesKeepTheirColours) {
  // 2, 3 and 40 colours: 1-, 2- and 8-bit indices.
  for (int colours : {2, 3, 40}) {
    SCOPED_TRACE(colours);
    Image<u8> img(29, 7, 3);
    for (Index y = 0; y < 7; ++y)
      for (Index x = 0; x < 29; ++x) {
        const int k = int((x * 7 + y * 3) % colours);
        img.at(x, y, 0) = u8(k * 6), img.at(x, y, 1) = u8(255 - k),
                     img.at(x, y, 2) = u8(k * k % 256);
      }
    WriteOptions o;
    o.indexed = true;
    const auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Tiff, o);
    const ImageInfo info = decode_info(bytes, "p.tif");
    EXPECT_EQ(info.bit_depth, colours == 2 ? 1 : colours == 3 ? 2 : 8);
    EXPECT_EQ(count_differences<u8>(as<u8>(decode_image(bytes, "p.tif")).view(), img.view()), 0);
    // OpenCV reads the 8-bit palette to the same colours (it reads no 2-bit TIFF).
    if (colours == 40) {
      const cv::Mat m = cv::imdecode(to_uchars(bytes), cv::IMREAD_COLOR);
      EXPECT_EQ(count_differences<u8>(from_mat<u8>(m).view(), img.view()), 0);
    }
  }
  Image<u8> many = make_pattern<u8>(40, 40, 3);
  WriteOptions o;
  o.indexed = true;
  try {
    encode_image(AnyImage(std::move(many)), ImageFormat::Tiff, o);
    ADD_FAILURE() << "more than 256 colours accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Unsupported);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("256 colours"));
  }
}

TEST(Tiff, SeveralPagesOfDifferentKinds) {
  std::vector<AnyImage> pages;
  pages.emplace_back(make_pattern<u8>(10, 8, 3));
  pages.emplace_back(make_pattern<u16>(5, 13, 1));
  pages.emplace_back(make_float_pattern(7, 7, 4));
  const auto bytes = encode_images(pages, ImageFormat::Tiff);
  EXPECT_EQ(decode_info(bytes, "m.tif").images, 3);
  const auto back = decode_images(bytes, "m.tif");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(count_differences<u8>(as<u8>(back[0]).view(), pages[0].get<u8>().view()), 0);
  EXPECT_EQ(count_differences<u16>(as<u16>(back[1]).view(), pages[1].get<u16>().view()), 0);
  EXPECT_EQ(count_differences<f32>(as<f32>(back[2]).view(), pages[2].get<f32>().view()), 0);
  // The first page alone; OpenCV sees the same three pages.
  EXPECT_EQ(decode_image(bytes, "m.tif").width(), 10);
  const auto dir = temp_dir("tiff_pages");
  const std::string path = put_file(dir, "m.tif", bytes);
  std::vector<cv::Mat> mats;
  ASSERT_TRUE(cv::imreadmulti(path, mats, cv::IMREAD_UNCHANGED));
  ASSERT_EQ(mats.size(), 3u);
  EXPECT_EQ(count_differences<u16>(from_mat<u16>(mats[1]).view(), pages[1].get<u16>().view()), 0);
  EXPECT_EQ(count_differences<f32>(from_mat<f32>(mats[2]).view(), pages[2].get<f32>().view()), 0);
}

// OpenCV reads our files: u8, u16 and f32 with 1, 3 and 4 channels, strips and tiles.
TEST(Tiff, OpenCvDecodesOurFiles) {
  for (int ch : {1, 3, 4})
    for (int tile : {0, 16}) {
      SCOPED_TRACE("channels " + std::to_string(ch) + " tile " + std::to_string(tile));
      WriteOptions o;
      o.tiff_tile = tile;
      const Image<u8> a = make_pattern<u8>(41, 17, ch, 2);
      cv::Mat m = cv::imdecode(to_uchars(encode_image(AnyImage(a.clone()), ImageFormat::Tiff, o)),
                               cv::IMREAD_UNCHANGED);
      if (ch == 4) {
        // OpenCV 4.6 reads 8-bit RGBA through libtiff's RGBA interface, which premultiplies
        // unassociated alpha (the ExtraSamples we write, as TIFF 6.0 says for straight
        // alpha): its colour is ours times alpha / 255, to the nearest (libtiff rounds).
        const Image<u8> cv8 = from_mat<u8>(m);
        int far = 0;
        for (Index y = 0; y < a.height(); ++y)
          for (Index x = 0; x < a.width(); ++x) {
            EXPECT_EQ(cv8.at(x, y, 3), a.at(x, y, 3));
            for (int c = 0; c < 3; ++c)
              far += std::abs(int(cv8.at(x, y, c)) - int(a.at(x, y, c)) * a.at(x, y, 3) / 255) > 1;
          }
        EXPECT_EQ(far, 0);
      } else {
        EXPECT_EQ(count_differences<u8>(from_mat<u8>(m).view(), a.view()), 0);
      }
      const Image<u16> b = make_pattern<u16>(41, 17, ch, 3);
      m = cv::imdecode(to_uchars(encode_image(AnyImage(b.clone()), ImageFormat::Tiff, o)),
                       cv::IMREAD_UNCHANGED);
      EXPECT_EQ(count_differences<u16>(from_mat<u16>(m).view(), b.view()), 0);
      if (ch == 4) continue;  // OpenCV 4.6 reads 32-bit float TIFF with 1 or 3 channels
      const Image<f32> c = make_float_pattern(41, 17, ch);
      m = cv::imdecode(to_uchars(encode_image(AnyImage(c.clone()), ImageFormat::Tiff, o)),
                       cv::IMREAD_UNCHANGED);
      EXPECT_EQ(count_differences<f32>(from_mat<f32>(m).view(), c.view()), 0);
    }
}

// We read what OpenCV writes (its default LZW with the predictor).
TEST(Tiff, ReadsOpenCvFiles) {
  for (int ch : {1, 3, 4}) {
    SCOPED_TRACE("channels " + std::to_string(ch));
    std::vector<unsigned char> buf;
    const Image<u8> a = make_pattern<u8>(29, 31, ch, 5);
    ASSERT_TRUE(cv::imencode(".tiff", to_mat<u8>(a.view()), buf));
    EXPECT_EQ(count_differences<u8>(as<u8>(decode_image(to_bytes(buf), "cv.tif")).view(), a.view()),
              0);
    const Image<u16> b = make_pattern<u16>(29, 31, ch, 6);
    ASSERT_TRUE(cv::imencode(".tiff", to_mat<u16>(b.view()), buf));
    EXPECT_EQ(
        count_differences<u16>(as<u16>(decode_image(to_bytes(buf), "cv.tif")).view(), b.view()), 0);
    if (ch == 4) continue;
    // Float: uncompressed exactly; by default OpenCV writes SGI LogLuv (lossy, about 1 % in
    // luminance), which both decode through libtiff's XYZ and the same XYZ -> RGB matrix.
    const Image<f32> c = make_float_pattern(29, 31, ch);
    ASSERT_TRUE(
        cv::imencode(".tiff", to_mat<f32>(c.view()), buf, {cv::IMWRITE_TIFF_COMPRESSION, 1}));
    EXPECT_EQ(
        count_differences<f32>(as<f32>(decode_image(to_bytes(buf), "cv.tif")).view(), c.view()), 0);
    ASSERT_TRUE(cv::imencode(".tiff", to_mat<f32>(c.view()), buf));
    const AnyImage ours = decode_image(to_bytes(buf), "logluv.tif");
    const Image<f32> theirs = from_mat<f32>(cv::imdecode(buf, cv::IMREAD_UNCHANGED));
    const Image<f32>& o = as<f32>(ours);
    ASSERT_EQ(o.channels(), ch);
    double worst = 0;
    for (Index y = 0; y < o.height(); ++y)
      for (Index i = 0; i < o.row_elements(); ++i)
        worst = std::max(worst, double(std::abs(o.row(y)[i] - theirs.row(y)[i])) /
                                    (1e-3 + std::abs(double(theirs.row(y)[i]))));
    EXPECT_LT(worst, 1e-5);  // the same arithmetic up to float rounding of the matrix product
  }
}

// JPEG inside TIFF is lossy, but both libraries decode it through the same libjpeg.
TEST(Tiff, JpegCompressedDecodesAsInOpenCv) {
  const Image<u8> img = make_pattern<u8>(40, 24, 3, 9);
  WriteOptions o;
  o.compression = Compression::Jpeg;
  o.quality = 80;
  const auto bytes = encode_image(AnyImage(img.clone()), ImageFormat::Tiff, o);
  const AnyImage ours = decode_image(bytes, "j.tif");
  const cv::Mat m = cv::imdecode(to_uchars(bytes), cv::IMREAD_COLOR);
  EXPECT_EQ(count_differences<u8>(as<u8>(ours).view(), from_mat<u8>(m).view()), 0);
  o.compression = Compression::Jpeg;
  EXPECT_THROW(encode_image(AnyImage(make_pattern<u16>(8, 8, 1)), ImageFormat::Tiff, o), Error);
}

// ---- Files libtiff writes in layouts of its own ----

struct TiffWriter {
  TIFF* tif;
  explicit TiffWriter(const std::string& path, const char* mode = "w")
      : tif(TIFFOpen(path.c_str(), mode)) {}
  ~TiffWriter() {
    if (tif) TIFFClose(tif);
  }
};

void set_basic(TIFF* t, std::uint32_t w, std::uint32_t h, int spp, int bps, int photometric) {
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, w);
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, h);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, spp);
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, bps);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, photometric);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, 3);
}

TEST(Tiff, LibtiffLayoutsWeDoNotWrite) {
  const auto dir = temp_dir("tiff_layouts");
  const std::uint32_t w = 13, h = 7;
  {  // 1-bit min-is-white, PackBits (fax-like): 1 is black
    const std::string p = (dir / "bw.tif").string();
    {
      TiffWriter t(p);
      set_basic(t.tif, w, h, 1, 1, PHOTOMETRIC_MINISWHITE);
      TIFFSetField(t.tif, TIFFTAG_COMPRESSION, COMPRESSION_PACKBITS);
      for (std::uint32_t y = 0; y < h; ++y) {
        unsigned char row[2] = {std::uint8_t(0xa5 ^ y), std::uint8_t(0x38 + y * 8)};
        TIFFWriteScanline(t.tif, row, y, 0);
      }
    }
    const AnyImage img = read_image(p);
    ASSERT_EQ(img.channels(), 1);
    EXPECT_EQ(as<u8>(img).at(0, 0), 0);  // bit 1 (0xa5's top bit) is black
    EXPECT_EQ(as<u8>(img).at(1, 0), 255);
    const cv::Mat m = cv::imread(p, cv::IMREAD_GRAYSCALE);
    EXPECT_EQ(count_differences<u8>(as<u8>(img).view(), from_mat<u8>(m).view()), 0);
  }
  {  // 4-bit palette with a 16-bit colour map
    const std::string p = (dir / "pal4.tif").string();
    {
      TiffWriter t(p);
      set_basic(t.tif, w, h, 1, 4, PHOTOMETRIC_PALETTE);
      std::uint16_t r[16], g[16], b[16];
      // Entries k * 257: libtiff's RGBA interface (k * 257 * 255 / 65535) and Pillow
      // (k * 257 >> 8) agree on k.
      for (int i = 0; i < 16; ++i)
        r[i] = std::uint16_t(i * 17 * 257), g[i] = std::uint16_t((255 - i * 3) * 257),
        b[i] = std::uint16_t((i * i) * 257);
      TIFFSetField(t.tif, TIFFTAG_COLORMAP, r, g, b);
      for (std::uint32_t y = 0; y < h; ++y) {
        unsigned char row[7];
        for (int i = 0; i < 7; ++i) row[i] = std::uint8_t((i * 0x23 + y * 0x11) & 0xff);
        TIFFWriteScanline(t.tif, row, y, 0);
      }
    }
    const AnyImage img = read_image(p);
    const Image<u8>& c = as<u8>(img);
    ASSERT_EQ(c.channels(), 3);
    for (Index y = 0; y < Index(h); ++y)
      for (Index x = 0; x < Index(w); ++x) {
        const int byte = int((x / 2 * 0x23 + y * 0x11) & 0xff);
        const int k = x % 2 == 0 ? byte >> 4 : byte & 15;
        EXPECT_EQ(c.at(x, y, 0), k * 17);
        EXPECT_EQ(c.at(x, y, 1), 255 - k * 3);
        EXPECT_EQ(c.at(x, y, 2), k * k);
      }
  }
  {  // RGB in separate planes, big-endian 16-bit (swapped on read)
    const std::string p = (dir / "planes.tif").string();
    Image<u16> img = make_pattern<u16>(w, h, 3, 4);
    {
      TiffWriter t(p, "wb");
      set_basic(t.tif, w, h, 3, 16, PHOTOMETRIC_RGB);
      TIFFSetField(t.tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_SEPARATE);
      TIFFSetField(t.tif, TIFFTAG_COMPRESSION, COMPRESSION_LZW);
      std::vector<std::uint16_t> row(w);
      for (int s = 0; s < 3; ++s)
        for (std::uint32_t y = 0; y < h; ++y) {
          for (std::uint32_t x = 0; x < w; ++x) row[x] = img.at(Index(x), Index(y), s);
          TIFFWriteScanline(t.tif, row.data(), y, std::uint16_t(s));
        }
    }
    // (OpenCV 4.6 reads this file as if its planes were interleaved: libtiff's own strips,
    // read one by one, are the planes written here, and are what we return.)
    EXPECT_EQ(count_differences<u16>(as<u16>(read_image(p)).view(), img.view()), 0);
  }
  {  // 4-bit grey: scaled to 0..255 by v * 17
    const std::string p = (dir / "grey4.tif").string();
    {
      TiffWriter t(p);
      set_basic(t.tif, 4, 1, 1, 4, PHOTOMETRIC_MINISBLACK);
      unsigned char row[2] = {0x0f, 0x83};
      TIFFWriteScanline(t.tif, row, 0, 0);
    }
    // (OpenCV 4.6 reads no 2- or 4-bit TIFF; Pillow's reading is checked in pillow_test.cpp.)
    const AnyImage img = read_image(p);
    const Image<u8>& g = as<u8>(img);
    EXPECT_EQ(g.at(0, 0), 0);
    EXPECT_EQ(g.at(1, 0), 255);
    EXPECT_EQ(g.at(2, 0), 136);
    EXPECT_EQ(g.at(3, 0), 51);
  }
}

TEST(Tiff, CmykIsUnsupportedAndHugeClaimsAreRefused) {
  const auto dir = temp_dir("tiff_bad");
  const std::string p = (dir / "cmyk.tif").string();
  {
    TiffWriter t(p);
    set_basic(t.tif, 2, 2, 4, 8, PHOTOMETRIC_SEPARATED);
    unsigned char row[8] = {};
    TIFFWriteScanline(t.tif, row, 0, 0);
    TIFFWriteScanline(t.tif, row, 1, 0);
  }
  try {
    read_image(p);
    ADD_FAILURE() << "CMYK accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Unsupported);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("CMYK"));
  }
  // Valid headers that claim 60000 x 60000 (10 GB, over the limit) and 10000 x 10000 RGB
  // (300 MB, within it) in one tiny uncompressed strip: refused before anything is allocated.
  for (std::uint32_t side : {60000u, 10000u}) {
    const std::string big = (dir / ("big" + std::to_string(side) + ".tif")).string();
    {
      TiffWriter t(big);
      set_basic(t.tif, side, side, 3, 8, PHOTOMETRIC_RGB);
      TIFFSetField(t.tif, TIFFTAG_ROWSPERSTRIP, side);
      unsigned char row[16] = {};
      TIFFWriteRawStrip(t.tif, 0, row, sizeof row);
    }
    try {
      read_image(big);
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), side == 60000 ? ErrorCode::LimitExceeded : ErrorCode::BadFormat)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace vc::io::test::tiff_test
