// GIF (CompuServe GIF89a, with GIF87a) through giflib 5.2's record-by-record API.
//
// Read: every frame is composed on the logical screen as a viewer shows it — the frame's
// rectangle drawn over the canvas (transparent pixels leave the canvas as it was), then the
// frame's disposal applied before the next (keep, restore to background, restore to
// previous). The canvas starts transparent when any frame has a transparent colour, else
// as the background colour. Output: RGBA when a frame has a transparent colour, grey when
// every colour table is grey, RGB otherwise; u8. Frame delays (ms) and the NETSCAPE2.0 loop
// count go to ImageInfo. An index past the end of the colour table is black (as Pillow);
// a file that ends after a complete frame but before its trailer byte is accepted (common in
// the wild); any other truncation is an error.
//
// giflib's DGifSlurp is not used: it allocates each frame's raster from the frame header
// without a limit. Here every frame size is checked against the limit first, and frames are
// decoded row by row (interlaced rows in their four passes).
//
// Write: u8 grey, grey+alpha, RGB or RGBA images of at most 256 colours (alpha below 128 is
// transparent: GIF has one transparent index and no partial alpha); one global colour table
// when all frames fit in 256 colours together, else one per frame; frame delays in
// hundredths of a second and a NETSCAPE2.0 loop block for animations.

#include "gif_codec.hpp"

#include <gif_lib.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>

