// TIFF (Adobe TIFF 6.0, with the float and predictor additions of Adobe's Technical Notes)
// through libtiff 4.5, entirely in memory (TIFFClientOpenExt with our read/write/seek procs).
//
// Read, every page: 1/2/4/8/16-bit unsigned, 16-bit signed, 16/32-bit float samples; grey
// (min-is-black or min-is-white), RGB, palette, JPEG-compressed YCbCr and SGI LogLuv/LogL
// (float XYZ turned into linear RGB, as OpenCV does); one extra sample as alpha; contiguous or
// separate planes; strips or tiles; every compression libtiff has (LZW, Deflate, PackBits, JPEG,
// CCITT fax, ZSTD, LZMA, WebP, ...). Samples are kept as stored (associated alpha stays
// premultiplied); 1/2/4-bit grey is scaled to 0..255 as PNG's is and palettes give u8 RGB. CMYK,
// CIE L*a*b* and other photometric interpretations are Unsupported: right colours would need a
// colour profile.
//
// Write: u8/u16/s16/f32 with 1–4 channels (grey, grey+alpha, RGB, RGBA; alpha as an
// unassociated extra sample), or a palette of up to 256 colours; strips or tiles; none, LZW,
// Deflate, PackBits or JPEG; the horizontal predictor for integers and the floating-point
// predictor for floats with LZW and Deflate; several pages.
//
// Bounds before allocation: the image size against the limit; the compressed bytes against
// the most each compression can expand (none 1:1, PackBits 64:1, Deflate 1032:1, LZW 4096:1),
// so a small file cannot claim a huge raster; and libtiff's own allocations are capped at
// the limit (TIFFOpenOptionsSetMaxSingleMemAlloc).

#include "tiff_codec.hpp"

#include <tiffio.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "orientation.hpp"

