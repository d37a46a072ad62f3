// Kernels: parsing, flipping, composition, rank-one separation and the standard 1D kernels.
#include "vc/imgproc/kernel.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "vc/core/error.hpp"

namespace vc::imgproc {

void check_kernel(const Kernel& k, std::string_view op) {
  check_arg(k.width > 0 && k.height > 0, op, "kernel", "must not be empty");
  check_arg(Index(k.values.size()) == k.width * k.height, op, "kernel",
            "has a different number of weights than width × height");
  check_arg(k.ax() < k.width && k.ay() < k.height, op, "kernel", "anchor is outside the kernel");
  for (float v : k.values) check_arg(std::isfinite(v), op, "kernel", "weights must be finite");
}

static std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

Kernel parse_kernel(std::string_view text) {
  constexpr Index kMaxSide = 1024;
  Kernel k;
  std::vector<float> row;
  auto fail = [](const std::string& why) { throw_invalid("parse_kernel", "text", why); };
  Index rows = 0;
  while (true) {
    const std::size_t semi = text.find(';');
    std::string_view line = text.substr(0, semi);
    row.clear();
    while (true) {
      const std::size_t comma = line.find(',');
      std::string_view tok = trim(line.substr(0, comma));
      if (tok.empty()) fail("empty weight in row " + std::to_string(rows + 1));
      if (tok.front() == '+') tok.remove_prefix(1);
      float v = 0;
      auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
      if (ec != std::errc() || p != tok.data() + tok.size() || !std::isfinite(v))
        fail("'" + std::string(tok) + "' is not a number");
      row.push_back(v);
      if (Index(row.size()) > kMaxSide) fail("more than 1024 weights in a row");
      if (comma == std::string_view::npos) break;
      line.remove_prefix(comma + 1);
    }
    if (rows == 0) k.width = Index(row.size());
    if (Index(row.size()) != k.width)
      fail("row " + std::to_string(rows + 1) + " has " + std::to_string(row.size()) +
           " weights, row 1 has " + std::to_string(k.width));
    k.values.insert(k.values.end(), row.begin(), row.end());
    if (++rows > kMaxSide) fail("more than 1024 rows");
    if (semi == std::string_view::npos) break;
    text.remove_prefix(semi + 1);
  }
  k.height = rows;
  return k;
}

Kernel flipped(const Kernel& k) {
  Kernel f(k.width, k.height, std::vector<float>(k.values.rbegin(), k.values.rend()));
  f.anchor_x = k.width - 1 - k.ax();
  f.anchor_y = k.height - 1 - k.ay();
  return f;
}

Kernel compose_kernels(const Kernel& a, const Kernel& b) {
  check_kernel(a, "compose_kernels");
  check_kernel(b, "compose_kernels");
  const Index w = a.width + b.width - 1, h = a.height + b.height - 1;
  std::vector<double> acc(std::size_t(w * h), 0.0);
  for (Index ja = 0; ja < a.height; ++ja)
    for (Index ia = 0; ia < a.width; ++ia)
      for (Index jb = 0; jb < b.height; ++jb)
        for (Index ib = 0; ib < b.width; ++ib)
          acc[std::size_t((ja + jb) * w + ia + ib)] += double(a.at(ia, ja)) * b.at(ib, jb);
  Kernel c(w, h, std::vector<float>(acc.begin(), acc.end()));
  c.anchor_x = a.ax() + b.ax();
  c.anchor_y = a.ay() + b.ay();
  return c;
}

double kernel_sum(const Kernel& k) {
  double s = 0;
  for (float v : k.values) s += v;
  return s;
}

Kernel normalised(const Kernel& k) {
  const double s = kernel_sum(k);
  check_arg(s != 0.0, "normalised", "kernel", "weights sum to zero, cannot normalise");
  Kernel n = k;
  for (float& v : n.values) v = float(v / s);
  return n;
}

Kernel outer_kernel(const std::vector<float>& x, const std::vector<float>& y) {
  Kernel k(Index(x.size()), Index(y.size()), {});
  k.values.reserve(x.size() * y.size());
  for (float yv : y)
    for (float xv : x) k.values.push_back(xv * yv);
  return k;
}

std::optional<SeparableKernel> separate_kernel(const Kernel& k, double rel_tol) {
  check_kernel(k, "separate_kernel");
  Index bi = 0, bj = 0;
  double best = 0;
  for (Index j = 0; j < k.height; ++j)
    for (Index i = 0; i < k.width; ++i)
      if (std::abs(k.at(i, j)) > best) best = std::abs(k.at(i, j)), bi = i, bj = j;
  if (best == 0) return std::nullopt;  // the zero kernel: separable, but useless to separate
  // k = x yᵀ with x = row bj / pivot and y = column bi.
  SeparableKernel s;
  const double pivot = k.at(bi, bj);
  for (Index i = 0; i < k.width; ++i) s.x.push_back(float(k.at(i, bj) / pivot));
  for (Index j = 0; j < k.height; ++j) s.y.push_back(k.at(bi, j));
  for (Index j = 0; j < k.height; ++j)
    for (Index i = 0; i < k.width; ++i)
      if (std::abs(double(s.x[i]) * s.y[j] - k.at(i, j)) > rel_tol * best) return std::nullopt;
  return s;
}

int gaussian_ksize(double sigma, Depth depth) {
  check_arg(sigma > 0 && std::isfinite(sigma), "gaussian_ksize", "sigma", "must be > 0");
  check_arg(sigma < 1e4, "gaussian_ksize", "sigma", "must be < 10000");
  const double r = sigma * (depth == Depth::U8 ? 3 : 4) * 2 + 1;
  return int(std::nearbyint(r)) | 1;
}

std::vector<double> gaussian_kernel(int ksize, double sigma) {
  check_arg(ksize > 0 && ksize % 2 == 1, "gaussian_kernel", "ksize", "must be odd and > 0");
  check_arg(ksize <= 1 << 16, "gaussian_kernel", "ksize", "must be at most 65536");
  check_arg(std::isfinite(sigma), "gaussian_kernel", "sigma", "must be finite");
  if (sigma <= 0) {
    // OpenCV's fixed tables for small kernels when sigma is derived (binomial-like weights).
    switch (ksize) {
      case 1:
        return {1.0};
      case 3:
        return {0.25, 0.5, 0.25};
      case 5:
        return {0.0625, 0.25, 0.375, 0.25, 0.0625};
      case 7:
        return {0.03125, 0.109375, 0.21875, 0.28125, 0.21875, 0.109375, 0.03125};
      case 9:  // OpenCV 4's bit-exact kernel has a table for 9 taps too
        return {0.015625,   0.05078125, 0.1171875,  0.19921875, 0.234375,
                0.19921875, 0.1171875,  0.05078125, 0.015625};
      default:
        break;
    }
    sigma = ksize * 0.15 + 0.35;  // = 0.3 · ((ksize - 1) · 0.5 - 1) + 0.8
  }
  // As OpenCV: x runs over doubled offsets 1-n, 3-n, ... so scale is -1 / (8 sigma²).
  const double scale2 = -0.125 / (sigma * sigma);
  const int half = (ksize - 1) / 2;
  std::vector<double> v(std::size_t(half) + 1);
  double sum = 0;
  for (int i = 0, x = 1 - ksize; i < half; ++i, x += 2) {
    v[std::size_t(i)] = std::exp(double(x * x) * scale2);
    sum += v[std::size_t(i)];
  }
  sum = sum * 2 + 1;
  const double mul = 1 / sum;
  std::vector<double> k(static_cast<std::size_t>(ksize));
  for (int i = 0; i < half; ++i)
    k[std::size_t(i)] = k[std::size_t(ksize - 1 - i)] = v[std::size_t(i)] * mul;
  k[std::size_t(half)] = mul;
  return k;
}

std::vector<int> gaussian_kernel_q8(int ksize, double sigma) {
  const std::vector<double> k = gaussian_kernel(ksize, sigma);
  const int half = ksize / 2;
  std::vector<int> q(static_cast<std::size_t>(ksize));
  long long sum = 0;
  double err = 0;
  for (int i = 0; i < half; ++i) {
    const double adj = k[std::size_t(i)] * 256.0 + err;
    const long long v = std::llrint(adj);  // ties to even, as cvRound
    err = adj - double(v);
    q[std::size_t(i)] = q[std::size_t(ksize - 1 - i)] = int(v);
    sum += v;
  }
  q[std::size_t(half)] = int(256 - 2 * sum);
  return q;
}

static std::vector<float> sobel_1d(int ksize, int order) {
  std::vector<int> k(static_cast<std::size_t>(ksize) + 1, 0);
  if (ksize == 1) {
    k[0] = 1;
  } else if (ksize == 3) {
    static const int t[3][3] = {{1, 2, 1}, {-1, 0, 1}, {1, -2, 1}};
    for (int i = 0; i < 3; ++i) k[std::size_t(i)] = t[order][i];
  } else {
    // (1 + z)^(ksize-1-order) · (1 - z)^order, built by repeated sums and differences.
    k[0] = 1;
    for (int i = 0; i < ksize - order - 1; ++i)
      for (int j = ksize; j >= 1; --j) k[std::size_t(j)] += k[std::size_t(j - 1)];
    for (int i = 0; i < order; ++i) {  // times (z - 1)
      for (int j = ksize; j >= 1; --j)
        k[std::size_t(j)] = k[std::size_t(j - 1)] - k[std::size_t(j)];
      k[0] = -k[0];
    }
  }
  return std::vector<float>(k.begin(), k.begin() + ksize);
}

SeparableKernel derivative_kernels(int dx, int dy, int ksize, bool normalise) {
  const char* op = "derivative_kernels";
  check_arg(dx >= 0 && dy >= 0 && dx + dy > 0, op, "dx, dy", "must be >= 0 with dx + dy > 0");
  SeparableKernel s;
  if (ksize == -1) {  // Scharr
    check_arg(dx + dy == 1, op, "dx, dy", "Scharr needs dx + dy == 1");
    auto scharr = [&](int order) {
      std::vector<float> k =
          order == 0 ? std::vector<float>{3, 10, 3} : std::vector<float>{-1, 0, 1};
      if (normalise && order == 0)
        for (float& v : k) v /= 32.f;  // as OpenCV (getScharrKernels)
      return k;
    };
    s.x = scharr(dx);
    s.y = scharr(dy);
    return s;
  }
  check_arg(ksize == 1 || ksize == 3 || ksize == 5 || ksize == 7, op, "ksize",
            "must be 1, 3, 5 or 7 (or -1 for Scharr)");
  const int kx = ksize == 1 && dx > 0 ? 3 : ksize, ky = ksize == 1 && dy > 0 ? 3 : ksize;
  check_arg(dx < kx && dy < ky, op, "dx, dy", "derivative order must be smaller than ksize");
  s.x = sobel_1d(kx, dx);
  s.y = sobel_1d(ky, dy);
  if (normalise) {
    for (float& v : s.x) v /= float(1 << (kx - dx - 1));
    for (float& v : s.y) v /= float(1 << (ky - dy - 1));
  }
  return s;
}

}  // namespace vc::imgproc
