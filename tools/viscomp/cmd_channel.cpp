// viscomp channel IN OUT --pick r|g|b|a: one channel as a grey image.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/channels.hpp"

namespace vc::cli::cmd_channel {
namespace {
struct Options : ip1::IoOptions {
  std::string pick;
};
const bool registered = register_command(
    {"channel", Chapter::Colour, "Extract the red, green, blue or alpha channel as a grey image",
     "viscomp channel in.png red.png --pick r", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--pick", o->pick, "r, g, b or a")->required();
       return [o] {
         const std::string names = "rgba";
         if (o->pick.size() != 1 || names.find(o->pick[0]) == std::string::npos)
           throw UsageError("--pick wants r, g, b or a, got '" + o->pick + "'");
         const int c = int(names.find(o->pick[0]));
         ip1::run_image_command("channel", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("channel", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::extract_channel<T>(v, c);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_channel