namespace vc::io::detail {
namespace {

// ---- In-memory file for libtiff --------------------------------------------------------

struct MemoryFile {
  std::span<const std::byte> in;          // reading
  std::vector<std::byte>* out = nullptr;  // writing
  std::uint64_t pos = 0;
  std::string error;  // the first error libtiff reported
  std::uint64_t size() const { return out ? out->size() : in.size(); }
};

MemoryFile& file_of(thandle_t h) {
  return *static_cast<MemoryFile*>(h);
}

// Reads the input, or (while writing: libtiff reads back the directories it links pages
// with) what has been written so far.
tmsize_t read_proc(thandle_t h, void* buf, tmsize_t n) {
  MemoryFile& f = file_of(h);
  if (n < 0) return -1;
  const std::byte* data = f.out ? f.out->data() : f.in.data();
  const std::uint64_t size = f.size();
  if (f.pos >= size) return 0;
  const std::uint64_t k = std::min<std::uint64_t>(std::uint64_t(n), size - f.pos);
  std::memcpy(buf, data + f.pos, std::size_t(k));
  f.pos += k;
  return tmsize_t(k);
}

tmsize_t write_proc(thandle_t h, void* buf, tmsize_t n) {
  MemoryFile& f = file_of(h);
  if (n < 0 || !f.out) return -1;
  const std::uint64_t end = f.pos + std::uint64_t(n);
  if (end > f.out->size()) f.out->resize(std::size_t(end));
  std::memcpy(f.out->data() + f.pos, buf, std::size_t(n));
  f.pos = end;
  return n;
}

toff_t seek_proc(thandle_t h, toff_t off, int whence) {
  MemoryFile& f = file_of(h);
  std::uint64_t base = 0;
  if (whence == SEEK_CUR) base = f.pos;
  if (whence == SEEK_END) base = f.size();
  const std::uint64_t p = base + off;
  // libtiff seeks past the end of a file being written before it writes there.
  if (!f.out && p > f.in.size()) return toff_t(-1);
  f.pos = p;
  return p;
}

int close_proc(thandle_t) {
  return 0;
}
toff_t size_proc(thandle_t h) {
  return file_of(h).size();
}

int map_proc(thandle_t h, void** base, toff_t* size) {
  MemoryFile& f = file_of(h);
  if (f.out) return 0;
  *base = const_cast<std::byte*>(f.in.data());  // libtiff only reads a mapped file
  *size = f.in.size();
  return 1;
}
void unmap_proc(thandle_t, void*, toff_t) {}

int on_error(TIFF*, void* user, const char* module, const char* fmt, va_list ap) {
  auto& f = *static_cast<MemoryFile*>(user);
  if (f.error.empty()) {
    char msg[512];
    std::vsnprintf(msg, sizeof msg, fmt, ap);
    f.error = (module && *module ? std::string(module) + ": " : std::string()) + msg;
  }
  return 1;  // handled: nothing is printed
}
int on_warning(TIFF*, void*, const char*, const char*, va_list) {
  return 1;
}

struct TiffClose {
  void operator()(TIFF* t) const { TIFFClose(t); }
};
using TiffPtr = std::unique_ptr<TIFF, TiffClose>;

struct OptionsFree {
  void operator()(TIFFOpenOptions* o) const { TIFFOpenOptionsFree(o); }
};

TiffPtr open_tiff(MemoryFile& f, const char* mode, std::size_t max_alloc) {
  std::unique_ptr<TIFFOpenOptions, OptionsFree> opts(TIFFOpenOptionsAlloc());
  if (!opts) return nullptr;
  TIFFOpenOptionsSetMaxSingleMemAlloc(
      opts.get(), tmsize_t(std::min<std::size_t>(max_alloc, std::size_t(1) << 62)));
  TIFFOpenOptionsSetErrorHandlerExtR(opts.get(), on_error, &f);
  TIFFOpenOptionsSetWarningHandlerExtR(opts.get(), on_warning, &f);
  return TiffPtr(TIFFClientOpenExt("memory", mode, &f, read_proc, write_proc, seek_proc, close_proc,
                                   size_proc, map_proc, unmap_proc, opts.get()));
}

std::string libtiff_reason(const MemoryFile& f, std::string_view what) {
  return "TIFF " + std::string(what) + (f.error.empty() ? std::string() : ": " + f.error);
}

// ---- Reading -----------------------------------------------------------------------

float half_to_float(std::uint16_t h) {
  const int sign = h >> 15, exp = (h >> 10) & 31, mant = h & 1023;
  float v;
  if (exp == 0) {
    v = std::ldexp(float(mant), -24);
  } else if (exp == 31) {
    v = mant ? NAN : INFINITY;
  } else {
    v = std::ldexp(float(mant | 1024), exp - 25);
  }
  return sign ? -v : v;
}

enum class Kind { Grey, Rgb, Palette };

struct Page {
  std::uint32_t width = 0, height = 0;
  std::uint16_t spp = 1, bps = 1, format = SAMPLEFORMAT_UINT, photometric = 0,
                planar = PLANARCONFIG_CONTIG, compression = COMPRESSION_NONE,
                orientation = ORIENTATION_TOPLEFT;
  bool tiled = false;
  std::uint32_t tile_w = 0, tile_h = 0, rows_per_strip = 0;
  Kind kind = Kind::Grey;
  bool min_is_white = false;
  int colour_samples = 1;  // samples before the extra ones
  bool alpha = false;
  int channels = 1;  // of the decoded image
  Depth depth = Depth::U8;
  std::uint16_t *red = nullptr, *green = nullptr, *blue = nullptr;  // palette
  bool palette_16bit = true;
  bool xyz = false;  // LogLuv: libtiff decodes CIE XYZ floats, turned into linear RGB
};

std::string photometric_name(std::uint16_t p) {
  switch (p) {
    case PHOTOMETRIC_SEPARATED:
      return "CMYK (separated)";
    case PHOTOMETRIC_CIELAB:
    case PHOTOMETRIC_ICCLAB:
    case PHOTOMETRIC_ITULAB:
      return "CIE L*a*b*";
    case PHOTOMETRIC_YCBCR:
      return "YCbCr without JPEG compression";
    case PHOTOMETRIC_MASK:
      return "transparency mask";
    default:
      return std::to_string(p);
  }
}

// Reads and checks one directory's tags; chooses the decoded layout.
Page read_page(TIFF* tif, const MemoryFile& f, const Source& src) {
  Page p;
  if (!TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &p.width) ||
      !TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &p.height))
    bad_format(src, libtiff_reason(f, "directory has no image size"));
  TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &p.spp);
  TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &p.bps);
  TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &p.format);
  TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &p.planar);
  TIFFGetFieldDefaulted(tif, TIFFTAG_COMPRESSION, &p.compression);
  TIFFGetFieldDefaulted(tif, TIFFTAG_ORIENTATION, &p.orientation);
  if (p.orientation < 1 || p.orientation > 8) p.orientation = ORIENTATION_TOPLEFT;
  if (!TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &p.photometric)) {
    // Required, but often missing in the wild: libtiff's own guess.
    p.photometric = p.spp >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK;
  }
  p.tiled = TIFFIsTiled(tif);
  if (p.tiled) {
    TIFFGetField(tif, TIFFTAG_TILEWIDTH, &p.tile_w);
    TIFFGetField(tif, TIFFTAG_TILELENGTH, &p.tile_h);
    if (p.tile_w == 0 || p.tile_h == 0) bad_format(src, "TIFF tile size is zero");
  } else {
    TIFFGetFieldDefaulted(tif, TIFFTAG_ROWSPERSTRIP, &p.rows_per_strip);
    if (p.rows_per_strip == 0) bad_format(src, "TIFF rows per strip is zero");
    p.rows_per_strip = std::min(p.rows_per_strip, std::max<std::uint32_t>(p.height, 1));
  }
  if (p.width == 0 || p.height == 0)
    bad_format(src, "image size " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                        " is empty");
  if (p.spp == 0) bad_format(src, "TIFF samples per pixel is zero");

  switch (p.photometric) {
    case PHOTOMETRIC_MINISBLACK:
    case PHOTOMETRIC_MINISWHITE:
      p.kind = Kind::Grey;
      p.colour_samples = 1;
      p.min_is_white = p.photometric == PHOTOMETRIC_MINISWHITE;
      break;
    case PHOTOMETRIC_RGB:
      p.kind = Kind::Rgb;
      p.colour_samples = 3;
      break;
    case PHOTOMETRIC_PALETTE:
      p.kind = Kind::Palette;
      p.colour_samples = 1;
      if (!TIFFGetField(tif, TIFFTAG_COLORMAP, &p.red, &p.green, &p.blue))
        bad_format(src, "TIFF palette image has no colour map");
      break;
    case PHOTOMETRIC_LOGLUV:
    case PHOTOMETRIC_LOGL:
      // SGI's LogLuv/LogL (what cv::imwrite writes for float RGB/grey): libtiff decodes to
      // float XYZ / Y on request.
      if (p.compression != COMPRESSION_SGILOG && p.compression != COMPRESSION_SGILOG24)
        bad_format(src, "TIFF LogLuv data without SGILog compression");
      if (!TIFFSetField(tif, TIFFTAG_SGILOGDATAFMT, SGILOGDATAFMT_FLOAT))
        bad_format(src, libtiff_reason(f, "LogLuv decoder"));
      TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &p.bps);
      TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &p.format);
      p.xyz = p.photometric == PHOTOMETRIC_LOGLUV;
      p.kind = p.xyz ? Kind::Rgb : Kind::Grey;
      p.colour_samples = p.xyz ? 3 : 1;
      break;
    case PHOTOMETRIC_YCBCR:
      if (p.compression == COMPRESSION_JPEG || p.compression == COMPRESSION_OJPEG) {
        // libjpeg converts to RGB inside libtiff.
        TIFFSetField(tif, TIFFTAG_JPEGCOLORMODE, JPEGCOLORMODE_RGB);
        p.kind = Kind::Rgb;
        p.colour_samples = 3;
        break;
      }
      [[fallthrough]];
    default:
      fail(ErrorCode::Unsupported, src,
           "TIFF photometric interpretation " + photometric_name(p.photometric) +
               " is not supported");
  }
  if (p.spp < p.colour_samples)
    bad_format(src, "TIFF has " + std::to_string(p.spp) + " samples per pixel for " +
                        std::to_string(p.colour_samples) + " colour samples");
  const int extra = p.spp - p.colour_samples;
  if (extra > 1 || (extra == 1 && p.kind == Kind::Palette))
    fail(ErrorCode::Unsupported, src,
         "TIFF with " + std::to_string(p.spp) + " samples per pixel (" + std::to_string(extra) +
             " extra) is not supported");
  p.alpha = extra == 1;  // associated, unassociated or unspecified: the 4th (2nd) channel
  p.channels = p.kind == Kind::Palette ? 3 : p.colour_samples + (p.alpha ? 1 : 0);

  const auto unsupported_depth = [&] {
    static const char* formats[] = {"",     "unsigned",    "signed",       "float",
                                    "void", "complex int", "complex float"};
    fail(ErrorCode::Unsupported, src,
         "TIFF with " + std::to_string(p.bps) + "-bit " +
             (p.format < 7 ? formats[p.format] : "unknown") + " samples is not supported");
  };
  if (p.format == SAMPLEFORMAT_VOID) p.format = SAMPLEFORMAT_UINT;
  if (p.format == SAMPLEFORMAT_UINT) {
    if (p.bps == 16) {
      p.depth = Depth::U16;
    } else if (p.bps == 8 ||
               (p.bps < 8 && (p.bps == 1 || p.bps == 2 || p.bps == 4) && p.kind != Kind::Rgb)) {
      p.depth = Depth::U8;
    } else {
      unsupported_depth();
    }
  } else if (p.format == SAMPLEFORMAT_INT && p.bps == 16) {
    p.depth = Depth::S16;
  } else if (p.format == SAMPLEFORMAT_IEEEFP && (p.bps == 16 || p.bps == 32)) {
    p.depth = Depth::F32;
  } else {
    unsupported_depth();
  }
  if (p.kind == Kind::Palette) {
    if (p.depth != Depth::U8) unsupported_depth();
    p.depth = Depth::U8;
    // A map whose entries all fit in 8 bits is an old-style 8-bit map (as libtiff's RGBA
    // interface takes it); otherwise entries are 16-bit and their high byte is the colour.
    // (Writers store c * 257 or c << 8; the high byte gives c for both, as Pillow reads it.
    // libtiff's RGBA interface scales by 255/65535 and gives c - 1 for c << 8.)
    const std::size_t n = std::size_t(1) << p.bps;
    p.palette_16bit = false;
    for (std::size_t i = 0; i < n; ++i)
      if (p.red[i] >= 256 || p.green[i] >= 256 || p.blue[i] >= 256) p.palette_16bit = true;
  }
  if (p.min_is_white && p.depth == Depth::F32) unsupported_depth();
  return p;
}

