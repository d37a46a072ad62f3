// EXIF orientation on read, against cv::imread (IMREAD_COLOR applies it; OpenCV 4.6 does
// for JPEG, PNG and TIFF) on all eight orientations, and ReadOptions::apply_orientation.
// WebP: OpenCV 4.6 ignores its EXIF chunk; we apply it like the others (and Pillow's
// exif_transpose, see pillow_test.cpp).

#include <tiffio.h>
#include <webp/mux.h>
#include <zlib.h>

#include <opencv2/imgcodecs.hpp>

#include "io_test_util.hpp"
#include "vc/io/exif.hpp"

namespace vc::io::test::orientation_test {
namespace {

// A TIFF-structured EXIF block of one tag: IFD0 Orientation (274, SHORT) = o.
std::vector<unsigned char> exif_tiff(int o) {
  return {'I',  'I',  42, 0, 8, 0, 0, 0,  // header, IFD0 at 8
          1,    0,                        // one entry
          0x12, 0x01, 3,  0, 1, 0, 0, 0, std::uint8_t(o), 0, 0, 0, 0, 0, 0, 0};  // no next IFD
}

std::vector<std::byte> jpeg_with_orientation(const std::vector<std::byte>& jpeg, int o) {
  std::vector<unsigned char> app1 = {'E', 'x', 'i', 'f', 0, 0};
  const auto t = exif_tiff(o);
  app1.insert(app1.end(), t.begin(), t.end());
  std::vector<unsigned char> seg = {0xff, 0xe1, std::uint8_t((app1.size() + 2) >> 8),
                                    std::uint8_t(app1.size() + 2)};
  seg.insert(seg.end(), app1.begin(), app1.end());
  auto out = jpeg;
  const auto s = to_bytes(seg);
  out.insert(out.begin() + 2, s.begin(), s.end());
  return out;
}

std::vector<std::byte> png_with_orientation(const std::vector<std::byte>& png, int o) {
  const auto t = exif_tiff(o);
  std::vector<unsigned char> chunk = {0, 0, 0, std::uint8_t(t.size()), 'e', 'X', 'I', 'f'};
  chunk.insert(chunk.end(), t.begin(), t.end());
  const uLong crc = crc32(0, chunk.data() + 4, uInt(chunk.size() - 4));
  for (int s = 24; s >= 0; s -= 8) chunk.push_back(std::uint8_t(crc >> s));
  auto out = png;
  const auto c = to_bytes(chunk);
  out.insert(out.begin() + 33, c.begin(), c.end());  // after the signature and IHDR
  return out;
}

std::string tiff_with_orientation(const std::filesystem::path& dir, const Image<u8>& img, int o) {
  const std::string path = (dir / ("o" + std::to_string(o) + ".tif")).string();
  TIFF* t = TIFFOpen(path.c_str(), "w");
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, std::uint32_t(img.width()));
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, std::uint32_t(img.height()));
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, 3);
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, 8);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_RGB);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(t, TIFFTAG_ORIENTATION, o);
  for (Index y = 0; y < img.height(); ++y)
    TIFFWriteScanline(t, const_cast<u8*>(img.row(y)), std::uint32_t(y), 0);
  TIFFClose(t);
  return path;
}

std::vector<std::byte> webp_with_orientation(const std::vector<std::byte>& webp, int o) {
  const WebPData in{reinterpret_cast<const uint8_t*>(webp.data()), webp.size()};
  WebPMux* mux = WebPMuxCreate(&in, 1);
  const auto t = exif_tiff(o);
  const WebPData exif{t.data(), t.size()};
  WebPMuxSetChunk(mux, "EXIF", &exif, 1);
  WebPData out;
  WebPDataInit(&out);
  WebPMuxAssemble(mux, &out);
  std::vector<std::byte> bytes(reinterpret_cast<const std::byte*>(out.bytes),
                               reinterpret_cast<const std::byte*>(out.bytes) + out.size);
  WebPDataClear(&out);
  WebPMuxDelete(mux);
  return bytes;
}

TEST(Orientation, AllEightAsOpenCvImread) {
  const Image<u8> img = make_pattern<u8>(7, 4, 3, 3);  // not square: 5..8 swap the sides
  const auto dir = temp_dir("orientation");
  const auto jpeg = encode_image(AnyImage(img.clone()), ImageFormat::Jpeg);
  const auto png = encode_image(AnyImage(img.clone()), ImageFormat::Png);
  ReadOptions stored;
  stored.apply_orientation = false;
  for (int o = 1; o <= 8; ++o) {
    SCOPED_TRACE("orientation " + std::to_string(o));
    const std::vector<std::string> paths = {
        put_file(dir, "o" + std::to_string(o) + ".jpg", jpeg_with_orientation(jpeg, o)),
        put_file(dir, "o" + std::to_string(o) + ".png", png_with_orientation(png, o)),
        tiff_with_orientation(dir, img, o)};
    for (const auto& p : paths) {
      SCOPED_TRACE(p);
      EXPECT_EQ(decode_info(read_file(p), p).orientation, o);
      const AnyImage ours = read_image(p);
      const cv::Mat m = cv::imread(p, cv::IMREAD_COLOR);
      EXPECT_EQ(count_differences<u8>(as<u8>(ours).view(), from_mat<u8>(m).view()), 0);
      // Ignoring the tag gives the stored pixels, as IMREAD_IGNORE_ORIENTATION does (for
      // TIFF OpenCV 4.6 turns the image anyway: libtiff's RGBA interface, which it reads
      // through, applies the tag itself; we keep the stored pixels, as asked).
      const AnyImage raw = read_image(p, stored);
      if (p.ends_with(".tif")) {
        EXPECT_EQ(count_differences<u8>(as<u8>(raw).view(), img.view()), 0);
      } else {
        const cv::Mat r = cv::imread(p, cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
        EXPECT_EQ(count_differences<u8>(as<u8>(raw).view(), from_mat<u8>(r).view()), 0);
      }
      // apply_orientation is the same transform.
      EXPECT_EQ(count_differences<u8>(as<u8>(apply_orientation(raw.clone(), o)).view(),
                                      as<u8>(ours).view()),
                0);
    }
    // WebP: the transform we apply to the other formats.
    WriteOptions lossless;
    lossless.lossless = true;
    const auto webp =
        webp_with_orientation(encode_image(AnyImage(img.clone()), ImageFormat::Webp, lossless), o);
    EXPECT_EQ(count_differences<u8>(as<u8>(decode_image(webp, "o.webp")).view(),
                                    as<u8>(apply_orientation(AnyImage(img.clone()), o)).view()),
              0);
  }
  EXPECT_THROW(apply_orientation(AnyImage(img.clone()), 9), Error);
}

TEST(Orientation, BrokenExifDoesNotStopTheImage) {
  const Image<u8> img = make_pattern<u8>(5, 3, 3);
  auto jpeg = jpeg_with_orientation(encode_image(AnyImage(img.clone()), ImageFormat::Jpeg), 6);
  jpeg[2 + 4 + 6] = std::byte('X');  // the TIFF header's byte order mark
  const AnyImage a = decode_image(jpeg, "broken.jpg");
  EXPECT_EQ(a.width(), 5);  // not rotated
  EXPECT_THROW(read_exif(jpeg, "broken.jpg"), Error);
}

}  // namespace
}  // namespace vc::io::test::orientation_test
