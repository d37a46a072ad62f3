// OpenEXR (ILM / the Academy Software Foundation's high-dynamic-range format) through
// OpenEXR 3.1: the Core C library (OpenEXRCore) to read, the C++ library to write.
//
// Read: each flat part (scanline or tiled, level 0 of a mip/rip map) as an f32 image of its
// data window — R, G, B (and A) as RGB(A); Y (and A) as grey (grey+alpha); a part of a single
// channel of any name as grey. Half and uint samples are converted to float by OpenEXRCore.
// Parts of other channels (layers such as "diffuse.R" without a plain R, sub-sampled chroma,
// deep data) are Unsupported. OpenEXRCore was written for untrusted input: its context checks
// the header against the file size, and each chunk's rectangle is checked here before it is
// decoded straight into the image rows.
// Write: f32 images of 1–4 channels as Y, YA, RGB or RGBA, half (exr_half) or float samples,
// one scanline part, compressed with ZIP by default (none, RLE, ZIPS, ZIP, PIZ, PXR24, B44).

#include "exr_codec.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfOutputFile.h>
#include <openexr.h>

#include <cstring>
#include <string>

namespace vc::io::detail {
namespace {

struct Stream {
  std::span<const std::byte> data;
  std::string error;
};

int64_t read_fn(exr_const_context_t, void* user, void* buffer, uint64_t size, uint64_t offset,
                exr_stream_error_func_ptr_t) {
  const auto& s = *static_cast<Stream*>(user);
  if (offset >= s.data.size()) return 0;
  const uint64_t n = std::min<uint64_t>(size, s.data.size() - offset);
  std::memcpy(buffer, s.data.data() + offset, std::size_t(n));
  return int64_t(n);
}

int64_t size_fn(exr_const_context_t, void* user) {
  return int64_t(static_cast<Stream*>(user)->data.size());
}

void on_error(exr_const_context_t ctxt, exr_result_t code, const char* msg) {
  void* user = nullptr;
  if (exr_get_user_data(ctxt, &user) != EXR_ERR_SUCCESS || !user) return;
  auto& s = *static_cast<Stream*>(user);
  if (s.error.empty())
    s.error =
        std::string(exr_get_error_code_as_string(code)) + (msg ? std::string(": ") + msg : "");
}

struct Context {
  exr_context_t ctxt = nullptr;
  ~Context() {
    if (ctxt) exr_finish(&ctxt);
  }
};

std::string reason(const Stream& s, exr_result_t rv, std::string_view what) {
  return "EXR " + std::string(what) + ": " +
         (s.error.empty() ? std::string(exr_get_error_code_as_string(rv)) : s.error);
}

// The part's channels that make the image: indices into the channel list for R, G, B, A
// (or Y, A, or a single channel) in output order.
struct Layout {
  std::vector<std::string> names;  // output channel c is read from names[c]
};

Layout choose_channels(const exr_attr_chlist_t* list, const Source& src) {
  auto has = [&](const char* n) {
    for (int i = 0; i < list->num_channels; ++i)
      if (std::strcmp(list->entries[i].name.str, n) == 0) return true;
    return false;
  };
  Layout l;
  if (has("R") && has("G") && has("B")) {
    l.names = {"R", "G", "B"};
  } else if (has("Y")) {
    l.names = {"Y"};
  } else if (list->num_channels == 1) {
    l.names = {list->entries[0].name.str};
  } else {
    std::string all;
    for (int i = 0; i < list->num_channels; ++i)
      all += (i ? ", " : "") + std::string(list->entries[i].name.str);
    fail(ErrorCode::Unsupported, src,
         "EXR channels " + all + " are not R, G, B (A) or Y (A); read one layer at a time");
  }
  if (has("A") && l.names[0] != "A") l.names.push_back("A");
  for (int i = 0; i < list->num_channels; ++i) {
    const auto& e = list->entries[i];
    for (const auto& n : l.names)
      if (n == e.name.str && (e.x_sampling != 1 || e.y_sampling != 1))
        fail(ErrorCode::Unsupported, src, "EXR channel " + n + " is sub-sampled");
  }
  return l;
}

struct Decoder {
  exr_decode_pipeline_t p = EXR_DECODE_PIPELINE_INITIALIZER;
  exr_const_context_t ctxt = nullptr;
  ~Decoder() {
    if (p.channels) exr_decoding_destroy(ctxt, &p);
  }
};

// Decodes one chunk straight into its rectangle of the image.
void decode_chunk(exr_context_t ctxt, int part, const exr_chunk_info_t& ci, Decoder& d,
                  const Layout& l, Image<f32>& img, const exr_attr_box2i_t& dw, const Stream& s,
                  const Source& src) {
  if (ci.start_x < dw.min.x || ci.start_y < dw.min.y || ci.width <= 0 || ci.height <= 0 ||
      int64_t(ci.start_x) + ci.width > int64_t(dw.max.x) + 1 ||
      int64_t(ci.start_y) + ci.height > int64_t(dw.max.y) + 1)
    bad_format(src, "EXR chunk lies outside the data window");
  exr_result_t rv;
  const bool first = d.p.channels == nullptr;
  rv = first ? exr_decoding_initialize(ctxt, part, &ci, &d.p)
             : exr_decoding_update(ctxt, part, &ci, &d.p);
  if (rv != EXR_ERR_SUCCESS) bad_format(src, reason(s, rv, "chunk"));
  d.ctxt = ctxt;
  const int ch = img.channels();
  for (int c = 0; c < d.p.channel_count; ++c) {
    exr_coding_channel_info_t& out = d.p.channels[c];
    out.decode_to_ptr = nullptr;
    for (int k = 0; k < ch; ++k)
      if (l.names[std::size_t(k)] == out.channel_name) {
        out.decode_to_ptr = reinterpret_cast<uint8_t*>(
            &img.at(Index(ci.start_x - dw.min.x), Index(ci.start_y - dw.min.y), k));
        out.user_pixel_stride = int32_t(sizeof(f32)) * ch;
        out.user_line_stride = int32_t(img.stride_bytes());
        out.user_data_type = EXR_PIXEL_FLOAT;
        out.user_bytes_per_element = sizeof(f32);
      }
  }
  if (first) {
    rv = exr_decoding_choose_default_routines(ctxt, part, &d.p);
    if (rv != EXR_ERR_SUCCESS) bad_format(src, reason(s, rv, "decoder"));
  }
  rv = exr_decoding_run(ctxt, part, &d.p);
  if (rv != EXR_ERR_SUCCESS) bad_format(src, reason(s, rv, "chunk data"));
}

struct PartInfo {
  exr_attr_box2i_t dw{};
  Index width = 0, height = 0;
  Layout layout;
  int bits = 16;
  exr_storage_t storage = EXR_STORAGE_SCANLINE;
};

PartInfo part_info(exr_context_t ctxt, int part, const Stream& s, const Source& src) {
  PartInfo pi;
  exr_result_t rv = exr_get_storage(ctxt, part, &pi.storage);
  if (rv != EXR_ERR_SUCCESS) bad_format(src, reason(s, rv, "part"));
  if (pi.storage != EXR_STORAGE_SCANLINE && pi.storage != EXR_STORAGE_TILED)
    fail(ErrorCode::Unsupported, src, "deep EXR data is not supported");
  rv = exr_get_data_window(ctxt, part, &pi.dw);
  if (rv != EXR_ERR_SUCCESS) bad_format(src, reason(s, rv, "data window"));
  pi.width = Index(int64_t(pi.dw.max.x) - pi.dw.min.x + 1);
  pi.height = Index(int64_t(pi.dw.max.y) - pi.dw.min.y + 1);
  const exr_attr_chlist_t* list = nullptr;
  rv = exr_get_channels(ctxt, part, &list);
  if (rv != EXR_ERR_SUCCESS || !list || list->num_channels <= 0)
    bad_format(src, reason(s, rv, "channel list"));
  pi.layout = choose_channels(list, src);
  for (int i = 0; i < list->num_channels; ++i)
    if (list->entries[i].pixel_type != EXR_PIXEL_HALF) pi.bits = 32;
  return pi;
}

AnyImage decode_part(exr_context_t ctxt, int part, const Stream& s, ImageBudget& budget) {
  const Source& src = budget.source();
  const PartInfo pi = part_info(ctxt, part, s, src);
  const int ch = int(pi.layout.names.size());
  budget.take(pi.width, pi.height, ch, sizeof(f32));
  // Zeros where a chunk is missing a channel the part lists.
  Image<f32> img = Image<f32>::zeros(pi.width, pi.height, ch);
  Decoder d;
  if (pi.storage == EXR_STORAGE_SCANLINE) {
    int32_t lines = 0;
    exr_result_t rv = exr_get_scanlines_per_chunk(ctxt, part, &lines);
    if (rv != EXR_ERR_SUCCESS || lines <= 0) bad_format(src, reason(s, rv, "scanlines per chunk"));
    for (int64_t y = pi.dw.min.y; y <= pi.dw.max.y; y += lines) {
      exr_chunk_info_t ci{};
      rv = exr_read_scanline_chunk_info(ctxt, part, int(y), &ci);
      if (rv != EXR_ERR_SUCCESS) bad_format(src, reason(s, rv, "scanline chunk"));
      decode_chunk(ctxt, part, ci, d, pi.layout, img, pi.dw, s, src);
    }
  } else {
    uint32_t tw = 0, th = 0;
    exr_tile_level_mode_t level_mode;
    exr_tile_round_mode_t round_mode;
    exr_result_t rv = exr_get_tile_descriptor(ctxt, part, &tw, &th, &level_mode, &round_mode);
    if (rv != EXR_ERR_SUCCESS || tw == 0 || th == 0) bad_format(src, reason(s, rv, "tiles"));
    for (int64_t ty = 0; ty * th < pi.height; ++ty)
      for (int64_t tx = 0; tx * tw < pi.width; ++tx) {
        exr_chunk_info_t ci{};
        rv = exr_read_tile_chunk_info(ctxt, part, int(tx), int(ty), 0, 0, &ci);
        if (rv != EXR_ERR_SUCCESS) bad_format(src, reason(s, rv, "tile chunk"));
        decode_chunk(ctxt, part, ci, d, pi.layout, img, pi.dw, s, src);
      }
  }
  return AnyImage(std::move(img));
}

void open(Context& c, Stream& s, const Source& src) {
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.user_data = &s;
  init.read_fn = read_fn;
  init.size_fn = size_fn;
  init.error_handler_fn = on_error;
  const exr_result_t rv = exr_start_read(&c.ctxt, "memory", &init);
  if (rv != EXR_ERR_SUCCESS) {
    c.ctxt = nullptr;
    bad_format(src, reason(s, rv, "header"));
  }
}

// ---- Writing (C++ library) ------------------------------------------------------------

class MemoryOStream : public Imf::OStream {
 public:
  MemoryOStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    const std::size_t end = std::size_t(pos_) + std::size_t(n);
    if (end > bytes.size()) bytes.resize(end);
    std::memcpy(bytes.data() + pos_, c, std::size_t(n));
    pos_ = end;
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = pos; }
  std::vector<std::byte> bytes;