std::uint64_t max_expansion(std::uint16_t compression) {
  switch (compression) {
    case COMPRESSION_NONE:
      return 1;
    case COMPRESSION_PACKBITS:
      return 64;
    case COMPRESSION_ADOBE_DEFLATE:
    case COMPRESSION_DEFLATE:
      return 1032;
    case COMPRESSION_LZW:
      return 4096;
    default:
      return 0;  // no simple bound (fax and JPEG codes compress flat areas to bits)
  }
}

// A file of a few bytes must not make us allocate a huge raster: the strips' compressed
// bytes, times the most the compression can expand, must reach the raster's size.
void check_data_present(TIFF* tif, const Page& p, std::span<const std::byte> data,
                        const Source& src) {
  const std::uint32_t n = p.tiled ? TIFFNumberOfTiles(tif) : TIFFNumberOfStrips(tif);
  if (n == 0) bad_format(src, "TIFF has no strips or tiles");
  // Each strip or tile needs an offset and a byte count in the file.
  if (std::uint64_t(n) > data.size() / 2 + 1)
    bad_format(src, "TIFF claims " + std::to_string(n) + " strips or tiles in a file of " +
                        std::to_string(data.size()) + " bytes");
  const std::uint64_t ratio = max_expansion(p.compression);
  if (ratio == 0) return;
  std::uint64_t stored = 0;
  for (std::uint32_t s = 0; s < n; ++s) {
    int err = 0;
    stored += TIFFGetStrileByteCountWithErr(tif, s, &err);
    if (err) bad_format(src, "TIFF strip byte counts are missing or corrupt");
  }
  const std::uint64_t raw =
      (std::uint64_t(p.width) * p.spp * p.bps + 7) / 8 * std::uint64_t(p.height);
  if (stored * ratio < raw)
    bad_format(src, "truncated TIFF (" + std::to_string(stored) + " bytes of strips cannot hold " +
                        std::to_string(raw) + " bytes of pixels)");
}

