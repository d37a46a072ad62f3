// viscomp undistort IN OUT --camera camera.json [--alpha A] [--interp …]
// Removes the lens distortion of a camera file (cv::undistort; with --alpha, the output camera
// of cv::getOptimalNewCameraMatrix).
#include <iostream>

#include "imgproc1_cli.hpp"
#include "vc/calib/camera_file.hpp"
#include "vc/calib/undistort_map.hpp"

namespace vc::cli::cmd_undistort {
namespace {
struct Options : ip1::IoOptions {
  std::string camera, interp = "linear";
  double alpha = 0;
};
const bool registered = register_command(
    {"undistort", Chapter::Cameras,
     "Remove a calibrated lens's distortion (cv::undistort; --alpha as getOptimalNewCameraMatrix)",
     "viscomp undistort photo.png flat.png --camera camera.json --alpha 0.5",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--camera", o->camera, "Camera file (JSON, as viscomp calibrate writes)")
           ->required();
       auto* alpha = app.add_option(
           "--alpha", o->alpha,
           "0: only valid pixels, 1: every source pixel (default: keep the camera matrix)");
       app.add_option("--interp", o->interp, "nearest, linear (default), cubic, lanczos");
       return [o, alpha] {
         const calib::CameraFile cam = calib::read_camera(o->camera);
         imgproc::RemapOptions ro;
         ro.interp = ip1::parse_interp_option(o->interp);
         if (ro.interp == imgproc::Interpolation::Area)
           throw UsageError("--interp area is for resize only");
         const bool use_alpha = alpha->count() > 0;
         if (use_alpha && !(o->alpha >= 0 && o->alpha <= 1))
           throw UsageError("--alpha must be in 0..1");
         ip1::run_image_command("undistort", *o, [&](const AnyImage& img) {
           const Size2 size{img.width(), img.height()};
           if (!(size == cam.image_size))
             throw Error(ErrorCode::InvalidArgument, "undistort", "IN",
                         "the image is " + std::to_string(size.width) + "x" +
                             std::to_string(size.height) + ", the camera is for " +
                             std::to_string(cam.image_size.width) + "x" +
                             std::to_string(cam.image_size.height) + " images");
           calib::Intrinsics out = cam.camera;
           if (use_alpha) {
             const auto opt =
                 calib::get_optimal_new_camera_matrix(cam.camera, cam.distortion, size, o->alpha);
             out = opt.camera;
             report_stream(o->out)
                 << "camera_matrix: " << out.fx << ",0," << out.cx << ",0," << out.fy << ","
                 << out.cy << ",0,0,1\nvalid: " << opt.valid.x << "," << opt.valid.y << ","
                 << opt.valid.width << "," << opt.valid.height << "\n";
           }
           const auto map = calib::init_undistort_rectify_map(
               cam.camera, cam.distortion, std::nullopt, out, size, calib::MapType::Fixed);
           return ip1::apply_typed("undistort", img, [&](auto view) {
             using T = typename decltype(view)::element_type;
             return calib::apply_map<T>(view, map, ro);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_undistort
