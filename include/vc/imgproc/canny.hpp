#pragma once
// Canny edge detection as OpenCV 4 computes it (Canny, "A computational approach to edge
// detection", IEEE PAMI 8(6), 1986), composed of the stages:
//   1. Sobel dx, dy (aperture 3, 5 or 7) into s16 with a Replicate border;
//   2. magnitude per pixel: L1 |dx| + |dy| (default) or L2 dx² + dy² (integers; the thresholds
//      are squared instead of taking roots);
//   3. non-maximum suppression across the edge (tan 22.5° test in Q15 fixed point, > on one
//      side, ≥ on the other; see nms.hpp);
//   4. hysteresis: magnitudes > floor(high) seed edges, > floor(low) extend them (8-connected).
// No blur: as OpenCV, smoothing is the caller's choice. low and high are swapped if low > high.
// Multi-channel input: per pixel the channel with the largest magnitude is used (as OpenCV).
// Output: u8 image of 255 (edge) / 0.

#include "vc/core/image.hpp"

namespace vc::imgproc {

struct CannyOptions {
  int aperture = 3;  // 3, 5 or 7
  bool l2 = false;   // L2 gradient magnitude instead of L1
};

Image<u8> canny(ImageView<const u8> src, double low, double high, const CannyOptions& options = {});
// From precomputed derivatives (one channel each, same size).
Image<u8> canny(ImageView<const s16> dx, ImageView<const s16> dy, double low, double high,
                bool l2 = false);

// The same stages written plainly (full-image magnitude in 64 bits, one NMS pass, one
// hysteresis pass). canny() computes one-channel images in row bands (a three-row magnitude
// ring per band, 32-bit magnitudes where they cannot overflow, strong seeds collected per
// band) and gives the same bytes at any thread count; tests hold it to this reference.
Image<u8> canny_reference(ImageView<const u8> src, double low, double high,
                          const CannyOptions& options = {});

}  // namespace vc::imgproc