// Writes the samples of one decoded strip or tile row into the image: `src_row` holds
// `count` pixels of `samples` samples each (one plane when separate) starting at column x0.
template <class T>
void store_row(const Page& p, const std::uint8_t* src_row, Index x0, Index count, int plane,
               Image<T>& img, Index y) {
  const int ch = img.channels();
  const int samples = p.planar == PLANARCONFIG_SEPARATE ? 1 : p.spp;
  T* out = img.row(y);
  // The common case: the file's samples are the image's, in the same layout.
  if (samples == ch && p.kind != Kind::Palette && !p.min_is_white && p.bps == 8 * sizeof(T)) {
    std::memcpy(out + x0 * ch, src_row, std::size_t(count) * std::size_t(ch) * sizeof(T));
    return;
  }
  for (Index i = 0; i < count; ++i) {
    const Index x = x0 + i;
    for (int s = 0; s < samples; ++s) {
      const int sample = p.planar == PLANARCONFIG_SEPARATE ? plane : s;
      const std::size_t k = std::size_t(i) * std::size_t(samples) + std::size_t(s);
      if constexpr (std::is_same_v<T, u8>) {
        unsigned v;
        if (p.bps == 8) {
          v = src_row[k];
        } else {
          const std::size_t bit = k * p.bps;
          v = (src_row[bit / 8] >> (8 - p.bps - bit % 8)) & ((1u << p.bps) - 1);
        }
        if (p.kind == Kind::Palette) {
          const auto cvt = [&](std::uint16_t e) { return u8(p.palette_16bit ? e >> 8 : e); };
          out[3 * x + 0] = cvt(p.red[v]);
          out[3 * x + 1] = cvt(p.green[v]);
          out[3 * x + 2] = cvt(p.blue[v]);
          continue;
        }
        if (p.bps < 8) v = v * 255u / ((1u << p.bps) - 1);
        if (p.min_is_white && sample == 0) v = 255u - v;
        out[x * ch + sample] = u8(v);
      } else if constexpr (std::is_same_v<T, f32>) {
        float v;
        if (p.bps == 16) {
          std::uint16_t h;
          std::memcpy(&h, src_row + 2 * k, 2);
          v = half_to_float(h);
        } else {
          std::memcpy(&v, src_row + 4 * k, 4);
        }
        out[x * ch + sample] = v;
      } else {
        T v;
        std::memcpy(&v, src_row + sizeof(T) * k, sizeof(T));
        if constexpr (std::is_same_v<T, u16>)
          if (p.min_is_white && sample == 0) v = T(65535 - v);
        out[x * ch + sample] = v;
      }
    }
  }
}