 private:
  uint64_t pos_ = 0;
};

Imf::Compression exr_compression(Compression c, const Target& dst) {
  switch (c) {
    case Compression::Default:
    case Compression::Zip:
    case Compression::Deflate:
      return Imf::ZIP_COMPRESSION;
    case Compression::None:
      return Imf::NO_COMPRESSION;
    case Compression::Rle:
      return Imf::RLE_COMPRESSION;
    case Compression::Zips:
      return Imf::ZIPS_COMPRESSION;
    case Compression::Piz:
      return Imf::PIZ_COMPRESSION;
    case Compression::Pxr24:
      return Imf::PXR24_COMPRESSION;
    case Compression::B44:
      return Imf::B44_COMPRESSION;
    default:
      fail(ErrorCode::InvalidArgument, dst,
           "EXR compression must be none, rle, zips, zip, piz, pxr24 or b44, not " +
               std::string(to_string(c)));
  }
}

}  // namespace

bool is_exr(std::span<const std::byte> head) {
  static constexpr unsigned char magic[4] = {0x76, 0x2f, 0x31, 0x01};
  return head.size() >= 4 && std::memcmp(head.data(), magic, 4) == 0;
}

ImageInfo exr_info(std::span<const std::byte> data, const Source& src) {
  Stream s{data, {}};
  Context c;
  open(c, s, src);
  const PartInfo pi = part_info(c.ctxt, 0, s, src);
  ImageInfo info =
      make_info(ImageFormat::Exr, pi.width, pi.height, int(pi.layout.names.size()), pi.bits);
  int parts = 1;
  exr_get_count(c.ctxt, &parts);
  info.images = parts;
  return info;
}

