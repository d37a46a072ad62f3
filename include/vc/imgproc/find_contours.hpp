#pragma once
// The borders of every blob and hole of a binary image with their nesting, as cv::findContours
// finds them: Suzuki & Abe, "Topological structural analysis of digitized binary images by
// border following" (CVGIP 30, 1985), with OpenCV 4.6's conventions, so that the point lists,
// their order and the hierarchy agree with OpenCV's exactly:
//   - non-zero pixels are 1, and the image is surrounded by a frame of 0 (a blob touching the
//     image's edge has its edge pixels on its outer border);
//   - a raster scan meets an outer border at a 1-pixel whose west neighbour is 0 and a hole
//     border at a foreground pixel whose east neighbour is 0 and which no border has yet marked
//     as having a 0 to its east; each border is followed from there (outer borders
//     counter-clockwise on the screen, holes clockwise), marking its pixels;
//   - the parent of a border comes from the last marked pixel the scan passed (LNBD) by the
//     paper's table (an outer border inside an outer border's region is its sibling, …);
//   - borders are listed depth first, the children of a border (and the top level) in the
//     reverse order of their discovery, as OpenCV's contour tree lists them.
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "vc/core/image.hpp"
#include "vc/raster/geometry.hpp"

namespace vc::imgproc {

enum class ContourMode {
  External,  // RETR_EXTERNAL: the outer borders of the outermost blobs only
  List,      // RETR_LIST: every border, no nesting
  CComp,     // RETR_CCOMP: two levels, outer borders and the holes of each
  Tree,      // RETR_TREE: the full nesting
};

enum class ContourApprox {
  None,    // CHAIN_APPROX_NONE: every border pixel
  Simple,  // CHAIN_APPROX_SIMPLE: only the pixels where the direction of the border changes
};

// cv::findContours' hierarchy entry [next, previous, first_child, parent], −1 for none.
using ContourLinks = std::array<int, 4>;

struct Contours {
  std::vector<std::vector<raster::Point>> contours;
  std::vector<ContourLinks> hierarchy;
  std::vector<bool> is_hole;  // per contour: a hole's border (OpenCV's CV_SEQ_FLAG_HOLE)
};

// The contours of the non-zero pixels of mask (u8, one channel), every point moved by offset.
// "external", "list", "ccomp", "tree"; "none", "simple".
std::optional<ContourMode> parse_contour_mode(std::string_view name);
std::optional<ContourApprox> parse_contour_approx(std::string_view name);

Contours find_contours(ImageView<const u8> mask, ContourMode mode,
                       ContourApprox approx = ContourApprox::None, raster::Point offset = {});

}  // namespace vc::imgproc
