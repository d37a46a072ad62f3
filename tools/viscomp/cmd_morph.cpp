// viscomp morph IN OUT --op erode|dilate|open|close|gradient|tophat|blackhat|hitmiss|boundary
//                      [--shape rect|cross|ellipse|disk|diamond|FILE] [--size WxH]
//                      [--anchor X,Y] [--iterations N] [--border MODE] [--border-value V]
// Defaults as cv::morphologyEx's: a centred anchor and a constant border that never wins.
#include <fmt/format.h>

#include <ostream>

#include "imgproc1_cli.hpp"
#include "vc/imgproc/morphology.hpp"

namespace vc::cli::cmd_morph {
namespace {
struct Options : ip1::IoOptions {
  std::string op, shape = "rect", size = "3x3", anchor, border = "constant";
  double border_value = 0;
  int iterations = 1;
};

// The element from --shape and --size: a named shape, or a file (an image whose non-zero
// pixels are the element, or the text grid of parse_structuring_element).
imgproc::StructuringElement element(const Options& o, CLI::Option* anchor_opt) {
  using imgproc::MorphShape;
  raster::Point anchor{-1, -1};
  if (anchor_opt->count()) {
    const std::vector<double> a = ip1::parse_list(o.anchor, 2, "--anchor");
    anchor = {Index(a[0]), Index(a[1])};
    if (double(anchor.x) != a[0] || double(anchor.y) != a[1])
      throw UsageError("--anchor wants two integers");
  }
  const Size2 size = ip1::parse_size(o.size, "--size");
  if (o.shape == "rect" || o.shape == "cross" || o.shape == "ellipse") {
    const MorphShape s = o.shape == "rect"    ? MorphShape::Rect
                         : o.shape == "cross" ? MorphShape::Cross
                                              : MorphShape::Ellipse;
    return imgproc::structuring_element(s, size.width, size.height, anchor);
  }
  if (o.shape == "disk" || o.shape == "diamond") {
    if (size.width != size.height || size.width % 2 == 0)
      throw UsageError("--shape " + o.shape + " wants an odd square --size (2r+1)x(2r+1)");
    const Index r = (size.width - 1) / 2;
    imgproc::StructuringElement se = o.shape == "disk" ? imgproc::disk(r) : imgproc::diamond(r);
    if (anchor_opt->count()) {
      check_arg(anchor.x >= 0 && anchor.y >= 0 && anchor.x < se.width && anchor.y < se.height,
                "morph", "anchor", "must be inside the element");
      se.anchor = anchor;
    }
    return se;
  }
  const std::vector<std::byte> bytes = io::read_file(o.shape, std::size_t(16) << 20);
  imgproc::StructuringElement se;
  if (io::detect_format(bytes)) {
    const AnyImage img = io::decode_image(bytes, o.shape);
    if (!img.holds<u8>() || img.channels() != 1)
      throw Error(ErrorCode::Unsupported, "morph", o.shape,
                  "an element image must be 8-bit with one channel");
    se = imgproc::structuring_element_from_mask(img.get<u8>().view(), anchor);
  } else {
    se = imgproc::parse_structuring_element(
        std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), o.shape);
    if (anchor_opt->count()) {
      check_arg(anchor.x >= 0 && anchor.y >= 0 && anchor.x < se.width && anchor.y < se.height,
                "morph", "anchor", "must be inside the element");
      se.anchor = anchor;
    }
  }
  return se;
}

const bool registered = register_command(
    {"morph", Chapter::Regions,
     "Morphology (as cv::morphologyEx): erode, dilate, open, close, gradient, tophat, "
     "blackhat, hitmiss, boundary",
     "viscomp morph mask.png opened.png --op open --shape ellipse --size 5x5 --iterations 2",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--op", o->op,
                      "erode, dilate, open, close, gradient, tophat, blackhat, hitmiss (8-bit "
                      "grey), boundary (I - erode I)")
           ->required();
       app.add_option("--shape", o->shape,
                      "rect (default), cross, ellipse, disk, diamond, or a FILE: an 8-bit mask "
                      "image, or text rows of 1/0/-1 (or # . o)");
       app.add_option("--size", o->size, "Element size WxH (default 3x3)");
       auto* anchor = app.add_option("--anchor", o->anchor, "Anchor X,Y (default: the centre)");
       app.add_option("--iterations", o->iterations, "Times to apply (default 1)");
       app.add_option("--border", o->border,
                      "constant (default), replicate, reflect, reflect101, wrap");
       auto* value = app.add_option(
           "--border-value", o->border_value,
           "Value of a constant border (default: one that never wins: max for erosion, min "
           "for dilation)");
       return [o, anchor, value] {
         apply_common_options(o->common);
         const auto op = imgproc::parse_morph_op(o->op);
         if (!op) throw UsageError("unknown --op '" + o->op + "'");
         const auto mode = parse_border(o->border);
         if (!mode) throw UsageError("unknown --border '" + o->border + "'");
         if (value->count() && *mode != Border::Constant)
           throw UsageError("--border-value needs --border constant");
         imgproc::MorphBorder border{*mode, std::nullopt};
         if (value->count()) border.value = o->border_value;
         const imgproc::StructuringElement se = element(*o, anchor);
         ip1::run_image_command("morph", *o, [&](const AnyImage& image) {
           return ip1::apply_typed("morph", image, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::morphology<T>(v, *op, se, o->iterations, border);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_morph