std::vector<AnyImage> decode_exr(std::span<const std::byte> data, const Source& src, bool all) {
  Stream s{data, {}};
  Context c;
  open(c, s, src);
  int parts = 1;
  if (exr_get_count(c.ctxt, &parts) != EXR_ERR_SUCCESS || parts < 1)
    bad_format(src, "EXR has no parts");
  ImageBudget budget(src);
  std::vector<AnyImage> out;
  for (int p = 0; p < (all ? parts : 1); ++p) out.push_back(decode_part(c.ctxt, p, s, budget));
  return out;
}

std::vector<std::byte> encode_exr(std::span<const AnyImage> images, const WriteOptions& o,
                                  const Target& dst) {
  if (images.size() != 1)
    fail(ErrorCode::Unsupported, dst, "EXR is written with one image (one part)");
  const AnyImage& image = images[0];
  if (image.depth() != Depth::F32)
    fail(ErrorCode::Unsupported, dst,
         "EXR holds floating-point pixels; convert the " + std::string(to_string(image.depth())) +
             " image to f32 first");
  if (image.empty()) fail(ErrorCode::InvalidArgument, dst, "the image is empty");
  if (image.width() > 0x7fffffff || image.height() > 0x7fffffff)
    fail(ErrorCode::Unsupported, dst, "EXR width and height must be below 2^31");
  if (o.png_compression < 0 || o.png_compression > 9)
    fail(ErrorCode::InvalidArgument, dst, "EXR zip level must be in 0..9");
  const Image<f32>& img = image.get<f32>();
  const int ch = img.channels();
  static const char* names[5][4] = {{}, {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  try {
    Imf::Header header(int(img.width()), int(img.height()));
    header.compression() = exr_compression(o.compression, dst);
    header.zipCompressionLevel() = o.png_compression;
    const Imf::PixelType type = o.exr_half ? Imf::HALF : Imf::FLOAT;
    Imf::FrameBuffer fb;
    for (int c = 0; c < ch; ++c) {
      header.channels().insert(names[ch][c], Imf::Channel(type));
      fb.insert(names[ch][c],
                Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<f32*>(&img.at(0, 0, c))),
                           sizeof(f32) * std::size_t(ch), std::size_t(img.stride_bytes())));
    }
    MemoryOStream out;
    {
      Imf::OutputFile file(out, header, 0);  // 0: no worker threads of OpenEXR's own
      file.setFrameBuffer(fb);
      file.writePixels(int(img.height()));
    }
    return std::move(out.bytes);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    fail(ErrorCode::Io, dst, std::string("EXR encoder: ") + e.what());
  }
}

}  // namespace vc::io::detail
