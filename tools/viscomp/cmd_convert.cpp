// viscomp convert IN OUT: change file format, bit depth or colour to grey.
#include <fmt/format.h>

#include <memory>
#include <optional>
#include <type_traits>

#include "command.hpp"
#include "vc/core/convert.hpp"
#include "vc/core/error.hpp"
#include "vc/imgproc/colour.hpp"

namespace vc::cli::cmd_convert {
namespace {

struct ConvertOptions {
  std::string in, out;
  int quality = 95;
  int depth = 0;  // 0: keep
  bool grey = false;
  std::string format;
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

// 16 -> 8 bits maps 65535 to 255 (divide by 257, rounded); 8 -> 16 multiplies by 257.
AnyImage to_depth(AnyImage image, int bits) {
  if (bits == 8 && image.holds<u16>())
    return convert_to<u8, u16>(image.get<u16>().cview(), 1.f / 257.f);
  if (bits == 16 && image.holds<u8>()) return convert_to<u16, u8>(image.get<u8>().cview(), 257.f);
  return image;
}

const bool registered = register_command(
    {"convert", Chapter::Files,
     "Convert an image between formats (PNG, JPEG, PNM, BMP), bit depths and to grey",
     "viscomp convert photo.png photo.jpg --quality 90 --grey", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<ConvertOptions>();
       app.add_option("IN", o->in, "Input image ('-' for stdin)")->required();
       app.add_option("OUT", o->out, "Output image ('-' for stdout, PNG unless --format)")
           ->required();
       app.add_option("--quality", o->quality, "JPEG quality")->check(CLI::Range(1, 100));
       app.add_option("--depth", o->depth, "Bits per channel of the output: 8 or 16")
           ->check(CLI::IsMember({8, 16}));
       app.add_flag("--grey,--gray", o->grey,
                    "Convert to one grey channel: Y = 0.299 R + 0.587 G + 0.114 B (BT.601)");
       app.add_option("--format", o->format,
                      "Output format: png, jpg, pnm (pbm/pgm/ppm), bmp (default: from OUT)");
       add_common_options(app, o->common);
       return [o] {
         apply_common_options(o->common);
         io::WriteOptions w;
         w.quality = o->quality;
         if (!o->format.empty()) {
           w.format = io::parse_image_format(o->format);
           if (!w.format) throw UsageError("unknown --format '" + o->format + "'");
         } else if (o->out != "-" && !io::format_from_extension(o->out)) {
           throw UsageError("cannot tell the format of '" + o->out +
                            "' from its extension; use --format");
         }
         AnyImage image = read_input(o->in);
         image = run_timed("convert", o->common, [&] {
           AnyImage r = o->grey ? to_grey(image) : image.clone();
           if (o->depth) r = to_depth(std::move(r), o->depth);
           return r;
         });
         write_output(o->out, image, w);
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_convert
