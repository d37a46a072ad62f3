// viscomp label IN OUT.png [--connectivity 4|8] [--csv]
// Connected components of the non-zero pixels: a colour-coded label picture, and with --csv one
// row per blob on stdout in OpenCV's label order.
#include <fmt/format.h>

#include <iostream>

#include "regions_cli.hpp"
#include "vc/imgproc/blob_properties.hpp"
#include "vc/imgproc/connected_components.hpp"

namespace vc::cli::cmd_label {
namespace {
struct Options {
  std::string in, out;
  int connectivity = 8;
  bool csv = false;
  CommonOptions common;
};

void print_csv(const std::vector<imgproc::BlobProperties>& blobs) {
  std::string s =
      "label,area,left,top,width,height,cx,cy,perimeter,orientation,eccentricity,hu1,hu2,hu3,"
      "hu4,hu5,hu6,hu7\n";
  for (const imgproc::BlobProperties& b : blobs) {
    const imgproc::ComponentStats& st = b.stats;
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{}", b.label, st.area, st.left, st.top,
                     st.width, st.height, st.cx, st.cy, b.perimeter, b.orientation, b.eccentricity);
    for (double h : b.hu) s += fmt::format(",{}", h);
    s += '\n';
  }
  std::cout << s;
}

const bool registered = register_command(
    {"label", Chapter::Regions,
     "Connected components (4/8) of the non-zero pixels: a label picture; --csv prints per-blob "
     "statistics",
     "viscomp threshold in.png - --otsu | viscomp label - blobs.png --csv > blobs.csv",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       app.add_option("IN", o->in, "Input image ('-' for stdin); non-zero pixels are foreground")
           ->required();
       app.add_option("OUT", o->out, "Label picture, one colour per blob ('-' for stdout)")
           ->required();
       app.add_option("--connectivity", o->connectivity, "4 or 8 (default 8)")
           ->check(CLI::IsMember({4, 8}));
       app.add_flag("--csv", o->csv,
                    "Print label,area,left,top,width,height,cx,cy,perimeter,orientation "
                    "(radians),eccentricity,hu1..hu7 per blob (background excluded) to stdout");
       add_common_options(app, o->common);
       return [o] {
         apply_common_options(o->common);
         if (o->csv && o->out == "-")
           throw UsageError("--csv prints to stdout: OUT cannot be '-' as well");
         const Image<u8> mask = regions::foreground_mask(read_input(o->in));
         const auto conn =
             o->connectivity == 4 ? imgproc::Connectivity::Four : imgproc::Connectivity::Eight;
         imgproc::Components c = run_timed(
             "label", o->common, [&] { return imgproc::connected_components(mask, conn); });
         // Measure before writing: a failure leaves no output behind.
         std::vector<imgproc::BlobProperties> blobs;
         if (o->csv) blobs = imgproc::blob_properties(c.labels.view(), c.stats);
         write_output(o->out, AnyImage(imgproc::label_colours(c.labels.view())));
         if (o->csv)
           print_csv(blobs);
         else
           report_stream(o->out) << "blobs: " << c.count - 1 << "\n";
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_label