template <class T>
Image<T> read_pixels(TIFF* tif, const Page& p, MemoryFile& f, const Source& src) {
  Image<T> img(Index(p.width), Index(p.height), p.channels);
  const int planes = p.planar == PLANARCONFIG_SEPARATE ? p.spp : 1;
  const int samples = p.planar == PLANARCONFIG_SEPARATE ? 1 : p.spp;
  const std::uint64_t pixel_bits = std::uint64_t(samples) * p.bps;
  if (p.tiled) {
    const std::uint64_t tile_row = (std::uint64_t(p.tile_w) * pixel_bits + 7) / 8;
    const std::uint64_t tile_bytes = tile_row * p.tile_h;
    if (tile_bytes > src.limit_bytes)
      fail(ErrorCode::LimitExceeded, src,
           "TIFF tile of " + std::to_string(p.tile_w) + "x" + std::to_string(p.tile_h) +
               " exceeds the limit");
    if (tmsize_t(tile_bytes) != TIFFTileSize(tif))
      bad_format(src, libtiff_reason(f, "tile size does not match its samples"));
    std::vector<std::uint8_t> buf(static_cast<std::size_t>(tile_bytes));
    for (int plane = 0; plane < planes; ++plane)
      for (std::uint32_t ty = 0; ty < p.height; ty += p.tile_h)
        for (std::uint32_t tx = 0; tx < p.width; tx += p.tile_w) {
          const std::uint32_t tile = TIFFComputeTile(tif, tx, ty, 0, std::uint16_t(plane));
          if (TIFFReadEncodedTile(tif, tile, buf.data(), tmsize_t(tile_bytes)) < 0)
            bad_format(src, libtiff_reason(f, "tile " + std::to_string(tile) + " not decoded"));
          const Index cols = Index(std::min(p.tile_w, p.width - tx));
          const std::uint32_t rows = std::min(p.tile_h, p.height - ty);
          for (std::uint32_t r = 0; r < rows; ++r)
            store_row<T>(p, buf.data() + r * tile_row, Index(tx), cols, plane, img, Index(ty + r));
        }
  } else {
    const std::uint64_t row_bytes = (std::uint64_t(p.width) * pixel_bits + 7) / 8;
    const std::uint64_t strip_bytes = row_bytes * p.rows_per_strip;
    std::vector<std::uint8_t> buf(static_cast<std::size_t>(strip_bytes));
    const std::uint32_t strips_per_plane = (p.height + p.rows_per_strip - 1) / p.rows_per_strip;
    for (int plane = 0; plane < planes; ++plane)
      for (std::uint32_t s = 0; s < strips_per_plane; ++s) {
        const std::uint32_t strip = std::uint32_t(plane) * strips_per_plane + s;
        const std::uint32_t y0 = s * p.rows_per_strip;
        const std::uint32_t rows = std::min(p.rows_per_strip, p.height - y0);
        const tmsize_t want = tmsize_t(row_bytes * rows);
        const tmsize_t got = TIFFReadEncodedStrip(tif, strip, buf.data(), want);
        if (got < 0)
          bad_format(src, libtiff_reason(f, "strip " + std::to_string(strip) + " not decoded"));
        if (got < want) bad_format(src, "truncated TIFF strip " + std::to_string(strip));
        for (std::uint32_t r = 0; r < rows; ++r)
          store_row<T>(p, buf.data() + r * row_bytes, 0, Index(p.width), plane, img, Index(y0 + r));
      }
  }
  return img;
}

// CIE XYZ to linear RGB (sRGB primaries, D65), the matrix of cv::cvtColor's COLOR_XYZ2RGB.
void xyz_to_rgb(Image<f32>& img) {
  for (Index y = 0; y < img.height(); ++y) {
    f32* p = img.row(y);
    for (Index x = 0; x < img.width(); ++x, p += img.channels()) {
      const float X = p[0], Y = p[1], Z = p[2];
      p[0] = 3.240479f * X - 1.53715f * Y - 0.498535f * Z;
      p[1] = -0.969256f * X + 1.875991f * Y + 0.041556f * Z;
      p[2] = 0.055648f * X - 0.204043f * Y + 1.057311f * Z;
    }
  }
}

