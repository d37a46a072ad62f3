#pragma once
// Helpers shared by the raster tests: pixel sets and OpenCV canvases.
#include <opencv2/core.hpp>
#include <random>
#include <set>
#include <vector>

#include "vc/raster/geometry.hpp"

namespace vc::raster::test {

using PixelSet = std::set<std::pair<Index, Index>>;  // (x, y)

inline PixelSet to_set(const std::vector<Point>& pts) {
  PixelSet s;
  for (const Point& p : pts) s.insert({p.x, p.y});
  return s;
}

inline PixelSet to_set(const std::vector<Span>& spans) {
  PixelSet s;
  for (const Span& sp : spans)
    for (Index x = sp.x0; x < sp.x1; ++x) s.insert({x, sp.y});
  return s;
}

// The non-zero pixels of an 8-bit single-channel OpenCV canvas.
inline PixelSet to_set(const cv::Mat& m) {
  PixelSet s;
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      if (m.at<uchar>(y, x)) s.insert({x, y});
  return s;
}

}  // namespace vc::raster::test