namespace vc::io::detail {
namespace {

struct Reader {
  std::span<const std::byte> data;
  std::size_t pos = 0;
};

int read_func(GifFileType* g, GifByteType* buf, int n) {
  auto* r = static_cast<Reader*>(g->UserData);
  const std::size_t k = std::min<std::size_t>(std::size_t(std::max(n, 0)), r->data.size() - r->pos);
  std::memcpy(buf, r->data.data() + r->pos, k);
  r->pos += k;
  return int(k);
}

struct GifCloser {
  void operator()(GifFileType* g) const {
    int err = 0;
    DGifCloseFile(g, &err);
  }
};
using Decoder = std::unique_ptr<GifFileType, GifCloser>;

std::string gif_error(int code) {
  const char* s = GifErrorString(code);
  return s ? s : "error " + std::to_string(code);
}

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
};

bool is_grey(const ColorMapObject* map) {
  for (int i = 0; i < map->ColorCount; ++i) {
    const GifColorType& c = map->Colors[i];
    if (c.Red != c.Green || c.Green != c.Blue) return false;
  }
  return true;
}

// The state of one pass over the file.
struct Decoded {
  int width = 0, height = 0;
  std::vector<Image<u8>> frames;  // RGBA canvases
  std::vector<int> delays_ms;
  int loop_count = 0;
  int images = 0;
  bool transparent = false;  // some frame has a transparent colour
  bool grey = true;          // every colour table is grey
};

// Walks the records. Frames up to `decode_frames` are decoded and composed; the rest are
// only looked at (their colour tables, delays and transparency). `file_transparent` (from a
// first walk that decodes nothing) says whether the canvas starts and is cleared to
// transparent or to the background colour.
Decoded walk(std::span<const std::byte> data, const Source& src, int decode_frames,
             bool file_transparent) {
  Reader reader{data};
  int err = 0;
  Decoder g(DGifOpen(&reader, read_func, &err));
  if (!g) {
    if (err == D_GIF_ERR_READ_FAILED || err == D_GIF_ERR_NO_SCRN_DSCR)
      bad_format(src, "truncated GIF header");
    bad_format(src, "GIF header: " + gif_error(err));
  }
  Decoded d;
  d.width = g->SWidth;
  d.height = g->SHeight;
  if (d.width <= 0 || d.height <= 0)
    bad_format(src, "GIF screen size " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                        " is empty");
  if (g->SColorMap && !is_grey(g->SColorMap)) d.grey = false;
  ImageBudget budget(src);
  const auto fail_gif = [&](std::string_view what) {
    if (g->Error == D_GIF_ERR_READ_FAILED || g->Error == D_GIF_ERR_EOF_TOO_SOON)
      bad_format(src, "truncated GIF " + std::string(what));
    bad_format(src, "GIF " + std::string(what) + ": " + gif_error(g->Error));
  };

  Image<u8> canvas, previous;
  GraphicsControlBlock gcb{DISPOSAL_UNSPECIFIED, false, 0, NO_TRANSPARENT_COLOR};
  bool pending_gcb = false;
  std::vector<GifPixelType> line;
  for (;;) {
    GifRecordType type;
    if (DGifGetRecordType(g.get(), &type) == GIF_ERROR) {
      if (reader.pos == data.size() && d.images > 0) break;  // no trailer: accepted
      fail_gif("record");
    }
    if (type == TERMINATE_RECORD_TYPE) break;
    if (type == EXTENSION_RECORD_TYPE) {
      int code = 0;
      GifByteType* ext = nullptr;
      if (DGifGetExtension(g.get(), &code, &ext) == GIF_ERROR) fail_gif("extension");
      bool netscape = false;
      bool first = true;
      while (ext) {
        if (code == GRAPHICS_EXT_FUNC_CODE && first) {
          if (DGifExtensionToGCB(ext[0], ext + 1, &gcb) == GIF_ERROR)
            bad_format(src, "GIF graphic control block is corrupt");
          pending_gcb = true;
        } else if (code == APPLICATION_EXT_FUNC_CODE && first) {
          netscape = ext[0] == 11 && (std::memcmp(ext + 1, "NETSCAPE2.0", 11) == 0 ||
                                      std::memcmp(ext + 1, "ANIMEXTS1.0", 11) == 0);
        } else if (netscape && ext[0] >= 3 && ext[1] == 1) {
          d.loop_count = ext[2] | ext[3] << 8;
        }
        first = false;
        if (DGifGetExtensionNext(g.get(), &ext) == GIF_ERROR) fail_gif("extension");
      }
      continue;
    }
    if (type != IMAGE_DESC_RECORD_TYPE) bad_format(src, "GIF record type is unknown");

    if (DGifGetImageDesc(g.get()) == GIF_ERROR) fail_gif("image descriptor");
    const GifImageDesc& desc = g->Image;
    const ColorMapObject* map = desc.ColorMap ? desc.ColorMap : g->SColorMap;
    if (!map) bad_format(src, "GIF frame " + std::to_string(d.images) + " has no colour table");
    if (!is_grey(map)) d.grey = false;
    const int transparent = pending_gcb ? gcb.TransparentColor : NO_TRANSPARENT_COLOR;
    if (transparent != NO_TRANSPARENT_COLOR) d.transparent = true;
    const int delay_ms = pending_gcb ? gcb.DelayTime * 10 : 0;
    const int disposal = pending_gcb ? gcb.DisposalMode : DISPOSAL_UNSPECIFIED;
    pending_gcb = false;
    gcb = {DISPOSAL_UNSPECIFIED, false, 0, NO_TRANSPARENT_COLOR};
    if (desc.Width <= 0 || desc.Height <= 0)
      bad_format(src, "GIF frame " + std::to_string(d.images) + " is empty");

    if (d.images >= decode_frames) {
      // Skip the frame's compressed data without decoding it.
      int code_size = 0;
      GifByteType* block = nullptr;
      if (DGifGetCode(g.get(), &code_size, &block) == GIF_ERROR) fail_gif("image data");
      while (block)
        if (DGifGetCodeNext(g.get(), &block) == GIF_ERROR) fail_gif("image data");
      d.delays_ms.push_back(delay_ms);
      ++d.images;
      continue;
    }

    if (canvas.empty()) {
      budget.take(d.width, d.height, 4, 1);  // the canvas
      canvas = Image<u8>::zeros(d.width, d.height, 4);
      // The background colour when the file has one and nothing is transparent.
      if (!file_transparent && g->SColorMap && g->SBackGroundColor < g->SColorMap->ColorCount) {
        const GifColorType& bg = g->SColorMap->Colors[g->SBackGroundColor];
        for (Index y = 0; y < d.height; ++y)
          for (Index x = 0; x < d.width; ++x) {
            u8* p = canvas.row(y) + 4 * x;
            p[0] = bg.Red, p[1] = bg.Green, p[2] = bg.Blue, p[3] = 255;
          }
      }
    }
    budget.take(d.width, d.height, 4, 1);  // the frame as shown
    if (disposal == DISPOSE_PREVIOUS) previous = canvas.clone();

    line.resize(std::size_t(desc.Width));
    // Interlaced rows come in four passes: every 8th from 0, every 8th from 4, every 4th
    // from 2, every 2nd from 1.
    static constexpr int start[4] = {0, 4, 2, 1}, step[4] = {8, 8, 4, 2};
    const int passes = desc.Interlace ? 4 : 1;
    for (int pass = 0; pass < passes; ++pass)
      for (int r = desc.Interlace ? start[pass] : 0; r < desc.Height;
           r += desc.Interlace ? step[pass] : 1) {
        if (DGifGetLine(g.get(), line.data(), desc.Width) == GIF_ERROR) fail_gif("image data");
        const int y = desc.Top + r;
        if (y < 0 || y >= d.height) continue;  // outside the screen: clipped, as viewers do
        u8* row = canvas.row(y);
        for (int i = 0; i < desc.Width; ++i) {
          const int x = desc.Left + i;
          const int index = line[std::size_t(i)];
          if (x < 0 || x >= d.width || index == transparent) continue;
          u8* p = row + 4 * x;
          if (index < map->ColorCount) {
            const GifColorType& c = map->Colors[index];
            p[0] = c.Red, p[1] = c.Green, p[2] = c.Blue;
          } else {
            p[0] = p[1] = p[2] = 0;
          }
          p[3] = 255;
        }
      }
    d.frames.push_back(canvas.clone());
    d.delays_ms.push_back(delay_ms);
    ++d.images;

    if (disposal == DISPOSE_BACKGROUND) {
      // Restore the frame's rectangle to the background: transparent when the file uses
      // transparency (what browsers do), else the background colour.
      Rgba bg{0, 0, 0, 0};
      if (!file_transparent && g->SColorMap && g->SBackGroundColor < g->SColorMap->ColorCount) {
        const GifColorType& c = g->SColorMap->Colors[g->SBackGroundColor];
        bg = {c.Red, c.Green, c.Blue, 255};
      }
      for (int y = std::max(0, desc.Top); y < std::min(d.height, desc.Top + desc.Height); ++y)
        for (int x = std::max(0, desc.Left); x < std::min(d.width, desc.Left + desc.Width); ++x) {
          u8* p = canvas.row(y) + 4 * x;
          p[0] = bg.r, p[1] = bg.g, p[2] = bg.b, p[3] = bg.a;
        }
    } else if (disposal == DISPOSE_PREVIOUS) {
      canvas = std::move(previous);
    }
  }
  if (d.images == 0) bad_format(src, "GIF has no image");
  return d;
}

// The decoded canvases in the channels the whole file needs.
std::vector<AnyImage> finish(Decoded&& d) {
  std::vector<AnyImage> out;
  const int ch = d.transparent ? 4 : d.grey ? 1 : 3;
  for (Image<u8>& f : d.frames) {
    if (ch == 4) {
      out.emplace_back(std::move(f));
      continue;
    }
    Image<u8> img(f.width(), f.height(), ch);
    for (Index y = 0; y < f.height(); ++y) {
      const u8* s = f.row(y);
      u8* o = img.row(y);
      for (Index x = 0; x < f.width(); ++x)
        for (int c = 0; c < ch; ++c) o[x * ch + c] = s[4 * x + c];
    }
    out.emplace_back(std::move(img));
  }
  return out;
}

// ---- Writing -----------------------------------------------------------------------

struct Writer {
  std::vector<std::byte> out;
};

int write_func(GifFileType* g, const GifByteType* buf, int n) {
  auto* w = static_cast<Writer*>(g->UserData);
  const auto* p = reinterpret_cast<const std::byte*>(buf);
  w->out.insert(w->out.end(), p, p + n);
  return n;
}

struct EncoderCloser {
  void operator()(GifFileType* g) const {
    int err = 0;
    EGifCloseFile(g, &err);
  }
};

struct MapFree {
  void operator()(ColorMapObject* m) const { GifFreeMapObject(m); }
};
using ColorMap = std::unique_ptr<ColorMapObject, MapFree>;

// A pixel as a palette key: RGB with the top byte 1 for opaque, or the one transparent key.
constexpr std::uint32_t kTransparentKey = 0;

std::uint32_t key_at(const u8* p, int ch) {
  const bool alpha = ch == 2 || ch == 4;
  if (alpha && p[ch - 1] < 128) return kTransparentKey;
  const std::uint32_t r = p[0], g = ch >= 3 ? p[1] : p[0], b = ch >= 3 ? p[2] : p[0];
  return 1u << 24 | r << 16 | g << 8 | b;
}

// Keys to palette indices; the transparent key (if any) gets the last index used.
struct GifPalette {
  std::unordered_map<std::uint32_t, int> index;
  std::vector<std::uint32_t> keys;
  bool add(std::uint32_t k) {
    if (index.count(k)) return true;
    if (keys.size() == 256) return false;
    index.emplace(k, int(keys.size()));
    keys.push_back(k);
    return true;
  }
  int transparent() const {
    const auto it = index.find(kTransparentKey);
    return it == index.end() ? NO_TRANSPARENT_COLOR : it->second;
  }
  ColorMap map() const {
    int size = 2;
    while (size < int(keys.size())) size *= 2;
    std::vector<GifColorType> colours(std::size_t(size), GifColorType{0, 0, 0});
    for (std::size_t i = 0; i < keys.size(); ++i)
      colours[i] = {GifByteType(keys[i] >> 16), GifByteType(keys[i] >> 8), GifByteType(keys[i])};
    return ColorMap(GifMakeMapObject(size, colours.data()));
  }
};

bool add_frame(GifPalette& p, const Image<u8>& f) {
  const int ch = f.channels();
  for (Index y = 0; y < f.height(); ++y) {
    const u8* row = f.row(y);
    for (Index x = 0; x < f.width(); ++x)
      if (!p.add(key_at(row + x * ch, ch))) return false;
  }
  return true;
}

int frame_delay_ms(const WriteOptions& o, std::size_t i, std::size_t n, const Target& dst) {
  if (o.frame_delays_ms.empty()) return 100;
  if (o.frame_delays_ms.size() != 1 && o.frame_delays_ms.size() != n)
    fail(ErrorCode::InvalidArgument, dst,
         "give one frame delay for all frames or one per frame (" + std::to_string(n) + "), not " +
             std::to_string(o.frame_delays_ms.size()));
  const int ms = o.frame_delays_ms[o.frame_delays_ms.size() == 1 ? 0 : i];
  if (ms < 0 || ms > 655350)
    fail(ErrorCode::InvalidArgument, dst, "frame delay must be in 0..655350 ms");
  return ms;
}

}  // namespace

