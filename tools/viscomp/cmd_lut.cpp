// viscomp lut IN OUT --table FILE: map every value through a table of 256 (8-bit) or 65536
// (16-bit) integers in a text file.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/lut.hpp"

namespace vc::cli::cmd_lut {
namespace {
struct Options : ip1::IoOptions {
  std::string table;
};
const bool registered = register_command(
    {"lut", Chapter::Point, "Map every value through a look-up table read from a text file",
     "viscomp lut in.png out.png --table curve.txt   (256 integers 0..255, comma/space separated)",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--table", o->table, "Text file of 256 (8-bit) or 65536 (16-bit) integers")
           ->required();
       return [o] {
         apply_common_options(o->common);
         const AnyImage image = read_input(o->in);
         AnyImage result;
         if (image.holds<u8>()) {
           const auto t = imgproc::read_lut_file(o->table, 256, 255);
           const std::vector<u8> table(t.begin(), t.end());
           result = run_timed("lut", o->common, [&] {
             return AnyImage(
                 imgproc::apply_lut(image.get<u8>().view(), std::span<const u8>(table)));
           });
         } else if (image.holds<u16>()) {
           const auto t = imgproc::read_lut_file(o->table, 65536, 65535);
           const std::vector<u16> table(t.begin(), t.end());
           result = run_timed("lut", o->common, [&] {
             return AnyImage(
                 imgproc::apply_lut(image.get<u16>().view(), std::span<const u16>(table)));
           });
         } else {
           throw Error(ErrorCode::Unsupported, "lut", "IN", "takes 8- or 16-bit images");
         }
         write_output(o->out, result);
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_lut
