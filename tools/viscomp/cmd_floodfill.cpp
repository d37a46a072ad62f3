// viscomp floodfill IN OUT --seed X,Y [--low L] [--high H] [--value V[,V…]] [--connectivity 4|8]
//                          [--fixed]
// Flood fill as cv::floodFill: the region reachable from the seed through neighbours within
// [p − L, p + H] (or of the seed's value with --fixed) is painted with V; prints its area and
// bounding box.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ostream>

#include "imgproc1_cli.hpp"
#include "vc/imgproc/flood_fill.hpp"

namespace vc::cli::cmd_floodfill {
namespace {
struct Options : ip1::IoOptions {
  std::string seed, value = "255";
  double low = 0, high = 0;
  int connectivity = 4;
  bool fixed = false;
};

const bool registered = register_command(
    {"floodfill", Chapter::Regions,
     "Flood fill from a seed (as cv::floodFill): floating or fixed range, 4/8-connected; prints "
     "the area and bounding box",
     "viscomp floodfill photo.png filled.png --seed 10,20 --low 5 --high 5 --value 0,0,255",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--seed", o->seed, "Seed pixel X,Y")->required();
       app.add_option("--low", o->low,
                      "Largest step down from a neighbour (or the seed) (default 0)")
           ->check(CLI::NonNegativeNumber);
       app.add_option("--high", o->high, "Largest step up (default 0)")
           ->check(CLI::NonNegativeNumber);
       app.add_option("--value", o->value,
                      "New value: one for all channels or one per channel (default 255)");
       app.add_option("--connectivity", o->connectivity, "4 (default) or 8")
           ->check(CLI::IsMember({4, 8}));
       app.add_flag(
           "--fixed", o->fixed,
           "Compare with the seed's value instead of the neighbour's (FLOODFILL_FIXED_RANGE)");
       return [o] {
         const std::vector<double> s = ip1::parse_list(o->seed, 2, "--seed");
         if (s[0] != std::floor(s[0]) || s[1] != std::floor(s[1]))
           throw UsageError("--seed wants two integers");
         const std::size_t n = 1 + std::size_t(std::count(o->value.begin(), o->value.end(), ','));
         if (n > 4) throw UsageError("--value wants 1 to 4 comma-separated numbers");
         const std::vector<double> value = ip1::parse_list(o->value, n, "--value");
         imgproc::FloodFillOptions fo;
         fo.connectivity =
             o->connectivity == 8 ? imgproc::Connectivity::Eight : imgproc::Connectivity::Four;
         fo.fixed_range = o->fixed;
         fo.lo = std::span(&o->low, 1);
         fo.up = std::span(&o->high, 1);
         imgproc::FloodFillResult r;
         ip1::run_image_command("floodfill", *o, [&](const AnyImage& image) {
           return image.visit([&](const auto& img) -> AnyImage {
             using T = typename std::decay_t<decltype(img)>::value_type;
             Image<T> out = img.clone();
             r = imgproc::flood_fill<T>(out.view(), {Index(s[0]), Index(s[1])}, value, fo);
             return AnyImage(std::move(out));
           });
         });
         report_stream(o->out) << fmt::format("area: {} rect: {},{},{},{}\n", r.area, r.rect.x,
                                              r.rect.y, r.rect.width, r.rect.height);
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_floodfill
