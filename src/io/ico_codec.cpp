// ICO and CUR (Microsoft's icon and cursor resources): a directory of entries, each its own
// size (up to 256×256) and stored either as a DIB (BITMAPINFOHEADER, colour rows and a 1-bit
// AND mask) or, since Windows Vista, as a whole PNG file. Written here: it is a container,
// and the entries reuse the BMP and PNG codecs.
//
//   file:   reserved 0 (u16), type 1 = ICO / 2 = CUR (u16), count (u16)
//   entry:  width, height (u8, 0 means 256), colours, reserved (u8 each),
//           ICO: planes, bits per pixel / CUR: hot spot x, y (u16 each),
//           bytes (u32), offset of the data from the start of the file (u32)
//
// Read: every entry as RGBA u8 (a 16-bit PNG entry is scaled to 8 bits, round(v/257));
// read_image gives the largest entry (then the deepest), as Pillow does.
// Write: u8 images of 1–4 channels and 1..256 pixels a side, each an entry as 32-bit RGBA:
// PNG from `ico_png_from` pixels wide (256 by default, as Windows writes), else a 32-bit DIB
// with its AND mask. CUR files carry the hot spot (clamped into each entry).

#include "ico_codec.hpp"

#include <algorithm>
#include <string>

#include "bmp_codec.hpp"
#include "png_codec.hpp"

namespace vc::io::detail {
namespace {

struct Entry {
  int width = 0, height = 0, bpp = 0;
  std::uint32_t bytes = 0, offset = 0;
};

struct Directory {
  bool cursor = false;
  std::vector<Entry> entries;
};

Directory read_directory(std::span<const std::byte> data, const Source& src) {
  ByteReader r(data, src);
  Directory d;
  if (r.u16le("ICO header") != 0) bad_format(src, "ICO reserved field is not 0");
  const unsigned type = r.u16le("ICO header");
  if (type != 1 && type != 2)
    bad_format(src, "ICO type " + std::to_string(type) + " is not 1 or 2");
  d.cursor = type == 2;
  const unsigned count = r.u16le("ICO header");
  if (count == 0) bad_format(src, "ICO has no entries");
  for (unsigned i = 0; i < count; ++i) {
    Entry e;
    const auto b = r.take(16, "ICO directory");
    e.width = int(b[0]) ? int(b[0]) : 256;
    e.height = int(b[1]) ? int(b[1]) : 256;
    e.bpp = int(unsigned(b[6]) | unsigned(b[7]) << 8);
    e.bytes = le32(b.data() + 8);
    e.offset = le32(b.data() + 12);
    if (e.offset > data.size() || e.bytes > data.size() - e.offset)
      bad_format(src, "truncated ICO entry " + std::to_string(i));
    if (e.bytes == 0) bad_format(src, "ICO entry " + std::to_string(i) + " is empty");
    d.entries.push_back(e);
  }
  return d;
}

// Any u8/u16 image of 1–4 channels as RGBA u8.
Image<u8> to_rgba8(const AnyImage& in) {
  Image<u8> out(in.width(), in.height(), 4);
  in.visit([&](const auto& img) {
    using T = typename std::remove_cvref_t<decltype(img)>::value_type;
    const int ch = img.channels();
    for (Index y = 0; y < img.height(); ++y)
      for (Index x = 0; x < img.width(); ++x) {
        auto v = [&](int c) -> u8 {
          const double s = double(img.at(x, y, c));
          if constexpr (std::is_same_v<T, u8>)
            return u8(s);
          else if constexpr (std::is_same_v<T, u16>)
            return u8((unsigned(s) * 255u + 32767u) / 65535u);
          else
            return u8(std::clamp(s, 0.0, 1.0) * 255.0 + 0.5);
        };
        u8* o = out.row(y) + 4 * x;
        if (ch <= 2) {
          o[0] = o[1] = o[2] = v(0);
          o[3] = ch == 2 ? v(1) : 255;
        } else {
          o[0] = v(0), o[1] = v(1), o[2] = v(2);
          o[3] = ch == 4 ? v(3) : 255;
        }
      }
  });
  return out;
}

Image<u8> decode_entry(std::span<const std::byte> data, const Entry& e, ImageBudget& budget) {
  const auto sub = data.subspan(e.offset, e.bytes);
  if (is_png(sub)) {
    AnyImage png = decode_png(sub, budget.source());
    budget.take(png.width(), png.height(), 4, 1);
    return to_rgba8(png);
  }
  return decode_ico_dib(sub, budget);
}

std::size_t largest(const Directory& d) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < d.entries.size(); ++i) {
    const Entry& a = d.entries[i];
    const Entry& b = d.entries[best];
    const long long area_a = (long long)a.width * a.height, area_b = (long long)b.width * b.height;
    if (area_a > area_b || (area_a == area_b && !d.cursor && a.bpp > b.bpp)) best = i;
  }
  return best;
}

}  // namespace