AnyImage decode_page(TIFF* tif, const Page& p, MemoryFile& f, std::span<const std::byte> data,
                     ImageBudget& budget) {
  const Source& src = budget.source();
  budget.take(Index(p.width), Index(p.height), p.channels, depth_bytes(p.depth));
  check_data_present(tif, p, data, src);
  AnyImage img;
  switch (p.depth) {
    case Depth::U8:
      img = read_pixels<u8>(tif, p, f, src);
      break;
    case Depth::U16:
      img = read_pixels<u16>(tif, p, f, src);
      break;
    case Depth::S16:
      img = read_pixels<s16>(tif, p, f, src);
      break;
    case Depth::F32:
      img = read_pixels<f32>(tif, p, f, src);
      break;
    case Depth::S32:  // not a file depth (vc/core/pixel.hpp): the page parser never picks it
      break;
  }
  if (p.xyz) xyz_to_rgb(img.get<f32>());
  if (src.orient && p.orientation != ORIENTATION_TOPLEFT)
    img = orient_upright(std::move(img), p.orientation);
  return img;
}

// ---- Writing -----------------------------------------------------------------------

std::uint16_t tiff_compression(Compression c, const Target& dst) {
  switch (c) {
    case Compression::Default:
    case Compression::Lzw:
      return COMPRESSION_LZW;
    case Compression::None:
      return COMPRESSION_NONE;
    case Compression::Deflate:
    case Compression::Zip:
      return COMPRESSION_ADOBE_DEFLATE;
    case Compression::PackBits:
      return COMPRESSION_PACKBITS;
    case Compression::Jpeg:
      return COMPRESSION_JPEG;
    default:
      fail(ErrorCode::InvalidArgument, dst,
           "TIFF compression must be none, lzw, deflate, packbits or jpeg, not " +
               std::string(to_string(c)));
  }
}

// Packs rows of one page into the file layout (contiguous samples, 1/2/4/8-bit palette
// indices, 8/16/32-bit samples in host order: libtiff writes native byte order).
struct Rows {
  std::vector<std::uint8_t> bytes;
  std::uint64_t row_bytes = 0;
};

