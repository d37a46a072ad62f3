// viscomp blobs IN -o OUT [--min-area A] [--max-area B] [--fill-holes] [--connectivity 4|8]
// Blob filtering of the non-zero pixels: keep the blobs whose area lies in [A, B], then fill
// the holes of what is left; OUT is the 0 / 255 mask.
#include <limits>

#include "regions_cli.hpp"
#include "vc/imgproc/blob_filter.hpp"

namespace vc::cli::cmd_blobs {
namespace {
struct Options {
  std::string in, out;
  long long min_area = 0, max_area = std::numeric_limits<long long>::max();
  bool fill_holes = false;
  int connectivity = 8;
  CommonOptions common;
};

const bool registered = register_command(
    {"blobs", Chapter::Regions,
     "Blob filtering: keep blobs with area in [--min-area, --max-area], --fill-holes; writes "
     "the 0/255 mask",
     "viscomp blobs mask.png --min-area 50 --fill-holes -o clean.png", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       app.add_option("IN", o->in, "Input image ('-' for stdin); non-zero pixels are foreground")
           ->required();
       app.add_option("-o,--out", o->out, "Output mask ('-' for stdout)")->required();
       app.add_option("--min-area", o->min_area, "Smallest blob kept, in pixels (default 0)")
           ->check(CLI::NonNegativeNumber);
       app.add_option("--max-area", o->max_area, "Largest blob kept, in pixels (default: any)")
           ->check(CLI::NonNegativeNumber);
       app.add_flag("--fill-holes", o->fill_holes,
                    "Fill the holes of the kept blobs (background parts that do not reach the "
                    "image's edge)");
       app.add_option("--connectivity", o->connectivity,
                      "Of the blobs, 4 or 8 (default 8); holes take the other one")
           ->check(CLI::IsMember({4, 8}));
       add_common_options(app, o->common);
       return [o] {
         apply_common_options(o->common);
         if (o->max_area < o->min_area) throw UsageError("--max-area must be at least --min-area");
         const Image<u8> mask = regions::foreground_mask(read_input(o->in));
         using imgproc::Connectivity;
         const bool eight = o->connectivity == 8;
         Image<u8> out = run_timed("blobs", o->common, [&] {
           Image<u8> kept =
               imgproc::filter_blobs(mask.view(), Index(o->min_area), Index(o->max_area),
                                     eight ? Connectivity::Eight : Connectivity::Four);
           if (!o->fill_holes) return kept;
           return imgproc::fill_holes(kept.view(),
                                      eight ? Connectivity::Four : Connectivity::Eight);
         });
         write_output(o->out, AnyImage(std::move(out)));
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_blobs
