// viscomp composite A B OUT: Porter–Duff compositing, A OP B with A placed at --at in B.
#include <memory>

#include "imgproc1_cli.hpp"
#include "vc/imgproc/composite.hpp"

namespace vc::cli::cmd_composite {
namespace {

struct CompositeOptions {
  std::string a, b, out;
  std::string op = "over";
  std::string at = "0,0";
  bool premultiplied = false;
  CommonOptions common;
};

const bool registered = register_command(
    {"composite", Chapter::Colour,
     "Porter-Duff compositing: A OP B (over, in, out, atop, xor, ...) with A placed at --at",
     "viscomp composite logo.png photo.jpg out.png --op over --at 20,30",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<CompositeOptions>();
       app.add_option("A", o->a, "The source image, placed at --at ('-' for stdin)")->required();
       app.add_option("B", o->b, "The destination image: the result has its size")->required();
       app.add_option("OUT", o->out, "Output image ('-' for stdout)")->required();
       app.add_option("--op", o->op,
                      "clear | src | dst | over (default) | dst-over | in | dst-in | out | "
                      "dst-out | atop | dst-atop | xor | plus");
       app.add_option("--at", o->at, "x,y: where A's top-left corner goes in B (default 0,0)");
       app.add_flag("--premultiplied", o->premultiplied,
                    "The inputs' colours are premultiplied by alpha, and so is the output");
       add_common_options(app, o->common);
       return [o] {
         const auto op = imgproc::parse_composite_op(o->op);
         if (!op) throw UsageError("--op: unknown operator '" + o->op + "' (see --help)");
         const std::vector<double> at = ip1::parse_list(o->at, 2, "--at");
         for (double v : at)
           if (v != std::floor(v) || std::abs(v) > 1e9)
             throw UsageError("--at wants whole numbers x,y");
         apply_common_options(o->common);
         const AnyImage a = read_input(o->a);
         const AnyImage b = read_input(o->b);
         check_arg(a.depth() == b.depth(), "composite", "B", "has a different bit depth than A");
         const auto mode =
             o->premultiplied ? imgproc::AlphaMode::Premultiplied : imgproc::AlphaMode::Straight;
         const raster::Point p{Index(at[0]), Index(at[1])};
         AnyImage result = run_timed("composite", o->common, [&] {
           return ip1::apply_typed("composite", a, [&](auto va) {
             using T = std::remove_const_t<typename decltype(va)::element_type>;
             return imgproc::composite<T>(va, b.get<T>().cview(), *op, p, mode);
           });
         });
         write_output(o->out, result);
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_composite
