// WebP (Google's RIFF container of VP8 lossy and VP8L lossless bitstreams, with an ALPH
// chunk for lossy alpha and ANIM/ANMF for animation) through libwebp 1.2.
//
// Read: RGB, or RGBA when the file has alpha; u8. Animations through libwebpdemux's
// WebPAnimDecoder, which composes each frame on the canvas (blending and disposal) as a
// viewer shows it; frame delays come from the frame timestamps.
// Write: u8 with 1–4 channels (grey is written as RGB, grey+alpha as RGBA: WebP has no grey
// mode, so they read back with 3 or 4 channels). Lossy at `quality` with libwebp's default
// preset — the same settings as cv::imwrite's — or lossless with `exact` on, so that the
// colour under fully transparent pixels survives and the round trip is exact. Several
// images make an animation (libwebpmux's WebPAnimEncoder).

#include "webp_codec.hpp"

#include <webp/decode.h>
#include <webp/demux.h>
#include <webp/encode.h>
#include <webp/mux.h>

#include <cstring>
#include <memory>
#include <string>

namespace vc::io::detail {
namespace {

constexpr int kMaxDimension = 16383;  // WEBP_MAX_DIMENSION

WebPBitstreamFeatures features(std::span<const std::byte> data, const Source& src) {
  WebPBitstreamFeatures f{};
  const VP8StatusCode st =
      WebPGetFeatures(reinterpret_cast<const uint8_t*>(data.data()), data.size(), &f);
  if (st == VP8_STATUS_NOT_ENOUGH_DATA) bad_format(src, "truncated WebP header");
  if (st != VP8_STATUS_OK) bad_format(src, "WebP header is corrupt");
  if (f.width <= 0 || f.height <= 0) bad_format(src, "WebP image is empty");
  return f;
}

struct AnimDecoderFree {
  void operator()(WebPAnimDecoder* d) const { WebPAnimDecoderDelete(d); }
};

std::vector<AnyImage> decode_animation(std::span<const std::byte> data, const Source& src, bool all,
                                       const WebPBitstreamFeatures& f, std::vector<int>* delays,
                                       int* loop_count, int* count) {
  ImageBudget budget(src);
  budget.take(f.width, f.height, 4, 2);  // the decoder's canvas and its previous frame
  WebPAnimDecoderOptions opts;
  if (!WebPAnimDecoderOptionsInit(&opts)) fail(ErrorCode::Unsupported, src, "libwebp version");
  opts.color_mode = MODE_RGBA;
  opts.use_threads = 0;
  const WebPData wd{reinterpret_cast<const uint8_t*>(data.data()), data.size()};
  std::unique_ptr<WebPAnimDecoder, AnimDecoderFree> dec(WebPAnimDecoderNew(&wd, &opts));
  if (!dec) bad_format(src, "WebP animation is corrupt or truncated");
  WebPAnimInfo info{};
  if (!WebPAnimDecoderGetInfo(dec.get(), &info)) bad_format(src, "WebP animation is corrupt");
  if (loop_count) *loop_count = int(info.loop_count);
  if (count) *count = int(info.frame_count);
  const int ch = f.has_alpha ? 4 : 3;
  std::vector<AnyImage> out;
  int previous_ms = 0;
  while (WebPAnimDecoderHasMoreFrames(dec.get())) {
    uint8_t* buf = nullptr;
    int timestamp = 0;
    if (!WebPAnimDecoderGetNext(dec.get(), &buf, &timestamp))
      bad_format(src, "WebP animation frame " + std::to_string(out.size()) + " not decoded");
    if (delays) delays->push_back(timestamp - previous_ms);
    previous_ms = timestamp;
    if (!all && !out.empty()) {
      if (!delays) break;
      continue;
    }
    if (all || out.empty()) {
      budget.take(Index(info.canvas_width), Index(info.canvas_height), ch, 1);
      Image<u8> img(Index(info.canvas_width), Index(info.canvas_height), ch);
      for (Index y = 0; y < img.height(); ++y) {
        const uint8_t* s = buf + std::size_t(y) * info.canvas_width * 4;
        u8* o = img.row(y);
        for (Index x = 0; x < img.width(); ++x)
          for (int c = 0; c < ch; ++c) o[x * ch + c] = s[4 * x + c];
      }
      out.emplace_back(std::move(img));
    }
  }
  if (out.empty()) bad_format(src, "WebP animation has no frames");
  return out;
}

struct Picture {
  WebPPicture pic{};
  WebPMemoryWriter writer{};
  Picture() {
    WebPPictureInit(&pic);
    WebPMemoryWriterInit(&writer);
  }
  ~Picture() {
    WebPPictureFree(&pic);
    WebPMemoryWriterClear(&writer);
  }
};

std::string encode_error(const WebPPicture& pic) {
  switch (pic.error_code) {
    case VP8_ENC_ERROR_OUT_OF_MEMORY:
    case VP8_ENC_ERROR_BITSTREAM_OUT_OF_MEMORY:
      return "out of memory";
    case VP8_ENC_ERROR_BAD_DIMENSION:
      return "bad dimension";
    case VP8_ENC_ERROR_FILE_TOO_BIG:
      return "file too big (4 GiB)";
    default:
      return "error " + std::to_string(int(pic.error_code));
  }
}

// The image as RGB or RGBA rows for libwebp (grey expanded), and whether it has alpha.
bool import(const Image<u8>& img, WebPPicture& pic, const Target& dst) {
  const int ch = img.channels();
  pic.width = int(img.width());
  pic.height = int(img.height());
  const bool alpha = ch == 2 || ch == 4;
  int ok;
  if (ch == 3 || ch == 4) {
    ok = alpha ? WebPPictureImportRGBA(&pic, img.data(), int(img.stride_bytes()))
               : WebPPictureImportRGB(&pic, img.data(), int(img.stride_bytes()));
  } else {
    const int out_ch = alpha ? 4 : 3;
    std::vector<u8> rows(std::size_t(img.width()) * std::size_t(img.height()) *
                         std::size_t(out_ch));
    for (Index y = 0; y < img.height(); ++y)
      for (Index x = 0; x < img.width(); ++x) {
        u8* o = rows.data() +
                (std::size_t(y) * std::size_t(img.width()) + std::size_t(x)) * std::size_t(out_ch);
        o[0] = o[1] = o[2] = img.at(x, y, 0);
        if (alpha) o[3] = img.at(x, y, 1);
      }
    const int stride = int(img.width()) * out_ch;
    ok = alpha ? WebPPictureImportRGBA(&pic, rows.data(), stride)
               : WebPPictureImportRGB(&pic, rows.data(), stride);
  }
  if (!ok) fail(ErrorCode::LimitExceeded, dst, "WebP encoder: out of memory");
  return alpha;
}

WebPConfig make_config(const WriteOptions& o, const Target& dst) {
  if (o.quality < 1 || o.quality > 100)
    fail(ErrorCode::InvalidArgument, dst, "WebP quality must be in 1..100");
  WebPConfig config;
  if (!WebPConfigPreset(&config, WEBP_PRESET_DEFAULT, float(o.quality)))
    fail(ErrorCode::Unsupported, dst, "libwebp version");
  if (o.lossless) {
    config.lossless = 1;
    config.exact = 1;
  }
  return config;
}

struct AnimEncoderFree {
  void operator()(WebPAnimEncoder* e) const { WebPAnimEncoderDelete(e); }
};

std::vector<std::byte> encode_animation(std::span<const AnyImage> frames, const WriteOptions& o,
                                        const Target& dst) {
  const int w = int(frames[0].width()), h = int(frames[0].height());
  WebPAnimEncoderOptions opts;
  if (!WebPAnimEncoderOptionsInit(&opts)) fail(ErrorCode::Unsupported, dst, "libwebp version");
  opts.anim_params.loop_count = o.loop_count;
  opts.allow_mixed = 0;
  std::unique_ptr<WebPAnimEncoder, AnimEncoderFree> enc(WebPAnimEncoderNew(w, h, &opts));
  if (!enc) fail(ErrorCode::LimitExceeded, dst, "WebP encoder: out of memory");
  WebPConfig config = make_config(o, dst);
  int t = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    Picture p;
    p.pic.use_argb = 1;
    import(frames[i].get<u8>(), p.pic, dst);
    if (!WebPAnimEncoderAdd(enc.get(), &p.pic, t, &config))
      fail(ErrorCode::Io, dst, std::string("WebP encoder: ") + WebPAnimEncoderGetError(enc.get()));
    int delay = 100;
    if (!o.frame_delays_ms.empty()) {
      if (o.frame_delays_ms.size() != 1 && o.frame_delays_ms.size() != frames.size())
        fail(ErrorCode::InvalidArgument, dst,
             "give one frame delay for all frames or one per frame");
      delay = o.frame_delays_ms[o.frame_delays_ms.size() == 1 ? 0 : i];
      if (delay < 0) fail(ErrorCode::InvalidArgument, dst, "frame delay must be >= 0 ms");
    }
    t += delay;
  }
  WebPAnimEncoderAdd(enc.get(), nullptr, t, nullptr);
  WebPData out;
  WebPDataInit(&out);
  if (!WebPAnimEncoderAssemble(enc.get(), &out))
    fail(ErrorCode::Io, dst, std::string("WebP encoder: ") + WebPAnimEncoderGetError(enc.get()));
  const auto* b = reinterpret_cast<const std::byte*>(out.bytes);
  std::vector<std::byte> bytes(b, b + out.size);
  WebPDataClear(&out);
  return bytes;
}

}  // namespace

