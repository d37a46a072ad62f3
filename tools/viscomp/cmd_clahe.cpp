// viscomp clahe IN OUT [--clip C] [--tiles N]: contrast-limited adaptive equalisation.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/clahe.hpp"

namespace vc::cli::cmd_clahe {
namespace {
struct Options : ip1::IoOptions {
  double clip = 40;
  int tiles = 8;
};
const bool registered = register_command(
    {"clahe", Chapter::Point,
     "Contrast-limited adaptive histogram equalisation (Zuiderveld 1994), 8-bit",
     "viscomp clahe in.png out.png --clip 2 --tiles 8", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--clip", o->clip, "Clip limit C > 0 (OpenCV's units; default 40)");
       app.add_option("--tiles", o->tiles, "N × N tiles (default 8)");
       return [o] {
         ip1::run_image_command("clahe", *o, [&](const AnyImage& img) {
           if (!img.holds<u8>())
             throw Error(ErrorCode::Unsupported, "clahe", "IN", "takes 8-bit images");
           return AnyImage(imgproc::clahe(img.get<u8>().view(), {o->clip, o->tiles, o->tiles}));
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_clahe