void write_page(TIFF* tif, const AnyImage& image, const WriteOptions& o, std::uint16_t page,
                std::uint16_t pages, MemoryFile& f, const Target& dst) {
  const int ch = image.channels();
  const std::uint16_t compression = tiff_compression(o.compression, dst);
  std::optional<Palette> palette;
  int bps = int(depth_bytes(image.depth())) * 8;
  if (o.indexed) {
    if (image.depth() != Depth::U8)
      fail(ErrorCode::Unsupported, dst, "a TIFF palette image is written from u8 pixels");
    palette = exact_palette(image.get<u8>());
    if (!palette) too_many_colours(dst, "TIFF", 256);
    for (const auto& c : palette->colours)
      if (c[3] != 255)
        fail(ErrorCode::Unsupported, dst, "a TIFF palette has no alpha; write RGBA instead");
    bps = index_bits(palette->colours.size());
  }
  if (compression == COMPRESSION_JPEG &&
      (image.depth() != Depth::U8 || palette || (ch != 1 && ch != 3)))
    fail(ErrorCode::Unsupported, dst, "TIFF JPEG compression holds u8 grey or RGB only");
  if (image.width() > 0xffffffffLL || image.height() > 0xffffffffLL)
    fail(ErrorCode::Unsupported, dst, "TIFF width and height must be below 2^32");

  const std::uint32_t w = std::uint32_t(image.width()), h = std::uint32_t(image.height());
  const int spp = palette ? 1 : ch;
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, w);
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, h);
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, std::uint16_t(spp));
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, std::uint16_t(bps));
  TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT,
               std::uint16_t(image.depth() == Depth::F32   ? SAMPLEFORMAT_IEEEFP
                             : image.depth() == Depth::S16 ? SAMPLEFORMAT_INT
                                                           : SAMPLEFORMAT_UINT));
  TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(tif, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT);
  TIFFSetField(tif, TIFFTAG_COMPRESSION, compression);
  if (palette) {
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_PALETTE);
    std::vector<std::uint16_t> map(3u << bps, 0);
    const std::size_t n = std::size_t(1) << bps;
    for (std::size_t i = 0; i < palette->colours.size(); ++i)
      for (int c = 0; c < 3; ++c)
        map[std::size_t(c) * n + i] = std::uint16_t(palette->colours[i][std::size_t(c)] * 257);
    TIFFSetField(tif, TIFFTAG_COLORMAP, map.data(), map.data() + n, map.data() + 2 * n);
  } else if (compression == COMPRESSION_JPEG && ch == 3) {
    // YCbCr is what JPEG compresses well; libjpeg converts from RGB (and back on read).
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_YCBCR);
  } else {
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, ch >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
  }
  if (!palette && (ch == 2 || ch == 4)) {
    const std::uint16_t extra = EXTRASAMPLE_UNASSALPHA;
    TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, std::uint16_t(1), &extra);
  }
  if (compression == COMPRESSION_JPEG) {
    TIFFSetField(tif, TIFFTAG_JPEGQUALITY, o.quality);
    if (ch == 3) TIFFSetField(tif, TIFFTAG_JPEGCOLORMODE, JPEGCOLORMODE_RGB);
  }
  if (compression == COMPRESSION_ADOBE_DEFLATE && o.zip_level >= 0)
    TIFFSetField(tif, TIFFTAG_ZIPQUALITY, std::clamp(o.zip_level, 1, 9));
  if ((compression == COMPRESSION_LZW || compression == COMPRESSION_ADOBE_DEFLATE) && !palette)
    TIFFSetField(tif, TIFFTAG_PREDICTOR,
                 image.depth() == Depth::F32 ? PREDICTOR_FLOATINGPOINT : PREDICTOR_HORIZONTAL);
  if (pages > 1) {
    TIFFSetField(tif, TIFFTAG_SUBFILETYPE, FILETYPE_PAGE);
    TIFFSetField(tif, TIFFTAG_PAGENUMBER, page, pages);
  }
  TIFFSetField(tif, TIFFTAG_SOFTWARE, "viscomp");

  // The file's rows: samples as in the image without padding, or packed palette indices.
  const std::uint64_t row_bytes =
      (std::uint64_t(w) * std::uint64_t(spp) * std::uint64_t(bps) + 7) / 8;
  auto fill_row = [&](std::uint8_t* out, Index y) {
    if (palette) {
      pack_indices(palette->indices.data() + std::size_t(y) * w, Index(w), bps, out);
      return;
    }
    image.visit([&](const auto& img) { std::memcpy(out, img.row(y), std::size_t(row_bytes)); });
  };
  auto check = [&](bool ok, std::string_view what) {
    if (!ok)
      fail(ErrorCode::Io, dst, libtiff_reason(f, std::string("encoder: ") + std::string(what)));
  };

  if (o.tiff_tile > 0) {
    if (o.tiff_tile % 16 != 0)
      fail(ErrorCode::InvalidArgument, dst, "TIFF tile size must be a multiple of 16");
    const std::uint32_t t = std::uint32_t(o.tiff_tile);
    TIFFSetField(tif, TIFFTAG_TILEWIDTH, t);
    TIFFSetField(tif, TIFFTAG_TILELENGTH, t);
    const std::uint64_t tile_row =
        (std::uint64_t(t) * std::uint64_t(spp) * std::uint64_t(bps) + 7) / 8;
    std::vector<std::uint8_t> row(static_cast<std::size_t>(row_bytes));
    std::vector<std::uint8_t> tile(static_cast<std::size_t>(tile_row * t));
    for (std::uint32_t ty = 0; ty < h; ty += t)
      for (std::uint32_t tx = 0; tx < w; tx += t) {
        std::fill(tile.begin(), tile.end(), std::uint8_t(0));
        const std::uint32_t rows = std::min(t, h - ty);
        // Edge tiles: the part inside the image, zeros beyond (bytes of whole pixels, or
        // bits of palette indices).
        const std::uint64_t first_bit = std::uint64_t(tx) * spp * bps;
        const std::uint64_t bits = std::uint64_t(std::min(t, w - tx)) * spp * bps;
        for (std::uint32_t r = 0; r < rows; ++r) {
          fill_row(row.data(), Index(ty + r));
          std::uint8_t* out = tile.data() + r * tile_row;
          if (first_bit % 8 == 0) {
            std::memcpy(out, row.data() + first_bit / 8, std::size_t((bits + 7) / 8));
            if (bits % 8) out[bits / 8] &= std::uint8_t(0xff00 >> (bits % 8));
          }
        }
        check(TIFFWriteEncodedTile(tif, TIFFComputeTile(tif, tx, ty, 0, 0), tile.data(),
                                   tmsize_t(tile.size())) >= 0,
              "tile");
      }
  } else {
    const std::uint32_t rps = TIFFDefaultStripSize(tif, 0);
    TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, rps);
    std::vector<std::uint8_t> strip(static_cast<std::size_t>(row_bytes * rps));
    for (std::uint32_t y0 = 0, s = 0; y0 < h; y0 += rps, ++s) {
      const std::uint32_t rows = std::min(rps, h - y0);
      for (std::uint32_t r = 0; r < rows; ++r)
        fill_row(strip.data() + r * row_bytes, Index(y0 + r));
      check(TIFFWriteEncodedStrip(tif, s, strip.data(), tmsize_t(row_bytes * rows)) >= 0, "strip");
    }
  }
  check(TIFFWriteDirectory(tif) == 1, "directory");
}