bool is_webp(std::span<const std::byte> head) {
  return head.size() >= 12 && std::memcmp(head.data(), "RIFF", 4) == 0 &&
         std::memcmp(head.data() + 8, "WEBP", 4) == 0;
}

ImageInfo webp_info(std::span<const std::byte> data, const Source& src) {
  const WebPBitstreamFeatures f = features(data, src);
  ImageInfo info = make_info(ImageFormat::Webp, f.width, f.height, f.has_alpha ? 4 : 3, 8);
  if (f.has_animation) {
    int count = 0;
    decode_animation(data, src, false, f, &info.delays_ms, &info.loop_count, &count);
    info.images = count;
  }
  return info;
}

std::vector<AnyImage> decode_webp(std::span<const std::byte> data, const Source& src, bool all) {
  const WebPBitstreamFeatures f = features(data, src);
  if (f.has_animation) return decode_animation(data, src, all, f, nullptr, nullptr, nullptr);
  const int ch = f.has_alpha ? 4 : 3;
  check_image_size(src, f.width, f.height, ch, 1);
  Image<u8> img(f.width, f.height, ch);
  const auto* in = reinterpret_cast<const uint8_t*>(data.data());
  const std::size_t size = std::size_t(img.stride_bytes()) * std::size_t(img.height());
  const uint8_t* ok =
      ch == 4 ? WebPDecodeRGBAInto(in, data.size(), img.data(), size, int(img.stride_bytes()))
              : WebPDecodeRGBInto(in, data.size(), img.data(), size, int(img.stride_bytes()));
  if (!ok) bad_format(src, "WebP image data is corrupt or truncated");
  std::vector<AnyImage> out;
  out.emplace_back(std::move(img));
  return out;
}

