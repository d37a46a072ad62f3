// filter_blobs against skimage.morphology.remove_small_objects and fill_holes against
// scipy.ndimage.binary_fill_holes, pixel for pixel, on thresholded photographs and random
// masks, 4- and 8-connectivity; the area window's upper bound by its definition.
#include <gtest/gtest.h>

#include "regions_test_util.hpp"
#include "vc/imgproc/blob_filter.hpp"

namespace vc::test::blob_filter_test {
namespace {

using namespace imgproc;

// The inputs of every case, one per line of the script's output.
std::vector<Image<u8>> inputs() {
  std::vector<Image<u8>> v;
  v.push_back(regions::skimage_otsu("coins.png"));
  v.push_back(regions::skimage_otsu("horse.png"));
  v.push_back(regions::random_binary(61, 47, 0.55, 8));
  v.push_back(regions::random_binary(40, 33, 0.35, 9));
  return v;
}

// Runs the scipy / skimage side once for every input: per input, fill_holes with the cross and
// the square, remove_small_objects(min_size=12) with connectivity 1 and 2, each a line of 0/1.
std::vector<std::vector<double>> peer(const std::vector<Image<u8>>& in) {
  std::string text;
  for (const Image<u8>& img : in) text += regions::image_text(img);
  const std::string script = R"(
import sys, warnings, numpy as np
from scipy import ndimage
from skimage import morphology
warnings.simplefilter('ignore')
v = open(sys.argv[1]).read().split()
i = 0
while i < len(v):
    w, h = int(v[i]), int(v[i + 1])
    a = np.array(v[i + 2:i + 2 + w * h], dtype=float).reshape(h, w) != 0
    i += 2 + w * h
    outs = [ndimage.binary_fill_holes(a, structure=ndimage.generate_binary_structure(2, 1)),
            ndimage.binary_fill_holes(a, structure=np.ones((3, 3), bool)),
            morphology.remove_small_objects(a, min_size=12, connectivity=1),
            morphology.remove_small_objects(a, min_size=12, connectivity=2)]
    for o in outs:
        print(' '.join('1' if x else '0' for x in o.ravel()))
)";
  const std::string out = regions::run_python(script, text);
  std::vector<std::vector<double>> lines;
  std::istringstream s(out);
  std::string line;
  while (std::getline(s, line)) lines.push_back(regions::numbers(line));
  return lines;
}

void expect_mask(const Image<u8>& ours, const std::vector<double>& want, const std::string& what) {
  ASSERT_EQ(want.size(), std::size_t(ours.width() * ours.height())) << what;
  Index diff = 0;
  for (Index y = 0; y < ours.height(); ++y)
    for (Index x = 0; x < ours.width(); ++x)
      diff += (ours.at(x, y) == 255) != (want[std::size_t(y * ours.width() + x)] != 0);
  EXPECT_EQ(diff, 0) << what;
}

TEST(BlobFilter, MatchesScipyAndSkimage) {
  const std::vector<Image<u8>> in = inputs();
  const std::vector<std::vector<double>> want = peer(in);
  ASSERT_EQ(want.size(), 4 * in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    const auto v = in[k].view();
    const std::string n = "input " + std::to_string(k);
    expect_mask(fill_holes(v), want[4 * k], n + " fill_holes 4");
    expect_mask(fill_holes(v, Connectivity::Eight), want[4 * k + 1], n + " fill_holes 8");
    expect_mask(filter_blobs(v, 12, std::numeric_limits<Index>::max(), Connectivity::Four),
                want[4 * k + 2], n + " remove_small_objects 1");
    expect_mask(filter_blobs(v, 12), want[4 * k + 3], n + " remove_small_objects 2");
  }
}

TEST(BlobFilter, AreaWindowAndEdges) {
  // Blobs of 1, 4 and 9 pixels; a ring around a one-pixel hole, and a notch open to the edge.
  Image<u8> m = Image<u8>::zeros(12, 6, 1);
  m.at(0, 0) = 255;
  for (Index y = 2; y < 4; ++y)
    for (Index x = 2; x < 4; ++x) m.at(x, y) = 255;
  for (Index y = 1; y < 4; ++y)
    for (Index x = 6; x < 9; ++x) m.at(x, y) = 255;
  const Image<u8> mid = filter_blobs(m.view(), 2, 4);
  EXPECT_EQ(mid.at(0, 0), 0);
  EXPECT_EQ(mid.at(2, 2), 255);
  EXPECT_EQ(mid.at(7, 2), 0);
  m.at(7, 2) = 0;  // a hole inside the 3 × 3
  EXPECT_EQ(fill_holes(m.view()).at(7, 2), 255);
  m.at(7, 1) = 0;  // (7, 1) joins the hole to the outside above it
  EXPECT_EQ(fill_holes(m.view()).at(7, 2), 0);
  EXPECT_EQ(fill_holes(m.view()).at(7, 1), 0);
  // Diagonal gaps: a hole for 4-connected background, not for 8.
  Image<u8> d = Image<u8>::zeros(5, 5, 1);
  for (Index i : {1, 2, 3}) d.at(i, 1) = d.at(i, 3) = d.at(1, i) = d.at(3, i) = 255;
  d.at(1, 1) = 0;
  EXPECT_EQ(fill_holes(d.view()).at(2, 2), 255);
  EXPECT_EQ(fill_holes(d.view(), Connectivity::Eight).at(2, 2), 0);
  EXPECT_THROW((void)filter_blobs(m.view(), 5, 4), Error);
  EXPECT_THROW((void)filter_blobs(m.view(), -1), Error);
  EXPECT_THROW((void)fill_holes(ImageView<const u8>{}), Error);
  Image<u8> rgb(3, 3, 3);
  EXPECT_THROW((void)fill_holes(rgb.view()), Error);
}

}  // namespace
}  // namespace vc::test::blob_filter_test
