// RealFft2d: the real 2D transform of fft_real2d.hpp on the batched column kernels.
#include "fft_real2d.hpp"

#include <cmath>
#include <numbers>

#include "fft_kernels.hpp"
#include "vc/core/error.hpp"

namespace vc::imgproc::detail {

namespace {
Index round_up8(Index v) {
  return (v + 7) / 8 * 8;
}
}  // namespace

RealFft2d::RealFft2d(Index n) : n_(n) {
  check_arg(n >= 16 && n <= 4096 && (n & (n - 1)) == 0, "RealFft2d", "n",
            "must be a power of two in [16, 4096]");
  // Row strides off a power of two (by one cache line), so that the rows a butterfly pairs
  // (a power of two apart) do not all fall into the same cache sets.
  zs_ = n / 2 + 8;
  gs_ = round_up8(n / 2 + 1) + 8;
  tw_re_.resize(std::size_t(n / 2));
  tw_im_.resize(std::size_t(n / 2));
  for (Index k = 0; k < n / 2; ++k) {
    const double a = 2 * std::numbers::pi * double(k) / double(n);
    tw_re_[std::size_t(k)] = std::cos(a);
    tw_im_[std::size_t(k)] = -std::sin(a);
  }
  pos_.resize(std::size_t(n));
  Index bits = 0;
  while ((Index(1) << bits) < n) ++bits;
  for (Index k = 0; k < n; ++k) {
    Index r = 0;
    for (Index b = 0; b < bits; ++b) r |= ((k >> b) & 1) << (bits - 1 - b);
    pos_[std::size_t(k)] = r;
  }
}

RealFft2d::Work RealFft2d::make_work() const {
  Work w;
  w.z_re.assign(std::size_t(n_ * zs_), 0.0);
  w.z_im.assign(std::size_t(n_ * zs_), 0.0);
  w.g_re.assign(std::size_t(n_ * gs_), 0.0);
  w.g_im.assign(std::size_t(n_ * gs_), 0.0);
  return w;
}

void RealFft2d::clear_rows(Work& w, Index v0, Index v1) const {
  for (Index v = v0; v < v1; ++v)
    for (Index i = 0; i < n_ / 2; ++i) {
      w.z_re[std::size_t(v * zs_ + i)] = 0;
      w.z_im[std::size_t(v * zs_ + i)] = 0;
    }
}

void RealFft2d::forward(Work& w) const {
  const Index n = n_, half = n / 2;
  fft_columns_forward(w.z_re.data(), w.z_im.data(), zs_, n, half, tw_re_.data(), tw_im_.data());
  // Split each complex column u' into its two real columns 2u' and 2u' + 1 (times 2), for
  // kv in [0, n/2]; g is transposed (row u, column kv) for the transforms along u.
  for (Index kv = 0; kv <= half; ++kv) {
    const Index p = pos_[std::size_t(kv)], q = pos_[std::size_t((n - kv) & (n - 1))];
    const double *pr = w.z_re.data() + p * zs_, *pi = w.z_im.data() + p * zs_;
    const double *qr = w.z_re.data() + q * zs_, *qi = w.z_im.data() + q * zs_;
    double *gr = w.g_re.data() + kv, *gi = w.g_im.data() + kv;
    for (Index u = 0; u < half; ++u) {
      // A = Z[k] + conj Z[−k], B = −i (Z[k] − conj Z[−k]).
      gr[2 * u * gs_] = pr[u] + qr[u];
      gi[2 * u * gs_] = pi[u] - qi[u];
      gr[(2 * u + 1) * gs_] = pi[u] + qi[u];
      gi[(2 * u + 1) * gs_] = qr[u] - pr[u];
    }
  }
  fft_columns_forward(w.g_re.data(), w.g_im.data(), gs_, n, round_up8(half + 1), tw_re_.data(),
                      tw_im_.data());
}

void RealFft2d::multiply(Work& w, const std::vector<double>& s_re,
                         const std::vector<double>& s_im) const {
  const Index cols = round_up8(n_ / 2 + 1);
  for (Index r = 0; r < n_; ++r) {
    double *gr = w.g_re.data() + r * gs_, *gi = w.g_im.data() + r * gs_;
    const double *sr = s_re.data() + r * gs_, *si = s_im.data() + r * gs_;
    for (Index k = 0; k < cols; ++k) {
      const double a = gr[k], b = gi[k];
      gr[k] = a * sr[k] - b * si[k];
      gi[k] = a * si[k] + b * sr[k];
    }
  }
}

void RealFft2d::inverse(Work& w, Index cols) const {
  const Index n = n_, half = n / 2;
  const Index zw = std::min(half, round_up8((cols + 1) / 2));
  fft_columns_inverse(w.g_re.data(), w.g_im.data(), gs_, n, round_up8(half + 1), tw_re_.data(),
                      tw_im_.data());
  // Join the spectra of real columns 2u' and 2u' + 1 into complex column u':
  // Z[k] = A[k] + i B[k] and Z[−k] = conj A[k] + i conj B[k], in bit-reversed rows.
  for (Index kv = 0; kv <= half; ++kv) {
    const Index p = pos_[std::size_t(kv)], q = pos_[std::size_t((n - kv) & (n - 1))];
    double *pr = w.z_re.data() + p * zs_, *pi = w.z_im.data() + p * zs_;
    double *qr = w.z_re.data() + q * zs_, *qi = w.z_im.data() + q * zs_;
    const double *gr = w.g_re.data() + kv, *gi = w.g_im.data() + kv;
    for (Index u = 0; u < zw; ++u) {
      const double ar = gr[2 * u * gs_], ai = gi[2 * u * gs_];
      const double br = gr[(2 * u + 1) * gs_], bi = gi[(2 * u + 1) * gs_];
      if (q != p) {
        qr[u] = ar + bi;
        qi[u] = br - ai;
      }
      pr[u] = ar - bi;
      pi[u] = ai + br;
    }
  }
  fft_columns_inverse(w.z_re.data(), w.z_im.data(), zs_, n, zw, tw_re_.data(), tw_im_.data());
}

void RealFft2d::add_row(const Work& w, Index v, double scale, double* dst, Index count) const {
  const double *re = w.z_re.data() + v * zs_, *im = w.z_im.data() + v * zs_;
  Index u = 0;
  for (; u + 1 < count; u += 2) {
    dst[u] += re[u / 2] * scale;
    dst[u + 1] += im[u / 2] * scale;
  }
  if (u < count) dst[u] += re[u / 2] * scale;
}

void RealFft2d::spectrum(const Work& w, std::vector<double>& re, std::vector<double>& im) const {
  re = w.g_re;
  im = w.g_im;
}

}  // namespace vc::imgproc::detail
