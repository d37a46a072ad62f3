// viscomp convert IN OUT: change file format (any of PNG, JPEG, PNM, BMP, TIFF, GIF, WebP, EXR,
// ICO/CUR to any), bit depth or to grey. Files of
// several images (TIFF pages, GIF/WebP frames, ICO entries) stay several when the output
// format holds several.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>
#include <type_traits>

#include "command.hpp"
#include "vc/core/convert.hpp"
#include "vc/core/error.hpp"
#include "vc/imgproc/colour.hpp"
#include "vc/imgproc/resize.hpp"

namespace vc::cli::cmd_convert {
namespace {

struct ConvertOptions {
  std::string in, out;
  int quality = 95;
  int depth = 0;  // 0: keep
  bool grey = false;
  std::string format;
  std::string compression;
  bool lossless = false;
  bool ascii = false;
  int tile = 0;
  bool float32 = false;
  std::vector<int> delays;
  int loop = 0;
  std::vector<int> sizes;
  std::vector<int> hotspot;
  bool ignore_orientation = false;
  int page = 0;  // 1-based; 0: all the output can hold
  CommonOptions common;
};

// Grey: vc::imgproc::rgb_to_grey (BT.601 weights, cvtColor's fixed point) for RGB(A); a grey
// image stays as it is and grey + alpha loses the alpha.
AnyImage to_grey(const AnyImage& image) {
  return image.visit([](const auto& img) -> AnyImage {
    using T = typename std::decay_t<decltype(img)>::value_type;
    if (img.channels() >= 3) {
      if constexpr (std::is_same_v<T, s16>) {
        throw Error(ErrorCode::Unsupported, "convert", "--grey", "s16 images have no grey");
      } else {
        return imgproc::rgb_to_grey<T>(img.cview());
      }
    }
    Image<T> out(img.width(), img.height(), 1);
    for (Index y = 0; y < img.height(); ++y)
      for (Index x = 0; x < img.width(); ++x) out.at(x, y) = img.at(x, y, 0);
    return out;
  });
}

// 16 -> 8 bits maps 65535 to 255 (divide by 257, rounded); 8 -> 16 multiplies by 257. Floats
// are 0..1 for the full scale: to integers clipped and rounded, from integers divided by the
// full scale.
AnyImage to_depth(AnyImage image, int bits) {
  const double scale_from = image.visit(
      [](const auto& i) { return full_scale<typename std::decay_t<decltype(i)>::value_type>(); });
  if (image.holds<s16>())
    throw Error(ErrorCode::Unsupported, "convert", "--depth", "s16 images keep their depth");
  if (bits == 8 && !image.holds<u8>())
    return image.visit([&](const auto& i) -> AnyImage {
      using T = typename std::decay_t<decltype(i)>::value_type;
      return convert_to<u8, T>(i.cview(), float(255.0 / scale_from));
    });
  if (bits == 16 && !image.holds<u16>())
    return image.visit([&](const auto& i) -> AnyImage {
      using T = typename std::decay_t<decltype(i)>::value_type;
      return convert_to<u16, T>(i.cview(), float(65535.0 / scale_from));
    });
  if (bits == 32 && !image.holds<f32>())
    return image.visit([&](const auto& i) -> AnyImage {
      using T = typename std::decay_t<decltype(i)>::value_type;
      return convert_to<f32, T>(i.cview(), float(1.0 / scale_from));
    });
  return image;
}

// --compression: a zlib level 0..9, a method name, or METHOD:LEVEL.
void parse_compression(const std::string& s, io::WriteOptions& w) {
  if (s.empty()) return;
  const auto colon = s.find(':');
  const std::string method = colon == std::string::npos ? s : s.substr(0, colon);
  const std::string level = colon == std::string::npos ? std::string() : s.substr(colon + 1);
  auto set_level = [&](const std::string& l) {
    if (l.size() != 1 || l[0] < '0' || l[0] > '9')
      throw UsageError("--compression level must be 0..9, not '" + l + "'");
    w.png_compression = l[0] - '0';  // PNG
    w.zip_level = l[0] - '0';        // TIFF Deflate, EXR ZIP
  };
  if (colon == std::string::npos && method.size() == 1 && method[0] >= '0' && method[0] <= '9') {
    set_level(method);
    return;
  }
  const auto c = io::parse_compression(method);
  if (!c)
    throw UsageError("unknown --compression '" + method +
                     "' (none, lzw, deflate, packbits, jpeg, rle, zips, zip, piz, pxr24, b44, "
                     "or a level 0..9)");
  w.compression = *c;
  if (!level.empty()) set_level(level);
}

// ICO entries of the given sizes, each resized from the largest image (area averaging when
// shrinking, cubic when enlarging).
std::vector<AnyImage> icon_sizes(const std::vector<AnyImage>& images,
                                 const std::vector<int>& sizes) {
  const AnyImage* big = &images[0];
  for (const AnyImage& i : images)
    if (i.width() * i.height() > big->width() * big->height()) big = &i;
  std::vector<AnyImage> out;
  for (int s : sizes) {
    if (s < 1 || s > 256) throw UsageError("--sizes must be in 1..256");
    out.push_back(big->visit([&](const auto& img) -> AnyImage {
      using T = typename std::decay_t<decltype(img)>::value_type;
      if constexpr (std::is_same_v<T, s16>) {
        throw Error(ErrorCode::Unsupported, "convert", "--sizes", "s16 images have no icon");
      } else {
        const bool shrink = s <= img.width() && s <= img.height();
        return imgproc::resize<T>(
            img.cview(), {s, s},
            shrink ? imgproc::Interpolation::Area : imgproc::Interpolation::Cubic);
      }
    }));
  }
  return out;
}

const bool registered = register_command(
    {"convert", Chapter::Files,
     "Convert an image between formats (PNG, JPEG, PNM, BMP, TIFF, GIF, WebP, EXR, ICO), bit "
     "depths and to grey",
     "viscomp convert photo.jpg photo.tif --compression deflate:9\n"
     "  viscomp convert scan.tif scan.webp --lossless; viscomp convert a.png a.ico --sizes "
     "16,32,256",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<ConvertOptions>();
       app.add_option("IN", o->in, "Input image ('-' for stdin)")->required();
       app.add_option("OUT", o->out, "Output image ('-' for stdout, PNG unless --format)")
           ->required();
       app.add_option("--quality", o->quality, "JPEG, lossy WebP and TIFF-JPEG quality")
           ->check(CLI::Range(1, 100));
       app.add_option("--compression", o->compression,
                      "zlib level 0..9 (PNG; TIFF deflate and EXR zip: their libraries' "
                      "defaults otherwise), or the method: TIFF none, "
                      "lzw (default), deflate, packbits, jpeg; EXR none, rle, zips, zip "
                      "(default), piz, pxr24, b44; or METHOD:LEVEL");
       app.add_flag("--lossless", o->lossless, "WebP: lossless (exact pixels)");
       app.add_option("--depth", o->depth,
                      "Bits per channel of the output: 8, 16 or 32 (float, 0..1 = full scale)")
           ->check(CLI::IsMember({8, 16, 32}));
       app.add_flag("--grey,--gray", o->grey,
                    "Convert to one grey channel: Y = 0.299 R + 0.587 G + 0.114 B (BT.601)");
       app.add_option("--format", o->format,
                      "Output format: png, jpg, pnm (pbm/pgm/ppm), bmp, tif, gif, webp, exr, "
                      "ico, cur (default: from OUT)");
       app.add_flag("--ascii", o->ascii, "PNM: ASCII (P1/P2/P3) instead of binary");
       app.add_option("--tile", o->tile, "TIFF: tiles of N x N pixels (a multiple of 16)");
       app.add_flag("--float32", o->float32, "EXR: 32-bit float samples (default: half)");
       app.add_option("--delay", o->delays, "GIF/WebP animation: frame delay(s) in ms")
           ->delimiter(',');
       app.add_option("--loop", o->loop, "GIF/WebP animation: loops (0: for ever)")
           ->check(CLI::Range(0, 65535));
       app.add_option("--sizes", o->sizes, "ICO/CUR: entry sizes, e.g. 16,32,48,256")
           ->delimiter(',');
       app.add_option("--hotspot", o->hotspot, "CUR: hot spot X,Y")->delimiter(',')->expected(2);
       app.add_flag("--ignore-orientation", o->ignore_orientation,
                    "Keep the stored pixels; do not turn them by the EXIF orientation");
       app.add_option("--page", o->page,
                      "Convert only image N (1-based) of a file of several (default: all the "
                      "output format holds)")
           ->check(CLI::PositiveNumber);
       add_common_options(app, o->common);
       return [o] {
         apply_common_options(o->common);
         io::WriteOptions w;
         w.quality = o->quality;
         w.lossless = o->lossless;
         w.pnm_ascii = o->ascii;
         w.tiff_tile = o->tile;
         w.exr_half = !o->float32;
         w.frame_delays_ms = o->delays;
         w.loop_count = o->loop;
         if (o->hotspot.size() == 2) {
           w.cursor = true;
           w.hotspot_x = o->hotspot[0];
           w.hotspot_y = o->hotspot[1];
         }
         parse_compression(o->compression, w);
         std::optional<io::ImageFormat> format;
         if (!o->format.empty()) {
           format = io::parse_image_format(o->format);
           if (!format) throw UsageError("unknown --format '" + o->format + "'");
           if (o->format == "cur") w.cursor = true;
           if (o->format == "pbm") w.pnm_bitmap = true;
           w.format = format;
         } else if (o->out != "-") {
           format = io::format_from_extension(o->out);
           if (!format)
             throw UsageError("cannot tell the format of '" + o->out +
                              "' from its extension; use --format");
         } else {
           format = io::ImageFormat::Png;  // stdout: PNG unless told
           w.format = format;
         }
         if (!o->sizes.empty() && *format != io::ImageFormat::Ico)
           throw UsageError("--sizes is for ICO/CUR output");

         io::ReadOptions r;
         r.apply_orientation = !o->ignore_orientation;
         std::vector<AnyImage> images = io::read_images(o->in, r);
         const std::size_t count = images.size();
         if (o->page > 0) {
           if (std::size_t(o->page) > count)
             throw Error(ErrorCode::InvalidArgument, "convert", "--page",
                         "the file has " + std::to_string(count) + " image(s)");
           AnyImage one = std::move(images[std::size_t(o->page) - 1]);
           images.clear();
           images.push_back(std::move(one));
         } else if (count > 1 && !io::holds_several_images(*format)) {
           images.resize(1);
           std::cerr << "convert: " << o->in << " holds " << count << " images; writing the first "
                     << "(--page N chooses another)\n";
         }
         // Keep the file's own frame timing when none is given.
         if (w.frame_delays_ms.empty() && images.size() > 1) {
           const auto info = io::decode_info(io::read_file(o->in), o->in);
           if (info.delays_ms.size() == images.size() &&
               (info.format == io::ImageFormat::Gif || info.format == io::ImageFormat::Webp)) {
             w.frame_delays_ms = info.delays_ms;
             if (o->loop == 0) w.loop_count = info.loop_count;
           }
         }
         images = run_timed("convert", o->common, [&] {
           std::vector<AnyImage> out;
           for (const AnyImage& img : images) {
             AnyImage r2 = o->grey ? to_grey(img) : img.clone();
             if (o->depth) r2 = to_depth(std::move(r2), o->depth);
             // EXR holds floats: widen integers to 0..1 (narrowing the other way needs --depth).
             if (*format == io::ImageFormat::Exr && !r2.holds<f32>())
               r2 = to_depth(std::move(r2), 32);
             out.push_back(std::move(r2));
           }
           if (!o->sizes.empty()) out = icon_sizes(out, o->sizes);
           return out;
         });
         io::write_images(o->out, images, w);
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_convert
