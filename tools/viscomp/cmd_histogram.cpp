// viscomp histogram IN OUT.png [--bins N] [--cumulative]   (a plot)
// viscomp histogram IN --csv [--bins N] [--cumulative]     (the counts, on stdout)
#include <iostream>

#include "imgproc1_cli.hpp"
#include "vc/imgproc/histogram.hpp"

namespace vc::cli::cmd_histogram {
namespace {
struct Options : ip1::IoOptions {
  int bins = 256;
  bool cumulative = false, csv = false;
  std::string size = "512x320";
};
const bool registered = register_command(
    {"histogram", Chapter::Point,
     "Histogram per channel: a plot (OUT) or the counts as CSV (--csv)",
     "viscomp histogram in.png hist.png --bins 64 --cumulative   |   viscomp histogram in.png "
     "--csv",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o, false);
       app.add_option("--bins", o->bins, "Number of bins over the full range (default 256)");
       app.add_flag("--cumulative", o->cumulative,
                    "Plot: overlay the cumulative curve; CSV: print cumulative counts");
       app.add_flag("--csv", o->csv, "Print bin,lo,hi,count per channel to stdout instead");
       app.add_option("--plot-size", o->size, "Plot size WxH (default 512x320, at least 160x160)");
       return [o] {
         apply_common_options(o->common);
         if (o->csv == !o->out.empty())
           throw UsageError("give either OUT (a plot) or --csv, not both or neither");
         const Size2 size = ip1::parse_size(o->size, "--plot-size");
         const AnyImage image = read_input(o->in);
         imgproc::Histogram h = run_timed("histogram", o->common, [&] {
           return image.visit([&](const auto& img) -> imgproc::Histogram {
             using T = typename std::decay_t<decltype(img)>::value_type;
             if constexpr (std::is_same_v<T, s16>)
               throw Error(ErrorCode::Unsupported, "histogram", "IN", "signed 16-bit images");
             else
               return imgproc::histogram<T>(img.view(), o->bins);
           });
         });
         if (o->csv) {
           const imgproc::Histogram c = o->cumulative ? imgproc::cumulative(h) : h;
           std::cout << "bin,lo,hi";
           for (int ch = 0; ch < c.channels(); ++ch) std::cout << ",c" << ch;
           std::cout << "\n";
           const double step = (c.hi - c.lo) / c.bins;
           for (int i = 0; i < c.bins; ++i) {
             std::cout << i << "," << c.lo + i * step << "," << c.lo + (i + 1) * step;
             for (int ch = 0; ch < c.channels(); ++ch)
               std::cout << "," << c.counts[std::size_t(ch)][std::size_t(i)];
             std::cout << "\n";
           }
           return;
         }
         imgproc::HistogramPlotOptions po;
         po.width = size.width;
         po.height = size.height;
         po.cumulative = o->cumulative;
         write_output(o->out, AnyImage(imgproc::plot_histogram(h, po)));
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_histogram