bool is_ico(std::span<const std::byte> head) {
  // reserved 0, type 1 or 2, and (when present) a non-zero count.
  if (head.size() < 4 || head[0] != std::byte(0) || head[1] != std::byte(0) ||
      (head[2] != std::byte(1) && head[2] != std::byte(2)) || head[3] != std::byte(0))
    return false;
  return head.size() < 6 || head[4] != std::byte(0) || head[5] != std::byte(0);
}

ImageInfo ico_info(std::span<const std::byte> data, const Source& src) {
  const Directory d = read_directory(data, src);
  const Entry& e = d.entries[largest(d)];
  ImageInfo info = make_info(ImageFormat::Ico, e.width, e.height, 4, 8);
  info.images = int(d.entries.size());
  return info;
}

std::vector<AnyImage> decode_ico(std::span<const std::byte> data, const Source& src, bool all) {
  const Directory d = read_directory(data, src);
  ImageBudget budget(src);
  std::vector<AnyImage> out;
  if (!all) {
    out.emplace_back(decode_entry(data, d.entries[largest(d)], budget));
    return out;
  }
  for (const Entry& e : d.entries) out.emplace_back(decode_entry(data, e, budget));
  return out;
}

std::vector<std::byte> encode_ico(std::span<const AnyImage> images, const WriteOptions& o,
                                  const Target& dst) {
  const std::string_view kind = o.cursor ? "CUR" : "ICO";
  if (images.empty()) fail(ErrorCode::InvalidArgument, dst, "no images to write");
  if (images.size() > 65535) fail(ErrorCode::Unsupported, dst, "ICO holds at most 65535 entries");
  if (o.ico_png_from < 0) fail(ErrorCode::InvalidArgument, dst, "ico_png_from must be >= 0");
  std::vector<std::vector<std::byte>> blobs;
  std::vector<Entry> entries;
  for (const AnyImage& img : images) {
    check_encodable(img, dst, kind, false);
    if (img.width() > 256 || img.height() > 256)
      fail(ErrorCode::Unsupported, dst,
           std::string(kind) + " entries are at most 256x256, not " + std::to_string(img.width()) +
               "x" + std::to_string(img.height()) + "; resize first");
    Image<u8> rgba = to_rgba8(img);
    if (img.width() >= o.ico_png_from) {
      const AnyImage any(std::move(rgba));
      blobs.push_back(encode_png(any, WriteOptions{}, dst));
    } else {
      blobs.push_back(encode_ico_dib(rgba));
    }
    Entry e;
    e.width = int(img.width());
    e.height = int(img.height());
    e.bytes = std::uint32_t(blobs.back().size());
    entries.push_back(e);
  }
  std::vector<std::byte> out;
  put_u16le(out, 0);
  put_u16le(out, o.cursor ? 2 : 1);
  put_u16le(out, std::uint32_t(entries.size()));
  std::uint64_t offset = 6 + 16 * std::uint64_t(entries.size());
  for (const Entry& e : entries) {
    out.push_back(std::byte(e.width == 256 ? 0 : e.width));
    out.push_back(std::byte(e.height == 256 ? 0 : e.height));
    out.push_back(std::byte(0));  // colours: 0, no palette
    out.push_back(std::byte(0));
    if (o.cursor) {
      put_u16le(out, std::uint32_t(std::clamp(o.hotspot_x, 0, e.width - 1)));
      put_u16le(out, std::uint32_t(std::clamp(o.hotspot_y, 0, e.height - 1)));
    } else {
      put_u16le(out, 1);   // planes
      put_u16le(out, 32);  // bits per pixel
    }
    put_u32le(out, e.bytes);
    if (offset > 0xffffffffu) fail(ErrorCode::Unsupported, dst, "ICO file over 4 GiB");
    put_u32le(out, std::uint32_t(offset));
    offset += e.bytes;
  }
  for (const auto& b : blobs) out.insert(out.end(), b.begin(), b.end());
  return out;
}

}  // namespace vc::io::detail
