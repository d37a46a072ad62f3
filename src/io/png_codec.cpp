// PNG (ISO/IEC 15948, W3C PNG 2nd ed.) through libspng. Decoding is progressive, row by row
// straight into the padded Image rows (interlaced files visit rows several times, in the
// order libspng's row info gives), so no second full-size buffer is needed.

#include "png_codec.hpp"

#include <spng.h>

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

namespace vc::io::detail {
namespace {

struct CtxFree {
  void operator()(spng_ctx* c) const { spng_ctx_free(c); }
};
using Ctx = std::unique_ptr<spng_ctx, CtxFree>;

// A libspng error code in words; running out of data is "truncated".
std::string reason(int err, std::string_view stage) {
  if (err == SPNG_EOF || err == SPNG_IO_EOF)
    return "truncated " + std::string(stage) + " (unexpected end of data)";
  return std::string(stage) + ": " + spng_strerror(err);
}

struct Layout {
  int channels = 0;
  int bit_depth = 0;  // of the decoded samples: 8 or 16
  int fmt = 0;        // libspng output format
  int flags = 0;      // libspng decode flags
};

int file_channels(const spng_ihdr& h) {
  switch (h.color_type) {
    case SPNG_COLOR_TYPE_GRAYSCALE:
      return 1;
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA:
      return 2;
    case SPNG_COLOR_TYPE_TRUECOLOR:
      return 3;
    case SPNG_COLOR_TYPE_INDEXED:
      return 3;
    default:
      return 4;
  }
}

Ctx open_decoder(std::span<const std::byte> data, const Source& src, spng_ihdr& ihdr) {
  Ctx ctx(spng_ctx_new(0));
  if (!ctx) fail(ErrorCode::LimitExceeded, src, "out of memory for the PNG decoder");
  // Bound what ancillary chunks may make libspng keep in memory.
  const std::size_t chunk_limit = std::min<std::size_t>(src.limit_bytes, std::size_t(1) << 28);
  spng_set_chunk_limits(ctx.get(), chunk_limit, chunk_limit);
  if (int e = spng_set_png_buffer(ctx.get(), data.data(), data.size()))
    bad_format(src, reason(e, "PNG buffer"));
  if (int e = spng_get_ihdr(ctx.get(), &ihdr)) bad_format(src, reason(e, "PNG header"));
  return ctx;
}

// Walks the chunk list (length, type, data, CRC) up to IEND so that a file cut anywhere,
// even inside the final CRC, is "truncated <chunk>" (libspng stops reading before that).
// Also checks, before anything is allocated, that the IDAT data could hold the image at all:
// deflate expands at most 1032:1 (zlib's technical notes), so a 100-byte file that claims a
// gigabyte of pixels is refused without allocating the gigabyte.
void check_chunks_complete(std::span<const std::byte> data, const spng_ihdr& h, int samples,
                           const Source& src) {
  std::uint64_t idat = 0;
  std::size_t pos = 8;
  for (;;) {
    if (data.size() - pos < 8) bad_format(src, "truncated PNG (no IEND chunk)");
    const auto* p = reinterpret_cast<const unsigned char*>(data.data()) + pos;
    const std::uint64_t length = std::uint64_t(p[0]) << 24 | p[1] << 16 | p[2] << 8 | p[3];
    std::string type(reinterpret_cast<const char*>(p + 4), 4);
    for (char& c : type)
      if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';
    if (length > 0x7fffffffu) bad_format(src, "PNG chunk " + type + " has a length over 2^31");
    if (length + 12 > data.size() - pos) bad_format(src, "truncated " + type + " chunk");
    pos += std::size_t(length) + 12;
    if (type == "IDAT") idat += length;
    if (type == "IEND") break;
  }
  // The filtered image without its filter bytes: a lower bound for interlaced files too.
  const std::uint64_t raw =
      (std::uint64_t(h.width) * std::uint64_t(samples) * h.bit_depth + 7) / 8 * h.height;
  if (idat * 1032 + 1032 < raw)
    bad_format(src, "truncated IDAT (" + std::to_string(idat) + " bytes cannot hold " +
                        std::to_string(raw) + " bytes of pixels)");
}

// libspng expands an index past the end of the palette without complaint; such a file is
// corrupt (PNG spec 11.2.3), so the indices are checked in a first pass when the palette
// is shorter than the bit depth allows.
void check_palette_indices(std::span<const std::byte> data, const Source& src) {
  spng_ihdr h{};
  Ctx ctx = open_decoder(data, src, h);
  spng_plte plte{};
  if (int e = spng_get_plte(ctx.get(), &plte)) bad_format(src, reason(e, "PLTE"));
  if (plte.n_entries >= (1u << h.bit_depth)) return;
  std::size_t size = 0;
  if (int e = spng_decoded_image_size(ctx.get(), SPNG_FMT_PNG, &size))
    bad_format(src, reason(e, "PNG header"));
  std::vector<unsigned char> raw(size);
  if (int e = spng_decode_image(ctx.get(), raw.data(), size, SPNG_FMT_PNG, 0))
    bad_format(src, reason(e, "IDAT"));
  const std::size_t row_bytes = (std::size_t(h.width) * h.bit_depth + 7) / 8;
  const unsigned mask = (1u << h.bit_depth) - 1;
  for (std::uint32_t y = 0; y < h.height; ++y)
    for (std::uint32_t x = 0; x < h.width; ++x) {
      const std::size_t bit = std::size_t(x) * h.bit_depth;
      const unsigned byte = raw[y * row_bytes + bit / 8];
      const unsigned index = (byte >> (8 - h.bit_depth - bit % 8)) & mask;
      if (index >= plte.n_entries)
        bad_format(src, "PNG palette index " + std::to_string(index) +
                            " out of range (palette has " + std::to_string(plte.n_entries) +
                            " colours)");
    }
}

bool has_trns(spng_ctx* ctx) {
  spng_trns trns{};
  return spng_get_trns(ctx, &trns) == 0;
}

Layout choose_layout(spng_ctx* ctx, const spng_ihdr& h) {
  Layout l;
  if (h.color_type == SPNG_COLOR_TYPE_INDEXED) {
    // Palette entries are RGB; a tRNS chunk gives them alpha.
    const bool alpha = has_trns(ctx);
    l.channels = alpha ? 4 : 3;
    l.bit_depth = 8;
    l.fmt = alpha ? SPNG_FMT_RGBA8 : SPNG_FMT_RGB8;
    l.flags = alpha ? SPNG_DECODE_TRNS : 0;
  } else if (h.color_type == SPNG_COLOR_TYPE_GRAYSCALE && h.bit_depth < 8) {
    // libspng scales 1/2/4-bit grey to the full 8-bit range (v * 255 / (2^bits - 1)).
    l.channels = 1;
    l.bit_depth = 8;
    l.fmt = SPNG_FMT_G8;
  } else {
    // The file's own sample layout; libspng gives 16-bit samples in host byte order.
    l.channels = file_channels(h);
    l.bit_depth = h.bit_depth;
    l.fmt = SPNG_FMT_PNG;
  }
  return l;
}

template <class T>
AnyImage decode_rows(spng_ctx* ctx, const spng_ihdr& h, const Layout& l, const Source& src) {
  Image<T> img(Index(h.width), Index(h.height), l.channels);
  const std::size_t row_bytes = std::size_t(img.row_elements()) * sizeof(T);
  std::size_t total = 0;
  if (int e = spng_decoded_image_size(ctx, l.fmt, &total)) bad_format(src, reason(e, "PNG header"));
  if (total != row_bytes * h.height) bad_format(src, "PNG decoded size does not match its header");
  if (int e = spng_decode_image(ctx, nullptr, 0, l.fmt, l.flags | SPNG_DECODE_PROGRESSIVE))
    bad_format(src, reason(e, "PNG image data"));
  int e = 0;
  do {
    spng_row_info info{};
    e = spng_get_row_info(ctx, &info);
    if (e) break;
    if (info.row_num >= h.height) bad_format(src, "PNG row index out of range");
    e = spng_decode_row(ctx, img.row(Index(info.row_num)), row_bytes);
  } while (e == 0);
  if (e != SPNG_EOI) bad_format(src, reason(e, "IDAT"));
  // libspng stops when the zlib stream ends; read on to IEND so that a file cut inside the
  // last IDAT's CRC or the IEND chunk is reported as truncated, not silently accepted.
  if (int t = spng_decode_chunks(ctx)) bad_format(src, reason(t, "chunks after IDAT"));
  return AnyImage(std::move(img));
}

struct BufferFree {
  void operator()(void* p) const { std::free(p); }
};

}  // namespace

bool is_png(std::span<const std::byte> head) {
  static constexpr unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return head.size() >= 8 && std::memcmp(head.data(), sig, 8) == 0;
}

ImageInfo png_info(std::span<const std::byte> data, const Source& src) {
  spng_ihdr h{};
  Ctx ctx = open_decoder(data, src, h);
  const Layout l = choose_layout(ctx.get(), h);
  return make_info(ImageFormat::Png, Index(h.width), Index(h.height), l.channels, int(h.bit_depth));
}

AnyImage decode_png(std::span<const std::byte> data, const Source& src) {
  spng_ihdr h{};
  Ctx ctx = open_decoder(data, src, h);
  const Layout l = choose_layout(ctx.get(), h);
  const std::size_t elem = l.bit_depth == 16 ? 2 : 1;
  check_image_size(src, Index(h.width), Index(h.height), l.channels, elem);
  check_chunks_complete(data, h, h.color_type == SPNG_COLOR_TYPE_INDEXED ? 1 : file_channels(h),
                        src);
  if (h.color_type == SPNG_COLOR_TYPE_INDEXED) check_palette_indices(data, src);
  if (elem == 2) return decode_rows<u16>(ctx.get(), h, l, src);
  return decode_rows<u8>(ctx.get(), h, l, src);
}

std::vector<std::byte> encode_png(const AnyImage& image, const WriteOptions& options,
                                  const Target& dst) {
  check_encodable(image, dst, "PNG", true);
  if (options.png_compression < 0 || options.png_compression > 9)
    fail(ErrorCode::InvalidArgument, dst, "PNG compression level must be in 0..9");
  if (image.width() > 0x7fffffff || image.height() > 0x7fffffff)
    fail(ErrorCode::Unsupported, dst, "PNG width and height must be below 2^31");

  Ctx ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) fail(ErrorCode::LimitExceeded, dst, "out of memory for the PNG encoder");
  spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, options.png_compression);

  static constexpr std::uint8_t color_types[5] = {
      0, SPNG_COLOR_TYPE_GRAYSCALE, SPNG_COLOR_TYPE_GRAYSCALE_ALPHA, SPNG_COLOR_TYPE_TRUECOLOR,
      SPNG_COLOR_TYPE_TRUECOLOR_ALPHA};
  spng_ihdr h{};
  h.width = std::uint32_t(image.width());
  h.height = std::uint32_t(image.height());
  h.bit_depth = image.depth() == Depth::U16 ? 16 : 8;
  h.color_type = color_types[image.channels()];
  auto check = [&](int e, std::string_view stage) {
    if (e)
      fail(ErrorCode::Io, dst,
           std::string("PNG encoder: ") + std::string(stage) + ": " + spng_strerror(e));
  };
  check(spng_set_ihdr(ctx.get(), &h), "header");
  check(spng_encode_image(ctx.get(), nullptr, 0, SPNG_FMT_PNG,
                          SPNG_ENCODE_PROGRESSIVE | SPNG_ENCODE_FINALIZE),
        "start");

  image.visit([&](const auto& img) {
    using T = typename std::remove_cvref_t<decltype(img)>::value_type;
    const std::size_t row_bytes = std::size_t(img.row_elements()) * sizeof(T);
    std::vector<unsigned char> row(row_bytes);
    for (Index y = 0; y < img.height(); ++y) {
      std::memcpy(row.data(), img.row(y), row_bytes);  // libspng may not take a const row
      const int e = spng_encode_row(ctx.get(), row.data(), row_bytes);
      if (e != 0 && !(e == SPNG_EOI && y + 1 == img.height())) check(e, "row");
    }
  });

  std::size_t len = 0;
  int err = 0;
  std::unique_ptr<void, BufferFree> buf(spng_get_png_buffer(ctx.get(), &len, &err));
  if (!buf || err) check(err ? err : SPNG_EINTERNAL, "output");
  const auto* p = static_cast<const std::byte*>(buf.get());
  return std::vector<std::byte>(p, p + len);
}

}  // namespace vc::io::detail
