// Undistortion maps, cv::undistort and cv::getOptimalNewCameraMatrix (undistort_map.hpp).
#include "vc/calib/undistort_map.hpp"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <vector>

#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"

namespace vc::calib {

namespace {

// cv::saturate_cast<int>(double): round half to even, saturated (NaN -> INT_MIN as x86).
int round_sat(double v) {
  if (!(v == v)) return INT_MIN;
  if (v >= 2147483647.0) return INT_MAX;
  if (v <= -2147483648.0) return INT_MIN;
  return int(std::nearbyint(v));
}

math::Mat3d inverse3(const math::Mat3d& m, const char* op) {
  const double det = math::determinant(m);
  check_arg(std::isfinite(det) && det != 0, op, "new_camera", "K' R is singular");
  return math::inverse(m);
}

UndistortMap allocate_map(Size2 size, MapType type) {
  UndistortMap m;
  m.type = type;
  if (type == MapType::Float) {
    m.map_x = Image<f32>(size.width, size.height, 1);
    m.map_y = Image<f32>(size.width, size.height, 1);
  } else {
    m.map_xy = Image<s16>(size.width, size.height, 2);
    m.map_frac = Image<u16>(size.width, size.height, 1);
  }
  return m;
}

// Position (u, v) into pixel j of row i of the map, in its type (OpenCV's rounding and
// saturation for the fixed-point one).
void store(UndistortMap& m, Index i, Index j, double u, double v) {
  if (m.type == MapType::Float) {
    m.map_x.row(i)[j] = f32(u);
    m.map_y.row(i)[j] = f32(v);
    return;
  }
  const int iu = round_sat(u * imgproc::kInterTabSize);
  const int iv = round_sat(v * imgproc::kInterTabSize);
  m.map_xy.row(i)[2 * j] = s16(std::clamp(iu >> imgproc::kInterBits, -32768, 32767));
  m.map_xy.row(i)[2 * j + 1] = s16(std::clamp(iv >> imgproc::kInterBits, -32768, 32767));
  m.map_frac.row(i)[j] = u16((iv & (imgproc::kInterTabSize - 1)) * imgproc::kInterTabSize +
                             (iu & (imgproc::kInterTabSize - 1)));
}

void check_size(Size2 s, const char* op, const char* arg) {
  check_arg(s.width >= 1 && s.height >= 1 && s.width <= 32767 && s.height <= 32767, op, arg,
            "width and height must be in 1..32767");
}

}  // namespace

UndistortMap init_undistort_rectify_map(const Intrinsics& k, const Distortion& d,
                                        const std::optional<math::Mat3d>& r,
                                        const std::optional<Intrinsics>& new_camera, Size2 size,
                                        MapType type) {
  constexpr const char* op = "init_undistort_rectify_map";
  check_intrinsics(k, op);
  check_size(size, op, "size");
  Intrinsics kn = k;
  if (new_camera) {
    kn = *new_camera;
    check_intrinsics(kn, op);
  } else {
    kn.cx = double(size.width - 1) * 0.5;
    kn.cy = double(size.height - 1) * 0.5;
  }
  math::Mat3d rot = math::Mat3d::identity();
  if (r) {
    rot = *r;
    for (int i = 0; i < 9; ++i)
      check_arg(std::isfinite(rot.data()[i]), op, "r", "has a non-finite entry");
  }
  const math::Mat3d ir = inverse3(kn.matrix() * rot, op);
  UndistortMap m = allocate_map(size, type);
  const double u0 = k.cx, v0 = k.cy, fx = k.fx, fy = k.fy;
  const double k1 = d[0], k2 = d[1], p1 = d[2], p2 = d[3], k3 = d[4], k4 = d[5], k5 = d[6],
               k6 = d[7], s1 = d[8], s2 = d[9], s3 = d[10], s4 = d[11];
  const double i00 = ir(0, 0), i01 = ir(0, 1), i02 = ir(0, 2), i10 = ir(1, 0), i11 = ir(1, 1),
               i12 = ir(1, 2), i20 = ir(2, 0), i21 = ir(2, 1), i22 = ir(2, 2);
  parallel_rows(size.height, size.width, [&](Index y0, Index y1) {
    for (Index i = y0; i < y1; ++i) {
      double X = double(i) * i01 + i02, Y = double(i) * i11 + i12, W = double(i) * i21 + i22;
      for (Index j = 0; j < size.width; ++j, X += i00, Y += i10, W += i20) {
        const double w = 1. / W, x = X * w, y = Y * w;
        const double x2 = x * x, y2 = y * y, r2 = x2 + y2, xy2 = 2 * x * y;
        const double kr =
            (1 + ((k3 * r2 + k2) * r2 + k1) * r2) / (1 + ((k6 * r2 + k5) * r2 + k4) * r2);
        const double xd = x * kr + p1 * xy2 + p2 * (r2 + 2 * x2) + s1 * r2 + s2 * r2 * r2;
        const double yd = y * kr + p1 * (r2 + 2 * y2) + p2 * xy2 + s3 * r2 + s4 * r2 * r2;
        const double u = fx * xd + u0, v = fy * yd + v0;
        store(m, i, j, u, v);
      }
    }
  });
  return m;
}

UndistortMap init_distort_map(const Intrinsics& k, const Distortion& d,
                              const std::optional<Intrinsics>& ideal, Size2 size, MapType type) {
  constexpr const char* op = "init_distort_map";
  check_intrinsics(k, op);
  check_size(size, op, "size");
  const Intrinsics p = ideal ? *ideal : k;
  check_intrinsics(p, op);
  UndistortMap m = allocate_map(size, type);
  constexpr double kTolerance = 1e-4;
  UndistortPointsOptions uo;
  uo.criteria = {50, kTolerance};
  uo.p = p.matrix();
  parallel_rows(size.height, size.width * 64, [&](Index y0, Index y1) {
    std::vector<math::Vec2d> row(static_cast<std::size_t>(size.width));
    for (Index i = y0; i < y1; ++i) {
      for (Index j = 0; j < size.width; ++j) row[std::size_t(j)] = {double(j), double(i)};
      const auto ideal_px = undistort_points(row, k, d, uo);
      // Checked through the ideal camera back to the lens's pixels.
      std::vector<math::Vec2d> norm(ideal_px.size());
      for (std::size_t j = 0; j < norm.size(); ++j) norm[j] = to_normalised(p, ideal_px[j]);
      for (Index j = 0; j < size.width; ++j) {
        const math::Vec2d back = to_pixel(k, distort_normalised(d, norm[std::size_t(j)]));
        const bool ok = std::hypot(back.x - double(j), back.y - double(i)) <= 2 * kTolerance;
        // Unconverged: far outside any source (the border value is drawn).
        const double u = ok ? ideal_px[std::size_t(j)].x : -1e6;
        const double v = ok ? ideal_px[std::size_t(j)].y : -1e6;
        store(m, i, j, u, v);
      }
    }
  });
  return m;
}

template <class T>
Image<T> apply_map(ImageView<const T> src, const UndistortMap& map,
                   const imgproc::RemapOptions& options) {
  if (map.type == MapType::Float)
    return imgproc::remap<T>(src, map.map_x.cview(), map.map_y.cview(), options);
  return imgproc::remap<T>(src, map.map_xy.cview(), map.map_frac.cview(), options);
}

template <class T>
Image<T> undistort(ImageView<const T> src, const Intrinsics& k, const Distortion& d,
                   const std::optional<Intrinsics>& new_camera) {
  check_arg(!src.empty(), "undistort", "src", "is empty");
  const UndistortMap map = init_undistort_rectify_map(
      k, d, std::nullopt, new_camera ? *new_camera : k, src.size(), MapType::Fixed);
  return apply_map<T>(src, map);
}

OptimalCamera get_optimal_new_camera_matrix(const Intrinsics& k, const Distortion& d,
                                            Size2 image_size, double alpha, Size2 new_size,
                                            bool centre) {
  constexpr const char* op = "get_optimal_new_camera_matrix";
  check_intrinsics(k, op);
  check_size(image_size, op, "image_size");
  check_arg(std::isfinite(alpha), op, "alpha", "must be finite (0..1)");
  if (new_size.width * new_size.height == 0) new_size = image_size;
  check_size(new_size, op, "new_size");
  // The inner (inscribed) and outer rectangles of the undistorted image border, sampled at a
  // 9 × 9 grid (only the border points matter), in the coordinates of `p`. As OpenCV 4.6 the
  // grid spans 0..w and 0..h (not w - 1: one pixel past the last centre) and the points and
  // rectangles are floats; the camera it gives then matches OpenCV's to the last bit.
  struct Rects {
    float ix, iy, iw, ih, ox, oy, ow, oh;
  };
  auto rectangles = [&](const std::optional<math::Mat3d>& p) {
    constexpr int n = 9;
    std::vector<math::Vec2d> pts;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        pts.push_back({double(float(x) * float(image_size.width) / float(n - 1)),
                       double(float(y) * float(image_size.height) / float(n - 1))});
    UndistortPointsOptions uo;
    uo.p = p;
    const auto und = undistort_points(pts, k, d, uo);
    float ix0 = -FLT_MAX, ix1 = FLT_MAX, iy0 = -FLT_MAX, iy1 = FLT_MAX;
    float ox0 = FLT_MAX, ox1 = -FLT_MAX, oy0 = FLT_MAX, oy1 = -FLT_MAX;
    for (int y = 0, i = 0; y < n; ++y)
      for (int x = 0; x < n; ++x, ++i) {
        const float qx = float(und[std::size_t(i)].x), qy = float(und[std::size_t(i)].y);
        ox0 = std::min(ox0, qx);
        ox1 = std::max(ox1, qx);
        oy0 = std::min(oy0, qy);
        oy1 = std::max(oy1, qy);
        if (x == 0) ix0 = std::max(ix0, qx);
        if (x == n - 1) ix1 = std::min(ix1, qx);
        if (y == 0) iy0 = std::max(iy0, qy);
        if (y == n - 1) iy1 = std::min(iy1, qy);
      }
    return Rects{ix0, iy0, ix1 - ix0, iy1 - iy0, ox0, oy0, ox1 - ox0, oy1 - oy0};
  };
  auto clip = [&](Rect r) {
    const Index x0 = std::max<Index>(r.x, 0), y0 = std::max<Index>(r.y, 0);
    const Index x1 = std::min<Index>(r.x + r.width, new_size.width);
    const Index y1 = std::min<Index>(r.y + r.height, new_size.height);
    if (x1 <= x0 || y1 <= y0) return Rect{};
    return Rect{x0, y0, x1 - x0, y1 - y0};
  };
  OptimalCamera out;
  out.camera = k;
  Intrinsics& m = out.camera;
  if (centre) {
    const double cx0 = k.cx, cy0 = k.cy;
    const double cx = double(new_size.width - 1) * 0.5, cy = double(new_size.height - 1) * 0.5;
    const Rects r = rectangles(k.matrix());
    const double s0 = std::max(
        {cx / (cx0 - r.ix), cy / (cy0 - r.iy), cx / (r.ix + r.iw - cx0), cy / (r.iy + r.ih - cy0)});
    const double s1 = std::min(
        {cx / (cx0 - r.ox), cy / (cy0 - r.oy), cx / (r.ox + r.ow - cx0), cy / (r.oy + r.oh - cy0)});
    const double s = s0 * (1 - alpha) + s1 * alpha;
    m.fx *= s;
    m.fy *= s;
    m.cx = cx;
    m.cy = cy;
    const float ix = float((r.ix - cx0) * s + cx), iy = float((r.iy - cy0) * s + cy);
    const float iw = float(r.iw * s), ih = float(r.ih * s);
    out.valid = clip(
        {Index(std::ceil(ix)), Index(std::ceil(iy)), Index(std::floor(iw)), Index(std::floor(ih))});
  } else {
    const Rects r = rectangles(std::nullopt);
    const double fx0 = double(new_size.width - 1) / r.iw, fy0 = double(new_size.height - 1) / r.ih;
    const double cx0 = -fx0 * r.ix, cy0 = -fy0 * r.iy;
    const double fx1 = double(new_size.width - 1) / r.ow, fy1 = double(new_size.height - 1) / r.oh;
    const double cx1 = -fx1 * r.ox, cy1 = -fy1 * r.oy;
    m.fx = fx0 * (1 - alpha) + fx1 * alpha;
    m.fy = fy0 * (1 - alpha) + fy1 * alpha;
    m.cx = cx0 * (1 - alpha) + cx1 * alpha;
    m.cy = cy0 * (1 - alpha) + cy1 * alpha;
    m.skew = 0;
    const Rects v = rectangles(m.matrix());
    out.valid = clip({round_sat(v.ix), round_sat(v.iy), round_sat(v.iw), round_sat(v.ih)});
  }
  check_arg(std::isfinite(m.fx) && std::isfinite(m.fy) && m.fx > 0 && m.fy > 0, op, "distortion",
            "folds the image border: no camera maps it into the output");
  return out;
}

#define VC_INSTANTIATE_UNDISTORT(T)                                                        \
  template Image<T> apply_map<T>(ImageView<const T>, const UndistortMap&,                  \
                                 const imgproc::RemapOptions&);                            \
  template Image<T> undistort<T>(ImageView<const T>, const Intrinsics&, const Distortion&, \
                                 const std::optional<Intrinsics>&);
VC_INSTANTIATE_UNDISTORT(u8)
VC_INSTANTIATE_UNDISTORT(u16)
VC_INSTANTIATE_UNDISTORT(f32)

}  // namespace vc::calib
