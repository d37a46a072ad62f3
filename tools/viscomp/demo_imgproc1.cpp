// The gallery's imgproc I section: point operations, histograms, thresholds, colour spaces
// and geometric transforms applied to the test card.
#include <fmt/format.h>

#include "demo.hpp"
#include "vc/imgproc/clahe.hpp"
#include "vc/imgproc/colour.hpp"
#include "vc/imgproc/equalize.hpp"
#include "vc/imgproc/geometry.hpp"
#include "vc/imgproc/histogram.hpp"
#include "vc/imgproc/point_ops.hpp"
#include "vc/imgproc/resize.hpp"
#include "vc/imgproc/threshold.hpp"

namespace vc::cli::demo_imgproc1 {
namespace {

using namespace vc::imgproc;

const bool registered = register_demo_section(
    {"Image processing I: point operations, histograms, thresholds, colour, geometry", 30,
     [](DemoGallery& g) {
       const Image<u8> card = demo_test_card();
       const Image<u8> grey = rgb_to_grey<u8>(card.cview());
       g.add("Grey (BT.601, as cvtColor)", "ip1_grey.png", AnyImage(grey.clone()), "",
             "viscomp grey core_test_card.png ip1_grey.png");
       g.add("Negative", "ip1_negate.png", AnyImage(negate<u8>(card.cview())), "",
             "viscomp negate core_test_card.png ip1_negate.png");
       g.add("Contrast ×1.8 − 60, clipped (no wrap-around)", "ip1_contrast.png",
             AnyImage(contrast<u8>(card.cview(), 1.8, -60)), "",
             "viscomp contrast core_test_card.png ip1_contrast.png --gain 1.8 --bias -60");
       g.add("Gamma 0.5", "ip1_gamma.png", AnyImage(gamma<u8>(card.cview(), 0.5)), "",
             "viscomp gamma core_test_card.png ip1_gamma.png --gamma 0.5");
       g.add("Solarise at 128", "ip1_solarise.png", AnyImage(solarise<u8>(card.cview(), 128)), "",
             "viscomp solarise core_test_card.png ip1_solarise.png --threshold 128");
       g.add("Quantised to 4 levels", "ip1_quantise.png", AnyImage(quantise<u8>(card.cview(), 4)),
             "", "viscomp quantise core_test_card.png ip1_quantise.png --levels 4");
       HistogramPlotOptions po;
       g.add("Histogram of the card with cumulative curves", "ip1_histogram.png",
             AnyImage(plot_histogram(histogram<u8>(card.cview(), 256), po)), "",
             "viscomp histogram core_test_card.png ip1_histogram.png --bins 256 --cumulative");
       g.add("Equalised grey", "ip1_equalize.png", AnyImage(equalize_hist<u8>(grey.cview())), "",
             "viscomp equalize ip1_grey.png ip1_equalize.png");
       g.add("CLAHE clip 2, 8×8 tiles", "ip1_clahe.png", AnyImage(clahe(grey.cview(), {2.0, 8, 8})),
             "", "viscomp clahe ip1_grey.png ip1_clahe.png --clip 2 --tiles 8");
       const int t = otsu_threshold(grey.cview());
       g.add("Otsu threshold", "ip1_otsu.png", AnyImage(threshold<u8>(grey.cview(), t, 255)),
             fmt::format("T = {}", t), "viscomp threshold ip1_grey.png ip1_otsu.png --otsu");
       g.add(
           "Adaptive Gaussian threshold, block 15, C 4", "ip1_adaptive.png",
           AnyImage(adaptive_threshold(grey.cview(), 255, AdaptiveMethod::Gaussian,
                                       ThresholdMode::Binary, 15, 4)),
           "",
           "viscomp threshold ip1_grey.png ip1_adaptive.png --adaptive gaussian --block 15 --c 4");
       g.add("HSV (H/2, S, V shown as RGB)", "ip1_hsv.png",
             AnyImage(convert_colour<u8>(card.cview(), ColourSpace::Rgb, ColourSpace::Hsv)), "",
             "viscomp colour core_test_card.png ip1_hsv.png --to hsv");
       RotateOptions ro;
       ro.expand = true;
       ro.warp.interp = Interpolation::Cubic;
       g.add("Rotated 30° by reverse mapping (no holes), expanded", "ip1_rotate.png",
             AnyImage(rotate<u8>(card.cview(), 30, ro)), "",
             "viscomp rotate core_test_card.png ip1_rotate.png --angle 30 --expand --interp cubic");
       g.add("Sheared kx = 0.3", "ip1_shear.png", AnyImage(shear<u8>(card.cview(), 0.3, 0)), "",
             "viscomp shear core_test_card.png ip1_shear.png --kx 0.3");
       g.add("Resized to 1/3 by area averaging", "ip1_area.png",
             AnyImage(resize<u8>(card.cview(), {card.width() / 3, card.height() / 3},
                                 Interpolation::Area)),
             "", "viscomp resize core_test_card.png ip1_area.png --size 170x128 --interp area");
     }});

}  // namespace
}  // namespace vc::cli::demo_imgproc1
