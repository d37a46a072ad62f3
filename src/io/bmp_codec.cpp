// Windows BMP (Microsoft, "Bitmap Storage", BITMAPINFOHEADER/V4/V5; the OS/2 core header too).
// Read: 1/4/8-bit palettes, 16/24/32-bit, bottom-up or top-down (negative height), BI_RGB
// and BI_BITFIELDS / BI_ALPHABITFIELDS with any contiguous masks. RLE is Unsupported.
// Write: grey as an 8-bit grey palette, RGB as 24-bit, RGBA as 32-bit BI_BITFIELDS (V4).
//
// Channels on read: a palette of only greys gives 1 channel (as OpenCV does), other palettes
// 3; 32-bit gives 4 channels only when an alpha mask is declared (a BI_RGB 32-bit file's
// fourth byte is unused by definition). Mask fields narrower than 8 bits are scaled to 0..255
// by round(v * 255 / (2^bits - 1)).

#include "bmp_codec.hpp"

#include <algorithm>
#include <bit>
#include <string>

namespace vc::io::detail {
namespace {

constexpr std::uint32_t kBiRgb = 0, kBiRle8 = 1, kBiRle4 = 2, kBiBitfields = 3,
                        kBiAlphaBitfields = 6;

// One colour channel packed into a pixel word by a bit mask.
struct Field {
  std::uint32_t mask = 0;
  int shift = 0;
  int bits = 0;
  std::uint8_t get(std::uint32_t px) const {
    if (!mask) return 255;
    const std::uint32_t v = (px & mask) >> shift;
    if (bits == 8) return std::uint8_t(v);
    if (bits > 8) return std::uint8_t(v >> (bits - 8));
    const std::uint32_t maxv = (1u << bits) - 1;
    return std::uint8_t((v * 255 + maxv / 2) / maxv);
  }
};

Field make_field(std::uint32_t mask, const Source& src) {
  Field f;
  f.mask = mask;
  if (!mask) return f;
  f.shift = std::countr_zero(mask);
  f.bits = std::popcount(mask);
  if ((mask >> f.shift) != (f.bits == 32 ? 0xffffffffu : (1u << f.bits) - 1))
    bad_format(src, "BMP colour mask " + std::to_string(mask) + " is not contiguous");
  return f;
}

struct Header {
  std::uint32_t data_offset = 0;
  std::uint32_t header_size = 0;
  Index width = 0;
  Index height = 0;  // always positive; top_down says the order of rows
  bool top_down = false;
  int bpp = 0;
  std::uint32_t compression = kBiRgb;
  std::uint32_t masks[4] = {0, 0, 0, 0};  // R, G, B, A
  std::vector<std::uint8_t> palette;      // RGB triples
  int channels = 3;
};

// The info header (and masks and palette) that starts a DIB: after the 14-byte file header
// of a .bmp, or at the start of an ICO/CUR entry.
void read_info_header(ByteReader& r, Header& h) {
  const Source& src = r.source();
  h.header_size = r.u32le("BMP info header");
  std::int64_t w = 0, hh = 0;
  int planes = 0;
  std::uint32_t colours_used = 0;
  if (h.header_size == 12) {  // BITMAPCOREHEADER (OS/2 1.x)
    w = r.u16le("BMP core header");
    hh = r.u16le("BMP core header");
    planes = r.u16le("BMP core header");
    h.bpp = r.u16le("BMP core header");
  } else if (h.header_size >= 40 && h.header_size <= 124) {
    const std::size_t start = r.pos();
    w = r.s32le("BMP info header");
    hh = r.s32le("BMP info header");
    planes = r.u16le("BMP info header");
    h.bpp = r.u16le("BMP info header");
    h.compression = r.u32le("BMP info header");
    r.u32le("BMP info header");  // image size
    r.u32le("BMP info header");  // x pixels per metre
    r.u32le("BMP info header");  // y pixels per metre
    colours_used = r.u32le("BMP info header");
    r.u32le("BMP info header");  // important colours
    const bool bitfields = h.compression == kBiBitfields || h.compression == kBiAlphaBitfields;
    if (h.header_size >= 52) {
      for (int i = 0; i < 3; ++i) h.masks[i] = r.u32le("BMP colour masks");
      if (h.header_size >= 56) h.masks[3] = r.u32le("BMP colour masks");
      r.seek(start + h.header_size - 4, "BMP info header");
    } else if (bitfields) {
      // A 40-byte header is followed by the masks (three, or four for BI_ALPHABITFIELDS).
      for (int i = 0; i < 3; ++i) h.masks[i] = r.u32le("BMP colour masks");
      if (h.compression == kBiAlphaBitfields) h.masks[3] = r.u32le("BMP colour masks");
    }
    if (!bitfields && h.bpp >= 16) h.masks[3] = 0;  // BI_RGB has no alpha, whatever V4 says
  } else {
    bad_format(src, "BMP header size " + std::to_string(h.header_size) + " is unknown");
  }
  if (planes != 1) bad_format(src, "BMP plane count must be 1");
  if (h.compression == kBiRle8 || h.compression == kBiRle4)
    fail(ErrorCode::Unsupported, src, "RLE-compressed BMP is not supported");
  if (h.compression != kBiRgb && h.compression != kBiBitfields &&
      h.compression != kBiAlphaBitfields)
    fail(ErrorCode::Unsupported, src,
         "BMP compression " + std::to_string(h.compression) + " is not supported");
  if (w <= 0) bad_format(src, "BMP width " + std::to_string(w) + " must be positive");
  if (hh < 0) {
    h.top_down = true;
    hh = -hh;
  }
  h.width = Index(w);
  h.height = Index(hh);

  switch (h.bpp) {
    case 1:
    case 4:
    case 8: {
      if (h.compression != kBiRgb) bad_format(src, "BMP palette image with bit fields");
      const std::uint32_t max_colours = 1u << h.bpp;
      if (colours_used == 0) colours_used = max_colours;
      if (colours_used > max_colours)
        bad_format(src, "BMP palette of " + std::to_string(colours_used) + " colours for " +
                            std::to_string(h.bpp) + "-bit pixels");
      const std::size_t entry = h.header_size == 12 ? 3 : 4;
      h.palette.resize(std::size_t(colours_used) * 3);
      bool grey = true;
      for (std::uint32_t i = 0; i < colours_used; ++i) {
        const auto e = r.take(entry, "BMP palette");
        h.palette[3 * i + 0] = std::uint8_t(e[2]);
        h.palette[3 * i + 1] = std::uint8_t(e[1]);
        h.palette[3 * i + 2] = std::uint8_t(e[0]);
        grey = grey && e[0] == e[1] && e[1] == e[2];
      }
      h.channels = grey ? 1 : 3;
      break;
    }
    case 16:
    case 24:
    case 32: {
      const bool bitfields = h.compression != kBiRgb;
      if (bitfields && h.bpp == 24) bad_format(src, "24-bit BMP with bit fields");
      if (!bitfields) {
        if (h.bpp == 16) {
          h.masks[0] = 0x7c00, h.masks[1] = 0x03e0, h.masks[2] = 0x001f;
        } else {
          h.masks[0] = 0xff0000, h.masks[1] = 0x00ff00, h.masks[2] = 0x0000ff;
        }
        h.masks[3] = 0;
      }
      if (!h.masks[0] && !h.masks[1] && !h.masks[2])
        bad_format(src, "BMP colour masks are all zero");
      h.channels = h.masks[3] ? 4 : 3;
      break;
    }
    default:
      bad_format(src,
                 "BMP bits per pixel " + std::to_string(h.bpp) + " is not 1, 4, 8, 16, 24 or 32");
  }
}

Header read_header(ByteReader& r) {
  const Source& src = r.source();
  Header h;
  const auto magic = r.take(2, "BMP file header");
  if (char(magic[0]) != 'B' || char(magic[1]) != 'M')
    bad_format(src, "not a BMP file (magic must be BM)");
  r.u32le("BMP file header");  // file size: often wrong in the wild, not trusted
  r.u32le("BMP file header");  // reserved
  h.data_offset = r.u32le("BMP file header");
  read_info_header(r, h);
  return h;
}

// Bytes per row of the colour data (rows are padded to 4 bytes).
std::uint64_t row_stride(const Header& h) {
  return (std::uint64_t(h.width) * std::uint64_t(h.bpp) + 31) / 32 * 4;
}

// Decodes the colour rows that start at `pixels` (the caller checked they are all there)
// into img (h.channels channels).
void decode_rows(const Header& h, const std::uint8_t* pixels, Image<u8>& img, const Source& src) {
  const std::uint64_t stride = row_stride(h);
  Field fields[4];
  if (h.bpp >= 16)
    for (int i = 0; i < 4; ++i) fields[i] = make_field(h.masks[i], src);
  const std::size_t n_colours = h.palette.size() / 3;
  const int ch = img.channels();
  for (Index y = 0; y < h.height; ++y) {
    const Index file_row = h.top_down ? y : h.height - 1 - y;
    const auto* row = pixels + std::size_t(file_row) * stride;
    u8* out = img.row(y);
    if (h.bpp <= 8) {
      const int per_byte = 8 / h.bpp;
      const unsigned mask = (1u << h.bpp) - 1;
      for (Index x = 0; x < h.width; ++x) {
        const unsigned shift = unsigned(8 - h.bpp * (1 + x % per_byte));
        const std::size_t index = (row[x / per_byte] >> shift) & mask;
        if (index >= n_colours)
          bad_format(src, "BMP palette index " + std::to_string(index) +
                              " out of range (palette has " + std::to_string(n_colours) +
                              " colours)");
        if (ch == 1) {
          out[x] = h.palette[3 * index];
        } else {
          for (int c = 0; c < 3; ++c) out[ch * x + c] = h.palette[3 * index + std::size_t(c)];
        }
      }
    } else {
      const int bytes = h.bpp / 8;
      for (Index x = 0; x < h.width; ++x) {
        std::uint32_t px = 0;
        for (int b = 0; b < bytes; ++b) px |= std::uint32_t(row[x * bytes + b]) << (8 * b);
        for (int c = 0; c < std::min(ch, h.channels); ++c) out[ch * x + c] = fields[c].get(px);
      }
    }
  }
}

}  // namespace

bool is_bmp(std::span<const std::byte> head) {
  return head.size() >= 2 && char(head[0]) == 'B' && char(head[1]) == 'M';
}

ImageInfo bmp_info(std::span<const std::byte> data, const Source& src) {
  ByteReader r(data, src);
  const Header h = read_header(r);
  return make_info(ImageFormat::Bmp, h.width, h.height, h.channels, h.bpp <= 8 ? h.bpp : 8);
}

AnyImage decode_bmp(std::span<const std::byte> data, const Source& src) {
  ByteReader r(data, src);
  const Header h = read_header(r);
  check_image_size(src, h.width, h.height, h.channels, 1);
  // Check that every row is there before allocating.
  const std::uint64_t stride = row_stride(h);
  if (h.data_offset > data.size() || stride * std::uint64_t(h.height) > data.size() - h.data_offset)
    bad_format(src, "truncated BMP pixel data");
  Image<u8> img(h.width, h.height, h.channels);
  decode_rows(h, reinterpret_cast<const std::uint8_t*>(data.data()) + h.data_offset, img, src);
  return AnyImage(std::move(img));
}

Image<u8> decode_ico_dib(std::span<const std::byte> dib, ImageBudget& budget) {
  const Source& src = budget.source();
  ByteReader r(dib, src);
  Header h;
  read_info_header(r, h);
  // The height counts the colour rows and the AND mask rows together.
  if (h.height % 2 != 0) bad_format(src, "ICO entry height is not even (colour + mask rows)");
  h.height /= 2;
  if (h.height == 0) bad_format(src, "ICO entry is empty");
  if (h.top_down) bad_format(src, "ICO entry rows cannot be top-down");
  budget.take(h.width, h.height, 4, 1);
  const std::uint64_t stride = row_stride(h);
  const std::uint64_t mask_stride = (std::uint64_t(h.width) + 31) / 32 * 4;
  const std::size_t start = r.pos();
  const std::uint64_t colour_bytes = stride * std::uint64_t(h.height);
  // Some writers leave out the AND mask of a 32-bit entry, whose alpha says it all.
  const bool has_mask = dib.size() - start >= colour_bytes + mask_stride * std::uint64_t(h.height);
  if (dib.size() - start < colour_bytes || (!has_mask && h.bpp != 32))
    bad_format(src, "truncated ICO entry pixel data");
  Header colour = h;
  colour.channels = 3;
  Image<u8> img(h.width, h.height, 4);
  const auto* pixels = reinterpret_cast<const std::uint8_t*>(dib.data()) + start;
  if (h.bpp <= 8 && h.channels == 1) colour.channels = 1;
  // Colour rows: palette entries or BGR(A); 32-bit entries carry alpha in the fourth byte.
  if (h.bpp == 32) colour.masks[3] = 0xff000000u, colour.channels = 4;
  if (colour.channels == 1) {
    Image<u8> grey(h.width, h.height, 1);
    decode_rows(colour, pixels, grey, src);
    for (Index y = 0; y < h.height; ++y)
      for (Index x = 0; x < h.width; ++x)
        for (int c = 0; c < 3; ++c) img.at(x, y, c) = grey.at(x, y);
  } else {
    decode_rows(colour, pixels, img, src);
  }
  bool alpha_used = false;
  if (h.bpp == 32)
    for (Index y = 0; y < h.height && !alpha_used; ++y)
      for (Index x = 0; x < h.width; ++x) alpha_used |= img.at(x, y, 3) != 0;
  if (!alpha_used) {
    // The AND mask: 1 is transparent (a 32-bit entry whose alpha is all zero uses it too).
    const auto* mask = pixels + colour_bytes;
    for (Index y = 0; y < h.height; ++y) {
      const auto* row = mask + std::size_t(h.height - 1 - y) * mask_stride;
      for (Index x = 0; x < h.width; ++x)
        img.at(x, y, 3) = has_mask && ((row[x / 8] >> (7 - x % 8)) & 1) ? 0 : 255;
    }
  }
  return img;
}

std::vector<std::byte> encode_ico_dib(const Image<u8>& rgba) {
  const Index w = rgba.width(), h = rgba.height();
  const std::uint64_t mask_stride = (std::uint64_t(w) + 31) / 32 * 4;
  std::vector<std::byte> out;
  put_u32le(out, 40);
  put_u32le(out, std::uint32_t(w));
  put_u32le(out, std::uint32_t(2 * h));
  put_u16le(out, 1);
  put_u16le(out, 32);
  put_u32le(out, kBiRgb);
  put_u32le(out, std::uint32_t((std::uint64_t(w) * 4 + mask_stride) * std::uint64_t(h)));
  for (int i = 0; i < 4; ++i) put_u32le(out, 0);
  for (Index y = h - 1; y >= 0; --y)
    for (Index x = 0; x < w; ++x) {
      const u8* p = rgba.row(y) + 4 * x;
      out.push_back(std::byte(p[2]));
      out.push_back(std::byte(p[1]));
      out.push_back(std::byte(p[0]));
      out.push_back(std::byte(p[3]));
    }
  // The AND mask, for viewers that ignore alpha: transparent where alpha is 0.
  for (Index y = h - 1; y >= 0; --y) {
    std::vector<std::byte> row(std::size_t(mask_stride), std::byte(0));
    for (Index x = 0; x < w; ++x)
      if (rgba.at(x, y, 3) == 0) row[std::size_t(x / 8)] |= std::byte(0x80 >> (x % 8));
    out.insert(out.end(), row.begin(), row.end());
  }
  return out;
}

std::vector<std::byte> encode_bmp(const AnyImage& image, const WriteOptions&, const Target& dst) {
  check_encodable(image, dst, "BMP", false);
  const int ch = image.channels();
  if (ch == 2) fail(ErrorCode::Unsupported, dst, "BMP holds grey, RGB or RGBA, not grey+alpha");
  const Image<u8>& img = image.get<u8>();
  const int bpp = ch * 8;
  const std::uint64_t stride = (std::uint64_t(img.width()) * std::uint64_t(bpp) + 31) / 32 * 4;
  const std::uint32_t info_size = ch == 4 ? 108 : 40;
  const std::uint32_t palette_bytes = ch == 1 ? 256 * 4 : 0;
  const std::uint32_t offset = 14 + info_size + palette_bytes;
  const std::uint64_t file_size = offset + stride * std::uint64_t(img.height());
  if (file_size > 0xffffffffu || img.width() > 0x7fffffff || img.height() > 0x7fffffff)
    fail(ErrorCode::Unsupported, dst, "image too large for a BMP file (4 GiB)");

  std::vector<std::byte> out;
  out.reserve(std::size_t(file_size));
  put_text(out, "BM");
  put_u32le(out, std::uint32_t(file_size));
  put_u32le(out, 0);
  put_u32le(out, offset);
  put_u32le(out, info_size);
  put_u32le(out, std::uint32_t(img.width()));
  put_u32le(out, std::uint32_t(img.height()));  // positive: bottom-up, the usual order
  put_u16le(out, 1);
  put_u16le(out, std::uint32_t(bpp));
  put_u32le(out, ch == 4 ? kBiBitfields : kBiRgb);
  put_u32le(out, std::uint32_t(stride * std::uint64_t(img.height())));
  put_u32le(out, 2835);  // 72 dpi
  put_u32le(out, 2835);
  put_u32le(out, ch == 1 ? 256 : 0);
  put_u32le(out, 0);
  if (ch == 4) {
    put_u32le(out, 0x00ff0000);
    put_u32le(out, 0x0000ff00);
    put_u32le(out, 0x000000ff);
    put_u32le(out, 0xff000000);
    put_u32le(out, 0x73524742);                      // LCS_sRGB
    for (int i = 0; i < 12; ++i) put_u32le(out, 0);  // endpoints and gamma: unused for sRGB
  }
  if (ch == 1)
    for (std::uint32_t i = 0; i < 256; ++i) put_u32le(out, i * 0x010101u);
  for (Index y = img.height() - 1; y >= 0; --y) {
    const u8* row = img.row(y);
    const std::size_t start = out.size();
    for (Index x = 0; x < img.width(); ++x) {
      if (ch == 1) {
        out.push_back(std::byte(row[x]));
      } else {
        out.push_back(std::byte(row[ch * x + 2]));
        out.push_back(std::byte(row[ch * x + 1]));
        out.push_back(std::byte(row[ch * x + 0]));
        if (ch == 4) out.push_back(std::byte(row[ch * x + 3]));
      }
    }
    out.resize(start + std::size_t(stride), std::byte(0));
  }
  return out;
}

}  // namespace vc::io::detail