std::vector<std::byte> encode_webp(std::span<const AnyImage> images, const WriteOptions& o,
                                   const Target& dst) {
  if (images.empty()) fail(ErrorCode::InvalidArgument, dst, "no images to write");
  for (const AnyImage& img : images) {
    check_encodable(img, dst, "WebP", false);
    if (img.width() > kMaxDimension || img.height() > kMaxDimension)
      fail(ErrorCode::Unsupported, dst,
           "WebP width and height must be at most " + std::to_string(kMaxDimension));
    if (img.width() != images[0].width() || img.height() != images[0].height())
      fail(ErrorCode::InvalidArgument, dst, "the frames of a WebP animation must have one size");
  }
  if (o.loop_count < 0 || o.loop_count > 65535)
    fail(ErrorCode::InvalidArgument, dst, "WebP loop count must be in 0..65535");
  if (images.size() > 1) return encode_animation(images, o, dst);

  WebPConfig config = make_config(o, dst);
  Picture p;
  p.pic.use_argb = config.lossless;
  import(images[0].get<u8>(), p.pic, dst);
  p.pic.writer = WebPMemoryWrite;
  p.pic.custom_ptr = &p.writer;
  if (!WebPEncode(&config, &p.pic))
    fail(ErrorCode::Io, dst, "WebP encoder: " + encode_error(p.pic));
  const auto* b = reinterpret_cast<const std::byte*>(p.writer.mem);
  return std::vector<std::byte>(b, b + p.writer.size);
}

}  // namespace vc::io::detail
