#pragma once
// Filter kernels: a 2D array of float weights with an anchor, and the 1D kernels that
// separable filters use (Gaussian, Sobel/Scharr derivative and smoothing kernels).
//
// Layout: weight (i, j) (column i, row j) is values[j * width + i]. The anchor is the kernel
// element placed over the output pixel; by default the centre (width / 2, height / 2), as
// OpenCV's Point(-1, -1).

#include <optional>
#include <string_view>
#include <vector>

#include "vc/core/pixel.hpp"

namespace vc::imgproc {

struct Kernel {
  Index width = 0;
  Index height = 0;
  std::vector<float> values;  // row-major, width × height
  Index anchor_x = -1;        // -1: width / 2
  Index anchor_y = -1;        // -1: height / 2

  Kernel() = default;
  Kernel(Index w, Index h, std::vector<float> v) : width(w), height(h), values(std::move(v)) {}
  float at(Index i, Index j) const { return values[std::size_t(j * width + i)]; }
  Index ax() const { return anchor_x < 0 ? width / 2 : anchor_x; }
  Index ay() const { return anchor_y < 0 ? height / 2 : anchor_y; }
};

// Throws vc::Error naming `op` when the kernel is empty, its values do not match its size,
// its anchor is outside it, or a weight is not finite.
void check_kernel(const Kernel& k, std::string_view op);

// Parses "1,2,1;2,4,2;1,2,1": rows separated by ';', weights by ',' (spaces allowed). Every
// row must have the same length. Throws vc::Error ("parse_kernel", "text") when it does not
// parse; at most 1024 × 1024 weights.
Kernel parse_kernel(std::string_view text);

// The kernel rotated by 180° (k'(i, j) = k(w-1-i, h-1-j)) with its anchor mirrored: what turns a
// correlation into a convolution.
Kernel flipped(const Kernel& k);

// The full 2D convolution a ∗ b: size (wa + wb - 1) × (ha + hb - 1), anchor at the sum of the
// anchors. Convolving an image with it equals convolving with a, then with b
// (associativity: (I ∗ a) ∗ b = I ∗ (a ∗ b), exact away from the borders).
Kernel compose_kernels(const Kernel& a, const Kernel& b);

// Sum of the weights (in double).
double kernel_sum(const Kernel& k);
// The kernel divided by the sum of its weights; throws when the sum is zero.
Kernel normalised(const Kernel& k);

// The outer product k(i, j) = x[i] · y[j].
Kernel outer_kernel(const std::vector<float>& x, const std::vector<float>& y);

struct SeparableKernel {
  std::vector<float> x;  // row pass (width weights)
  std::vector<float> y;  // column pass (height weights)
};
// Rank-one detection: returns x, y with k(i, j) = x[i] · y[j] within `rel_tol` of the largest
// weight, or nullopt when the kernel is not separable. Found from the row and column of the
// largest weight (a rank-one matrix is the outer product of any non-zero row and column).
std::optional<SeparableKernel> separate_kernel(const Kernel& k, double rel_tol = 1e-6);

// OpenCV's Gaussian kernel size from sigma: round(sigma · (u8 ? 3 : 4) · 2 + 1) | 1.
int gaussian_ksize(double sigma, Depth depth);

// The 1D Gaussian of getGaussianKernel (OpenCV 4): ksize odd ≥ 1; sigma ≤ 0 means
// sigma = 0.3 · ((ksize - 1) · 0.5 - 1) + 0.8, and for ksize 1, 3, 5, 7, 9 OpenCV 4's fixed
// tables (9 included, as cv::getGaussianKernel in 4.6 shows). Weights sum to 1; computed in double.
std::vector<double> gaussian_kernel(int ksize, double sigma);

// The Q8 fixed-point Gaussian (weights · 256, summing to 256) that OpenCV 4 uses for u8 images:
// weights rounded one by one from the outside in with error diffusion, the centre takes the rest.
std::vector<int> gaussian_kernel_q8(int ksize, double sigma);

// Derivative kernels of Sobel (getDerivKernels): the row kernel takes the dx-th derivative,
// the column kernel the dy-th, both of size ksize (1, 3, 5, 7; ksize 1 means 3 taps for the
// derivative direction and 1 tap for the other, as OpenCV). ksize -1 gives Scharr 3×3
// (dx + dy must be 1). normalise divides by 2^(ksize·2 - dx - dy - 2) as OpenCV.
SeparableKernel derivative_kernels(int dx, int dy, int ksize, bool normalise = false);

}  // namespace vc::imgproc
