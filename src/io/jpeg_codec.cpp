// JPEG (ITU-T T.81 / ISO 10918-1, JFIF) through libjpeg-turbo's libjpeg API: grey and
// YCbCr/RGB files on read, 1- and 3-channel u8 images on write with a quality of 1..100.
// CMYK and YCCK (Adobe) files are Unsupported: converting them needs the Adobe inversion
// convention and a colour profile to be right, and a silent guess would be wrong colours.
//
// libjpeg reports errors through error_exit, which by default calls exit(). Here it formats
// the message and longjmps back to the function that called setjmp; those functions hold
// only trivially destructible locals (the longjmp skips no destructor), and the error is
// turned into vc::Error BadFormat naming the file once control is back in C++. Warnings are
// never printed; those that mean the data is truncated or corrupt are errors.

#include "jpeg_codec.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

// jpeglib.h needs size_t and FILE declared first.
#include <jerror.h>
#include <jpeglib.h>

namespace vc::io::detail {
namespace {

// A progressive file may hold any number of scans; each one is a pass over the whole image.
// Files with more than this are refused so that a small hostile file cannot take minutes.
constexpr int kMaxScans = 1000;

struct ErrorManager {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void on_error(j_common_ptr c) {
  auto* e = reinterpret_cast<ErrorManager*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}

// Warnings that mean pixels are missing or wrong.
bool is_corruption(int code) {
  return code == JWRN_JPEG_EOF || code == JWRN_HIT_MARKER || code == JWRN_HUFF_BAD_CODE ||
         code == JWRN_MUST_RESYNC;
}

void on_message(j_common_ptr c, int level) {
  if (level < 0 && is_corruption(c->err->msg_code)) on_error(c);
  // Every other message (trace output, benign warnings) is dropped: nothing on stderr.
}

void on_output(j_common_ptr) {}

void on_progress(j_common_ptr c) {
  if (!c->is_decompressor) return;
  auto* d = reinterpret_cast<j_decompress_ptr>(c);
  if (d->input_scan_number > kMaxScans) {
    auto* e = reinterpret_cast<ErrorManager*>(c->err);
    std::snprintf(e->message, sizeof e->message, "more than %d progressive scans", kMaxScans);
    std::longjmp(e->jump, 1);
  }
}

void install(jpeg_error_mgr& pub) {
  jpeg_std_error(&pub);
  pub.error_exit = on_error;
  pub.emit_message = on_message;
  pub.output_message = on_output;
}

struct Decoder {
  jpeg_decompress_struct cinfo{};
  ErrorManager err{};
  jpeg_progress_mgr progress{};
  bool created = false;
  ~Decoder() {
    if (created) jpeg_destroy_decompress(&cinfo);
  }
};

// Reads the header. False on a libjpeg error (message in d.err.message).
bool read_header(Decoder& d, std::span<const std::byte> data, std::size_t max_memory) {
  install(d.err.pub);
  d.cinfo.err = &d.err.pub;
  if (setjmp(d.err.jump)) return false;
  jpeg_create_decompress(&d.cinfo);
  d.created = true;
  // Progressive files buffer coefficients for the whole image; bound that memory too
  // (there is no backing store, so going over is an error, not a temporary file).
  d.cinfo.mem->max_memory_to_use = long(max_memory);
  d.progress.progress_monitor = on_progress;
  d.cinfo.progress = &d.progress;
  jpeg_mem_src(&d.cinfo, reinterpret_cast<const unsigned char*>(data.data()),
               static_cast<unsigned long>(data.size()));
  jpeg_read_header(&d.cinfo, TRUE);
  return true;
}

bool decode_rows(Decoder& d, Image<u8>* img) {
  if (setjmp(d.err.jump)) return false;
  jpeg_start_decompress(&d.cinfo);
  if (Index(d.cinfo.output_width) != img->width() ||
      Index(d.cinfo.output_height) != img->height() ||
      d.cinfo.output_components != img->channels()) {
    std::snprintf(d.err.message, sizeof d.err.message, "JPEG output size differs from its header");
    return false;
  }
  while (d.cinfo.output_scanline < d.cinfo.output_height) {
    JSAMPROW row = img->row(Index(d.cinfo.output_scanline));
    if (jpeg_read_scanlines(&d.cinfo, &row, 1) != 1) {
      std::snprintf(d.err.message, sizeof d.err.message, "JPEG scanline not decoded");
      return false;
    }
  }
  jpeg_finish_decompress(&d.cinfo);
  return true;
}

// Opens the file and picks the output colour space (grey stays grey, everything else RGB).
int open(Decoder& d, std::span<const std::byte> data, const Source& src) {
  if (!read_header(d, data, src.limit_bytes * 2 + (std::size_t(16) << 20)))
    bad_format(src, std::string("JPEG: ") + d.err.message);
  switch (d.cinfo.jpeg_color_space) {
    case JCS_GRAYSCALE:
      d.cinfo.out_color_space = JCS_GRAYSCALE;
      return 1;
    case JCS_YCbCr:
    case JCS_RGB:
      d.cinfo.out_color_space = JCS_RGB;
      return 3;
    case JCS_CMYK:
    case JCS_YCCK:
      fail(ErrorCode::Unsupported, src, "CMYK/YCCK (Adobe) JPEG is not supported");
    default:
      fail(ErrorCode::Unsupported, src, "JPEG colour space is not supported");
  }
}

struct Encoder {
  jpeg_compress_struct cinfo{};
  ErrorManager err{};
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  bool created = false;
  ~Encoder() {
    if (created) jpeg_destroy_compress(&cinfo);
    std::free(buffer);  // jpeg_mem_dest's buffer is malloc'd and survives the destroy
  }
};

bool encode_rows(Encoder& e, const Image<u8>* img, int quality) {
  install(e.err.pub);
  e.cinfo.err = &e.err.pub;
  if (setjmp(e.err.jump)) return false;
  jpeg_create_compress(&e.cinfo);
  e.created = true;
  jpeg_mem_dest(&e.cinfo, &e.buffer, &e.size);
  e.cinfo.image_width = JDIMENSION(img->width());
  e.cinfo.image_height = JDIMENSION(img->height());
  e.cinfo.input_components = img->channels();
  e.cinfo.in_color_space = img->channels() == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&e.cinfo);
  jpeg_set_quality(&e.cinfo, quality, TRUE);
  jpeg_start_compress(&e.cinfo, TRUE);
  while (e.cinfo.next_scanline < e.cinfo.image_height) {
    // libjpeg's API takes non-const rows but only reads them.
    JSAMPROW row = const_cast<u8*>(img->row(Index(e.cinfo.next_scanline)));
    jpeg_write_scanlines(&e.cinfo, &row, 1);
  }
  jpeg_finish_compress(&e.cinfo);
  return true;
}

}  // namespace

bool is_jpeg(std::span<const std::byte> head) {
  // The SOI marker; a file cut right after it is still a (truncated) JPEG.
  return head.size() >= 2 && head[0] == std::byte(0xff) && head[1] == std::byte(0xd8);
}

ImageInfo jpeg_info(std::span<const std::byte> data, const Source& src) {
  Decoder d;
  const int channels = open(d, data, src);
  return make_info(ImageFormat::Jpeg, Index(d.cinfo.image_width), Index(d.cinfo.image_height),
                   channels, d.cinfo.data_precision);
}

AnyImage decode_jpeg(std::span<const std::byte> data, const Source& src) {
  Decoder d;
  const int channels = open(d, data, src);
  if (d.cinfo.data_precision != 8)
    fail(ErrorCode::Unsupported, src,
         "JPEG with " + std::to_string(d.cinfo.data_precision) + "-bit samples is not supported");
  check_image_size(src, Index(d.cinfo.image_width), Index(d.cinfo.image_height), channels, 1);
  Image<u8> img(Index(d.cinfo.image_width), Index(d.cinfo.image_height), channels);
  if (!decode_rows(d, &img)) bad_format(src, std::string("JPEG: ") + d.err.message);
  return AnyImage(std::move(img));
}

std::vector<std::byte> encode_jpeg(const AnyImage& image, const WriteOptions& options,
                                   const Target& dst) {
  check_encodable(image, dst, "JPEG", false);
  if (image.channels() != 1 && image.channels() != 3)
    fail(ErrorCode::Unsupported, dst,
         "JPEG holds grey or RGB, not " + std::to_string(image.channels()) +
             " channels; drop the alpha channel first");
  if (options.quality < 1 || options.quality > 100)
    fail(ErrorCode::InvalidArgument, dst, "JPEG quality must be in 1..100");
  if (image.width() > JPEG_MAX_DIMENSION || image.height() > JPEG_MAX_DIMENSION)
    fail(ErrorCode::Unsupported, dst,
         "JPEG width and height must be at most " + std::to_string(JPEG_MAX_DIMENSION));
  Encoder e;
  if (!encode_rows(e, &image.get<u8>(), options.quality))
    fail(ErrorCode::Io, dst, std::string("JPEG encoder: ") + e.err.message);
  const auto* p = reinterpret_cast<const std::byte*>(e.buffer);
  return std::vector<std::byte>(p, p + e.size);
}

}  // namespace vc::io::detail