bool is_gif(std::span<const std::byte> head) {
  return head.size() >= 6 &&
         (std::memcmp(head.data(), "GIF87a", 6) == 0 || std::memcmp(head.data(), "GIF89a", 6) == 0);
}

ImageInfo gif_info(std::span<const std::byte> data, const Source& src) {
  Decoded d = walk(data, src, 0, false);
  ImageInfo info = make_info(ImageFormat::Gif, d.width, d.height,
                             d.transparent ? 4
                             : d.grey      ? 1
                                           : 3,
                             8);
  info.images = d.images;
  info.delays_ms = std::move(d.delays_ms);
  info.loop_count = d.loop_count;
  return info;
}

std::vector<AnyImage> decode_gif(std::span<const std::byte> data, const Source& src, bool all) {
  const bool transparent = walk(data, src, 0, false).transparent;
  return finish(walk(data, src, all ? std::numeric_limits<int>::max() : 1, transparent));
}

std::vector<std::byte> encode_gif(std::span<const AnyImage> frames, const WriteOptions& o,
                                  const Target& dst) {
  if (frames.empty()) fail(ErrorCode::InvalidArgument, dst, "no images to write");
  for (const AnyImage& f : frames) {
    check_encodable(f, dst, "GIF", false);
    if (f.width() != frames[0].width() || f.height() != frames[0].height())
      fail(ErrorCode::InvalidArgument, dst, "the frames of a GIF animation must have one size");
  }
  if (frames[0].width() > 65535 || frames[0].height() > 65535)
    fail(ErrorCode::Unsupported, dst, "GIF width and height must be at most 65535");
  if (o.loop_count < 0 || o.loop_count > 65535)
    fail(ErrorCode::InvalidArgument, dst, "GIF loop count must be in 0..65535");

  // One global table when every frame's colours fit in it together.
  GifPalette global;
  bool use_global = true;
  bool any_transparent = false;
  for (const AnyImage& f : frames)
    if (use_global && !add_frame(global, f.get<u8>())) use_global = false;
  std::vector<GifPalette> locals;
  if (!use_global) {
    for (const AnyImage& f : frames) {
      locals.emplace_back();
      if (!add_frame(locals.back(), f.get<u8>())) too_many_colours(dst, "GIF", 256);
      any_transparent |= locals.back().transparent() != NO_TRANSPARENT_COLOR;
    }
  } else {
    any_transparent = global.transparent() != NO_TRANSPARENT_COLOR;
  }

  Writer w;
  int err = 0;
  std::unique_ptr<GifFileType, EncoderCloser> g(EGifOpen(&w, write_func, &err));
  if (!g) fail(ErrorCode::Io, dst, "GIF encoder: " + gif_error(err));
  auto check = [&](int rc, std::string_view what) {
    if (rc == GIF_ERROR)
      fail(ErrorCode::Io, dst, "GIF encoder: " + std::string(what) + ": " + gif_error(g->Error));
  };
  const bool animated = frames.size() > 1;
  EGifSetGifVersion(g.get(), true);
  const int width = int(frames[0].width()), height = int(frames[0].height());
  ColorMap global_map = use_global ? global.map() : nullptr;
  if (use_global && !global_map) fail(ErrorCode::LimitExceeded, dst, "out of memory");
  check(EGifPutScreenDesc(g.get(), width, height, 8, 0, global_map.get()), "screen");
  if (animated) {
    check(EGifPutExtensionLeader(g.get(), APPLICATION_EXT_FUNC_CODE), "loop block");
    check(EGifPutExtensionBlock(g.get(), 11, "NETSCAPE2.0"), "loop block");
    const GifByteType loop[3] = {1, GifByteType(o.loop_count & 0xff),
                                 GifByteType(o.loop_count >> 8)};
    check(EGifPutExtensionBlock(g.get(), 3, loop), "loop block");
    check(EGifPutExtensionTrailer(g.get()), "loop block");
  }
  std::vector<GifPixelType> line(static_cast<std::size_t>(width));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const GifPalette& pal = use_global ? global : locals[i];
    const int transparent = pal.transparent();
    if (animated || transparent != NO_TRANSPARENT_COLOR) {
      // Frames cover the whole screen; with transparency the previous frame must not show
      // through, so each is cleared (restored to background) before the next is drawn.
      GraphicsControlBlock gcb{
          animated ? (any_transparent ? DISPOSE_BACKGROUND : DISPOSE_DO_NOT) : DISPOSAL_UNSPECIFIED,
          false, 0, transparent};
      gcb.DelayTime = animated ? (frame_delay_ms(o, i, frames.size(), dst) + 5) / 10 : 0;
      GifByteType ext[4];
      const std::size_t n = EGifGCBToExtension(&gcb, ext);
      check(EGifPutExtension(g.get(), GRAPHICS_EXT_FUNC_CODE, int(n), ext), "control block");
    }
    ColorMap local_map = use_global ? nullptr : pal.map();
    check(EGifPutImageDesc(g.get(), 0, 0, width, height, false, local_map.get()), "frame");
    const Image<u8>& f = frames[i].get<u8>();
    const int ch = f.channels();
    for (Index y = 0; y < f.height(); ++y) {
      const u8* row = f.row(y);
      for (Index x = 0; x < f.width(); ++x)
        line[std::size_t(x)] = GifPixelType(pal.index.at(key_at(row + x * ch, ch)));
      check(EGifPutLine(g.get(), line.data(), width), "row");
    }
  }
  GifFileType* raw = g.release();
  if (EGifCloseFile(raw, &err) == GIF_ERROR)
    fail(ErrorCode::Io, dst, "GIF encoder: " + gif_error(err));
  return std::move(w.out);
}

}  // namespace vc::io::detail