// The current directory must lie whole in the file, its pointer to the next one included
// (libtiff takes a cut pointer for "no next directory"), and must not be one already read
// (a loop of directories). Returns the offset of the next directory (0: the last).
std::uint64_t check_directory(TIFF* tif, std::span<const std::byte> data,
                              std::vector<std::uint64_t>& seen, const Source& src) {
  const std::uint64_t at = TIFFCurrentDirOffset(tif);
  if (std::find(seen.begin(), seen.end(), at) != seen.end())
    bad_format(src, "TIFF directories form a loop");
  seen.push_back(at);
  const bool big = TIFFIsBigTIFF(tif), be = TIFFIsBigEndian(tif);
  auto read = [&](std::uint64_t pos, int bytes) -> std::uint64_t {
    if (pos > data.size() || std::uint64_t(bytes) > data.size() - pos)
      bad_format(src, "truncated TIFF directory");
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) {
      const std::uint64_t b = std::uint64_t(data[std::size_t(pos) + std::size_t(i)]);
      v |= be ? b << (8 * (bytes - 1 - i)) : b << (8 * i);
    }
    return v;
  };
  const std::uint64_t count = read(at, big ? 8 : 2);
  const std::uint64_t next_at = at + (big ? 8 : 2) + count * (big ? 20 : 12);
  return read(next_at, big ? 8 : 4);
}

}  // namespace

bool is_tiff(std::span<const std::byte> head) {
  if (head.size() < 4) return false;
  const auto b = [&](std::size_t i) { return unsigned(head[i]); };
  // II*\0 and MM\0* (classic), II+\0 and MM\0+ (BigTIFF).
  return (b(0) == 'I' && b(1) == 'I' && (b(2) == 42 || b(2) == 43) && b(3) == 0) ||
         (b(0) == 'M' && b(1) == 'M' && b(2) == 0 && (b(3) == 42 || b(3) == 43));
}

ImageInfo tiff_info(std::span<const std::byte> data, const Source& src) {
  MemoryFile f{data, nullptr, 0, {}};
  TiffPtr tif = open_tiff(f, "r", src.limit_bytes);
  if (!tif) bad_format(src, libtiff_reason(f, "header not read"));
  const Page p = read_page(tif.get(), f, src);
  ImageInfo info =
      make_info(ImageFormat::Tiff, Index(p.width), Index(p.height), p.channels, int(p.bps));
  info.orientation = p.orientation;
  // The chain of directories is walked with the checks decode_tiff makes (each directory whole
  // in the file, no loop, a corrupt one an error), so that info and reading agree on a file.
  int pages = 1;
  std::vector<std::uint64_t> seen;
  for (std::uint64_t next = check_directory(tif.get(), data, seen, src); next != 0 && pages < 65535;
       next = check_directory(tif.get(), data, seen, src)) {
    f.error.clear();
    if (!TIFFReadDirectory(tif.get())) bad_format(src, libtiff_reason(f, "directory not read"));
    ++pages;
  }
  info.images = pages;
  return info;
}

std::vector<AnyImage> decode_tiff(std::span<const std::byte> data, const Source& src, bool all) {
  MemoryFile f{data, nullptr, 0, {}};
  TiffPtr tif = open_tiff(f, "r", src.limit_bytes);
  if (!tif) bad_format(src, libtiff_reason(f, "header not read"));
  ImageBudget budget(src);
  std::vector<AnyImage> out;
  std::vector<std::uint64_t> seen;
  for (;;) {
    const std::uint64_t next = check_directory(tif.get(), data, seen, src);
    const Page p = read_page(tif.get(), f, src);
    out.push_back(decode_page(tif.get(), p, f, data, budget));
    if (!all || next == 0) break;
    f.error.clear();
    // A chain of directories that ends in a corrupt one is an error, not a silent stop.
    if (!TIFFReadDirectory(tif.get())) bad_format(src, libtiff_reason(f, "directory not read"));
  }
  return out;
}

std::vector<std::byte> encode_tiff(std::span<const AnyImage> pages, const WriteOptions& options,
                                   const Target& dst) {
  if (pages.empty()) fail(ErrorCode::InvalidArgument, dst, "no images to write");
  if (pages.size() > 65535) fail(ErrorCode::Unsupported, dst, "TIFF holds at most 65535 pages");
  for (const AnyImage& p : pages) {
    if (p.empty()) fail(ErrorCode::InvalidArgument, dst, "the image is empty");
  }
  std::vector<std::byte> out;
  MemoryFile f;
  f.out = &out;
  {
    TiffPtr tif = open_tiff(f, "w", std::size_t(-1));
    if (!tif) fail(ErrorCode::Io, dst, libtiff_reason(f, "encoder not created"));
    for (std::size_t i = 0; i < pages.size(); ++i)
      write_page(tif.get(), pages[i], options, std::uint16_t(i), std::uint16_t(pages.size()), f,
                 dst);
  }  // TIFFClose flushes
  if (!f.error.empty()) fail(ErrorCode::Io, dst, libtiff_reason(f, "encoder"));
  return out;
}

}  // namespace vc::io::detail
