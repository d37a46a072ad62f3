#pragma once
// Removing lens distortion from images: the undistortion map (cv::initUndistortRectifyMap),
// its application through vc::imgproc::remap, cv::undistort, and the choice of the new
// camera (cv::getOptimalNewCameraMatrix).
//
// The map is backward: for each pixel (u, v) of the undistorted output, the position in the
// distorted source that it samples. With the output camera K' and rectification R:
//   (x, y, w)ᵀ = (K' R)⁻¹ (u, v, 1)ᵀ;  (x'', y'') = distort_normalised(d, (x/w, y/w));
//   map(u, v) = (fx x'' + cx, fy y'' + cy)            (fx, fy, cx, cy of the source's K)
// computed in double per pixel as OpenCV does (the column step added to the row start).

#include <optional>

#include "vc/calib/distortion.hpp"
#include "vc/calib/intrinsics.hpp"
#include "vc/core/image.hpp"
#include "vc/imgproc/remap.hpp"
#include "vc/math/mat.hpp"

namespace vc::calib {

enum class MapType {
  Float,  // two f32 maps (CV_32FC1): the source x and y
  Fixed,  // OpenCV's fixed point (CV_16SC2 + CV_16UC1): integer x, y and the 1/32 fraction
};

struct UndistortMap {
  MapType type = MapType::Float;
  Image<f32> map_x, map_y;  // Float
  Image<s16> map_xy;        // Fixed: 2 channels, x then y (cvRound(32 u) >> 5)
  Image<u16> map_frac;      // Fixed: (cvRound(32 v) & 31) · 32 + (cvRound(32 u) & 31)
  Size2 size() const { return type == MapType::Float ? map_x.size() : map_xy.size(); }
};

// cv::initUndistortRectifyMap. new_camera: the output camera K' (OpenCV's default when not
// given: K with the principal point moved to the image centre ((w-1)/2, (h-1)/2)); r: the
// rectification rotation (identity when not given). size: the maps' size, 1..32767 each way.
// As OpenCV, the skew of the source K is not used (that of K' is, through its inverse).
UndistortMap init_undistort_rectify_map(const Intrinsics& k, const Distortion& d,
                                        const std::optional<math::Mat3d>& r,
                                        const std::optional<Intrinsics>& new_camera, Size2 size,
                                        MapType type = MapType::Float);

// The inverse: the distortion map. For each pixel (u, v) of the image seen through the lens,
// the position in the ideal image of camera `ideal` (default K) that it shows: undistort_points
// of (u, v) with P = ideal, iterated until the re-distorted point is within 1e-4 px (at most
// 50 iterations). Where the iteration does not get there (a distortion that folds the image)
// the map points outside the source, so the border value is drawn. What `viscomp distort`
// applies: an ideal render through it is what the lens would see.
UndistortMap init_distort_map(const Intrinsics& k, const Distortion& d,
                              const std::optional<Intrinsics>& ideal, Size2 size,
                              MapType type = MapType::Float);

// dst = src sampled through the map (vc::imgproc::remap with the map's type).
template <class T>
Image<T> apply_map(ImageView<const T> src, const UndistortMap& map,
                   const imgproc::RemapOptions& options = {});

// cv::undistort: the image as the output camera new_camera (default: K itself) would see it
// without the lens, same size, bilinear, Constant border 0 — through the fixed-point map, as
// OpenCV, so the pixels are cv::undistort's. u8, u16, f32; 1..4 channels.
template <class T>
Image<T> undistort(ImageView<const T> src, const Intrinsics& k, const Distortion& d,
                   const std::optional<Intrinsics>& new_camera = std::nullopt);

struct OptimalCamera {
  Intrinsics camera;
  Rect valid;  // the region of the undistorted image where every pixel comes from the source
};

// cv::getOptimalNewCameraMatrix: the output camera for undistorting an image of image_size
// into one of new_size (default image_size). alpha 0 keeps only valid pixels (the inner
// rectangle of the undistorted border fills the output); alpha 1 keeps every source pixel
// (the outer rectangle fits), black corners included; in between, linear. The border is
// sampled at 9 points per side and undistorted with undistort_points' default criteria (as
// OpenCV). centre_principal_point puts the principal point at the output's centre and scales
// fx, fy by one factor.
OptimalCamera get_optimal_new_camera_matrix(const Intrinsics& k, const Distortion& d,
                                            Size2 image_size, double alpha, Size2 new_size = {},
                                            bool centre_principal_point = false);

}  // namespace vc::calib
