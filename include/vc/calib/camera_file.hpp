#pragma once
// Camera files: a calibrated camera as JSON, what `viscomp calibrate` writes and `viscomp
// undistort`, `distort` and `pose` read:
//
//   { "camera_matrix": [fx, s, cx, 0, fy, cy, 0, 0, 1],     (row by row, as OpenCV's K)
//     "distortion": [k1, k2, p1, p2, k3, ...],               (0, 4, 5, 8 or 12 numbers)
//     "image_size": [width, height],
//     "rms": 0.21,                                           (optional: the calibration's)
//     "views": [{"file": "a.png", "found": true, "rms": 0.19}, ...] }     (optional)
//
// camera_matrix and distortion are required; image_size is required too (the camera is the
// camera of images of that size). Unknown keys are errors (they are typos).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vc/calib/distortion.hpp"
#include "vc/calib/intrinsics.hpp"
#include "vc/core/image.hpp"

namespace vc::calib {

struct CameraView {
  std::string file;
  bool found = false;
  std::optional<double> rms;  // when found
};

struct CameraFile {
  Intrinsics camera;
  Distortion distortion;
  Size2 image_size;
  std::optional<double> rms;
  std::vector<CameraView> views;
};

// Parses camera JSON; `name` names it in messages. Errors are vc::Error (BadFormat) naming
// the file and the key: invalid JSON, a missing or unknown key, a non-finite or wrong-sized
// number list, a camera matrix that is not [fx s cx; 0 fy cy; 0 0 1] with fx, fy > 0.
CameraFile parse_camera(std::string_view text, const std::string& name);
// read_file + parse_camera ("-": stdin); at most 16 MB.
CameraFile read_camera(const std::string& path);
// The JSON text (numbers with 17 significant digits: a file read back is the same camera).
std::string format_camera(const CameraFile& camera);
// Written atomically.
void write_camera(const std::string& path, const CameraFile& camera);

}  // namespace vc::calib
