// Histograms (vc::imgproc): the grey-level histogram and its cumulative curve as a plot,
// histogram equalisation (the cumulative distribution as the mapping), and CLAHE, which
// equalises tiles with a clip limit so that noise in flat regions is not amplified.
#include <cstdio>

#include "example_support.hpp"
#include "vc/imgproc/clahe.hpp"
#include "vc/imgproc/equalize.hpp"
#include "vc/imgproc/histogram.hpp"

using namespace vc;
using namespace vc::imgproc;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  const Image<u8> photo = example::input_picture(argc, argv);
  // A dull version: every value squeezed into 80..160.
  const Image<u8> grey = rgb_to_grey<u8>(photo.cview());
  Image<u8> dull(grey.width(), grey.height(), 1);
  for (Index y = 0; y < grey.height(); ++y)
    for (Index x = 0; x < grey.width(); ++x) dull.at(x, y) = u8(80 + grey.at(x, y) * 80 / 255);

  const Image<u8> equalised = equalize_hist<u8>(dull.cview());
  const Image<u8> local = clahe(dull.cview(), {2.0, 8, 8});

  // After equalisation the cumulative histogram is close to a straight line: the spread of
  // values covers the whole range.
  const Histogram before = histogram<u8>(dull.cview(), 256),
                  after = histogram<u8>(equalised.cview(), 256);
  auto spread = [](const Histogram& h) {
    int lo = 255, hi = 0;
    for (int b = 0; b < 256; ++b)
      if (h.counts[0][std::size_t(b)]) lo = std::min(lo, b), hi = std::max(hi, b);
    return hi - lo;
  };
  std::printf("range of values: %d before, %d after equalisation\n", spread(before), spread(after));

  HistogramPlotOptions po;
  po.height = grey.height();
  po.width = grey.width();
  const Image<u8> plot_before = plot_histogram(before, po), plot_after = plot_histogram(after, po);
  const Image<u8> dull_rgb = grey_to_rgb<u8>(dull.cview()),
                  eq_rgb = grey_to_rgb<u8>(equalised.cview()),
                  clahe_rgb = grey_to_rgb<u8>(local.cview());
  out.save(
      "histograms",
      AnyImage(example::side_by_side({&dull_rgb, &plot_before, &eq_rgb, &plot_after, &clahe_rgb})),
      "Histograms and equalisation",
      "a low-contrast picture and its histogram; equalised and its histogram (the "
      "cumulative curve almost straight); CLAHE with clip 2 on 8x8 tiles");
  return spread(after) > spread(before) ? 0 : 1;
}
