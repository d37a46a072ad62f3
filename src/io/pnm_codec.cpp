// Netpbm PNM (Poskanzer; netpbm's pbm(5), pgm(5), ppm(5)): P1/P4 bitmaps, P2/P5 grey,
// P3/P6 colour, ASCII or binary, '#' comments anywhere in the header, maxval 1..65535, and
// several images one after another in one stream.
//
// Sample values are kept as stored, not rescaled to the full range: a maxval-1000 file gives
// u16 samples 0..1000, a maxval-100 file gives u8 samples 0..100 (OpenCV 4.6 does the same for
// binary files; its ASCII 8-bit path rescales, see docs/io.md). maxval > 255 gives u16.
// Bitmaps: 1 is black, so a bit of 1 becomes 0 and a bit of 0 becomes 255.

#include "pnm_codec.hpp"

#include <string>

namespace vc::io::detail {
namespace {

bool is_space(int c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Skips whitespace and comments ('#' to the end of the line).
void skip_space(ByteReader& r) {
  for (;;) {
    const int c = r.peek();
    if (is_space(c)) {
      r.take(1, "");
    } else if (c == '#') {
      while (!r.at_end() && r.peek() != '\n' && r.peek() != '\r') r.take(1, "");
    } else {
      return;
    }
  }
}

// An unsigned decimal number of at most `max` (after whitespace and comments).
std::uint32_t read_number(ByteReader& r, std::string_view what, std::uint32_t max) {
  skip_space(r);
  if (r.at_end()) bad_format(r.source(), "truncated PNM " + std::string(what));
  if (r.peek() < '0' || r.peek() > '9')
    bad_format(r.source(), "PNM " + std::string(what) + " is not a number");
  std::uint64_t v = 0;
  while (!r.at_end() && r.peek() >= '0' && r.peek() <= '9') {
    v = v * 10 + std::uint64_t(r.u8(what) - '0');
    if (v > max)
      bad_format(r.source(), "PNM " + std::string(what) + " exceeds " + std::to_string(max));
  }
  return std::uint32_t(v);
}

struct Header {
  int kind = 0;  // 1..6 as in P1..P6
  Index width = 0;
  Index height = 0;
  int channels = 1;
  std::uint32_t maxval = 1;
  bool ascii() const { return kind <= 3; }
  bool bitmap() const { return kind == 1 || kind == 4; }
  bool wide() const { return maxval > 255; }
};

Header read_header(ByteReader& r) {
  Header h;
  if (r.remaining() < 2) bad_format(r.source(), "truncated PNM header");
  const auto magic = r.take(2, "PNM header");
  if (char(magic[0]) != 'P' || char(magic[1]) < '1' || char(magic[1]) > '6')
    bad_format(r.source(), "not a PNM file (magic must be P1..P6)");
  h.kind = char(magic[1]) - '0';
  h.channels = (h.kind == 3 || h.kind == 6) ? 3 : 1;
  // Sizes up to 2^31 - 1 parse; the allocation limit then decides.
  h.width = read_number(r, "width", 0x7fffffff);
  h.height = read_number(r, "height", 0x7fffffff);
  if (!h.bitmap()) {
    h.maxval = read_number(r, "maxval", 65535);
    if (h.maxval == 0) bad_format(r.source(), "PNM maxval is 0 (must be 1..65535)");
  }
  // Exactly one whitespace character separates the header from a binary raster.
  if (r.at_end()) bad_format(r.source(), "truncated PNM header");
  if (!is_space(r.peek())) bad_format(r.source(), "PNM header does not end in whitespace");
  r.take(1, "PNM header");
  return h;
}

template <class T>
void read_ascii(ByteReader& r, const Header& h, Image<T>& img) {
  for (Index y = 0; y < h.height; ++y) {
    T* row = img.row(y);
    for (Index i = 0; i < img.row_elements(); ++i) {
      if (h.bitmap()) {
        // Bitmap digits need no separators ("0110" is four pixels).
        skip_space(r);
        if (r.at_end()) bad_format(r.source(), "truncated PNM raster");
        const int c = r.u8("PNM raster");
        if (c != '0' && c != '1')
          bad_format(r.source(), "PBM raster holds a character other than 0 or 1");
        row[i] = c == '1' ? T(0) : T(255);
      } else {
        const std::uint32_t v = read_number(r, "sample", 65535);
        if (v > h.maxval)
          bad_format(r.source(), "PNM sample " + std::to_string(v) + " exceeds maxval " +
                                     std::to_string(h.maxval));
        row[i] = T(v);
      }
    }
  }
}

template <class T>
void read_binary(ByteReader& r, const Header& h, Image<T>& img) {
  for (Index y = 0; y < h.height; ++y) {
    T* row = img.row(y);
    if (h.bitmap()) {
      const auto bytes = r.take(std::size_t((h.width + 7) / 8), "PNM raster");
      for (Index x = 0; x < h.width; ++x)
        row[x] = ((unsigned(bytes[std::size_t(x / 8)]) >> (7 - x % 8)) & 1u) ? T(0) : T(255);
      continue;
    }
    const std::size_t n = std::size_t(img.row_elements());
    const auto bytes = r.take(n * (h.wide() ? 2 : 1), "PNM raster");
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t v = h.wide() ? (unsigned(bytes[2 * i]) << 8 | unsigned(bytes[2 * i + 1]))
                                       : unsigned(bytes[i]);
      if (v > h.maxval)
        bad_format(r.source(), "PNM sample " + std::to_string(v) + " exceeds maxval " +
                                   std::to_string(h.maxval));
      row[i] = T(v);
    }
  }
}

// The bytes the raster needs at least: exact for binary, one per sample for ASCII (a digit).
std::uint64_t min_raster_bytes(const Header& h) {
  const auto w = std::uint64_t(h.width), hh = std::uint64_t(h.height),
             c = std::uint64_t(h.channels);
  if (h.kind == 4) return (w + 7) / 8 * hh;
  if (h.ascii()) return w * hh * c;
  return w * hh * c * (h.wide() ? 2 : 1);
}

AnyImage read_one(ByteReader& r) {
  const Header h = read_header(r);
  check_image_size(r.source(), h.width, h.height, h.channels, h.wide() ? 2 : 1);
  // A raster larger than what is left cannot be complete: say so before allocating.
  if (min_raster_bytes(h) > r.remaining()) bad_format(r.source(), "truncated PNM raster");
  auto decode = [&]<class T>() {
    Image<T> img(h.width, h.height, h.channels);
    if (h.ascii())
      read_ascii(r, h, img);
    else
      read_binary(r, h, img);
    return AnyImage(std::move(img));
  };
  return h.wide() ? decode.template operator()<u16>() : decode.template operator()<u8>();
}

void put_number(std::vector<std::byte>& out, std::uint32_t v) {
  put_text(out, std::to_string(v));
}

}  // namespace

bool is_pnm(std::span<const std::byte> head) {
  return head.size() >= 2 && char(head[0]) == 'P' && char(head[1]) >= '1' && char(head[1]) <= '6';
}

ImageInfo pnm_info(std::span<const std::byte> data, const Source& src) {
  ByteReader r(data, src);
  const Header h = read_header(r);
  int bits = 1;
  while ((std::uint32_t(1) << bits) - 1 < h.maxval) ++bits;
  return make_info(ImageFormat::Pnm, h.width, h.height, h.channels, h.bitmap() ? 1 : bits);
}

AnyImage decode_pnm(std::span<const std::byte> data, const Source& src) {
  ByteReader r(data, src);
  return read_one(r);
}

std::vector<AnyImage> decode_pnm_all(std::span<const std::byte> data, const Source& src) {
  ByteReader r(data, src);
  std::vector<AnyImage> out;
  std::size_t total = 0;
  do {
    out.push_back(read_one(r));
    // The images of one stream share the limit, so a stream of many cannot exhaust memory.
    total +=
        checked_image_bytes(src.op, file_subject(src.name), out.back().width(), out.back().height(),
                            out.back().channels(), depth_bytes(out.back().depth()));
    if (total > src.limit_bytes)
      fail(ErrorCode::LimitExceeded, src,
           "the images of the stream exceed the limit of " + std::to_string(src.limit_bytes) +
               " bytes");
    skip_space(r);
  } while (!r.at_end());
  return out;
}

std::vector<std::byte> encode_pnm(const AnyImage& image, const WriteOptions& options,
                                  const Target& dst) {
  check_encodable(image, dst, "PNM", true);
  const int ch = image.channels();
  if (ch != 1 && ch != 3)
    fail(ErrorCode::Unsupported, dst,
         "PNM holds 1 (grey) or 3 (RGB) channels, not " + std::to_string(ch) +
             "; drop the alpha channel first");
  const bool bitmap = options.pnm_bitmap;
  if (bitmap && (ch != 1 || image.depth() != Depth::U8))
    fail(ErrorCode::Unsupported, dst, "a PBM bitmap is written from a 1-channel u8 image");
  const bool ascii = options.pnm_ascii;
  const bool wide = image.depth() == Depth::U16;
  const int kind = (bitmap ? 1 : ch == 1 ? 2 : 3) + (ascii ? 0 : 3);

  std::vector<std::byte> out;
  put_text(out, "P" + std::to_string(kind) + "\n");
  put_number(out, std::uint32_t(image.width()));
  put_text(out, " ");
  put_number(out, std::uint32_t(image.height()));
  put_text(out, "\n");
  if (!bitmap) put_text(out, wide ? "65535\n" : "255\n");

  image.visit([&](const auto& img) {
    using T = typename std::remove_cvref_t<decltype(img)>::value_type;
    if constexpr (sizeof(T) <= 2 && std::is_unsigned_v<T>) {
      for (Index y = 0; y < img.height(); ++y) {
        const T* row = img.row(y);
        if (bitmap) {
          if (ascii) {
            // Lines of at most 70 characters, as pbm(5) asks.
            for (Index x = 0; x < img.width(); ++x) {
              out.push_back(std::byte(row[x] < 128 ? '1' : '0'));
              if (x + 1 == img.width() || x % 69 == 68) out.push_back(std::byte('\n'));
            }
          } else {
            for (Index x = 0; x < img.width(); x += 8) {
              unsigned bits = 0;
              for (Index k = 0; k < 8 && x + k < img.width(); ++k)
                bits |= unsigned(row[x + k] < 128) << (7 - k);
              out.push_back(std::byte(bits));
            }
          }
        } else if (ascii) {
          std::size_t line = 0;
          for (Index i = 0; i < img.row_elements(); ++i) {
            const std::string s = std::to_string(unsigned(row[i]));
            if (line + s.size() + 1 > 70) {
              out.push_back(std::byte('\n'));
              line = 0;
            } else if (line > 0) {
              out.push_back(std::byte(' '));
              ++line;
            }
            put_text(out, s);
            line += s.size();
          }
          out.push_back(std::byte('\n'));
        } else {
          for (Index i = 0; i < img.row_elements(); ++i) {
            if (wide) out.push_back(std::byte(unsigned(row[i]) >> 8));
            out.push_back(std::byte(unsigned(row[i]) & 0xff));
          }
        }
      }
    }
  });
  return out;
}

}  // namespace vc::io::detail
