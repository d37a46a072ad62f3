// viscomp match IMAGE TEMPLATE [--method M] [--top K] [--out SCORES.png] [--draw BOXES.png]:
// template matching; prints "x y score" for the K best non-overlapping matches, best first.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "vc/core/convert.hpp"
#include "vc/imgproc/template_match.hpp"

namespace vc::cli::cmd_match {
namespace {

struct MatchOptions {
  std::string image, templ, method = "ccoeff-normed", out, draw;
  int top = 1;
  CommonOptions common;
};

// Scores mapped linearly to 0..255 (the minimum to 0, the maximum to 255).
Image<u8> scores_picture(const Image<f32>& s) {
  const imgproc::MinMaxLoc mm = imgproc::min_max_loc(s.view());
  const double lo = mm.min.score, span = double(mm.max.score) - lo;
  return convert_to<u8, f32>(s.view(), span > 0 ? float(255 / span) : 0.f,
                             span > 0 ? float(-lo * 255 / span) : 0.f);
}

// The image with a one-pixel frame (white, or red in colour) around each match.
Image<u8> draw_boxes(ImageView<const u8> img, const std::vector<imgproc::Match>& ms, Index w,
                     Index h) {
  Image<u8> out(img.width(), img.height(), img.channels());
  copy(img, out.view());
  const int ch = img.channels();
  auto put = [&](Index x, Index y) {
    if (x < 0 || y < 0 || x >= out.width() || y >= out.height()) return;
    for (int c = 0; c < ch; ++c) out.at(x, y, c) = (ch >= 3 && c > 0 && c < 3) ? 0 : 255;
  };
  for (const auto& m : ms) {
    for (Index i = 0; i < w; ++i) put(m.x + i, m.y), put(m.x + i, m.y + h - 1);
    for (Index j = 0; j < h; ++j) put(m.x, m.y + j), put(m.x + w - 1, m.y + j);
  }
  return out;
}

const bool registered = register_command(
    {"match", Chapter::Features,
     "Template matching (OpenCV's six methods and SAD); prints 'x y score' per match",
     "viscomp match scene.png part.png --method ccoeff-normed --top 3 --draw boxes.png",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<MatchOptions>();
       app.add_option("IMAGE", o->image, "Image to search ('-' for stdin)")->required();
       app.add_option("TEMPLATE", o->templ, "Template image (same channels and depth)")->required();
       app.add_option("--method", o->method,
                      "sqdiff, sqdiff-normed, ccorr, ccorr-normed, ccoeff, ccoeff-normed "
                      "(default), sad");
       app.add_option("--top", o->top, "Number of matches to print (non-overlapping)")
           ->check(CLI::Range(1, 100000));
       app.add_option("--out", o->out, "Write the score map, scaled to 0..255, as an image");
       app.add_option("--draw", o->draw, "Write the image with a box around each match");
       add_common_options(app, o->common);
       return [o] {
         apply_common_options(o->common);
         const auto method = imgproc::parse_match_method(o->method);
         if (!method) throw UsageError("unknown --method '" + o->method + "'");
         const AnyImage image = read_input(o->image);
         const AnyImage templ = read_input(o->templ);
         check_arg(image.depth() == templ.depth(), "match", "TEMPLATE",
                   "has a different bit depth than the image");
         // 16-bit images are matched in f32 (same values).
         auto scores = run_timed("match", o->common, [&] {
           if (image.holds<u8>())
             return imgproc::match_template<u8>(image.get<u8>().view(), templ.get<u8>().view(),
                                                *method);
           const Image<f32> a = convert_to<f32, u16>(image.get<u16>().view());
           const Image<f32> b = convert_to<f32, u16>(templ.get<u16>().view());
           return imgproc::match_template<f32>(a.view(), b.view(), *method);
         });
         const auto matches =
             imgproc::best_matches(scores.view(), *method, o->top, templ.width(), templ.height());
         // Write the pictures first: a failed write must not leave a half report behind.
         if (!o->out.empty()) write_output(o->out, AnyImage(scores_picture(scores)));
         if (!o->draw.empty()) {
           if (image.holds<u8>()) {
             write_output(o->draw, AnyImage(draw_boxes(image.get<u8>().view(), matches,
                                                       templ.width(), templ.height())));
           } else {
             const Image<u8> a8 = convert_to<u8, u16>(image.get<u16>().view(), 1.f / 257.f);
             write_output(o->draw,
                          AnyImage(draw_boxes(a8.view(), matches, templ.width(), templ.height())));
           }
         }
         std::ostream& os = report_stream(o->out == "-" || o->draw == "-" ? "-" : "");
         for (const auto& m : matches) os << fmt::format("{} {} {:.6g}\n", m.x, m.y, m.score);
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_match
