// viscomp distort IN OUT --camera camera.json [--interp …]
// Applies a camera file's lens to an ideal image: what that camera would have seen.
#include "imgproc1_cli.hpp"
#include "vc/calib/camera_file.hpp"
#include "vc/calib/undistort_map.hpp"

namespace vc::cli::cmd_distort {
namespace {
struct Options : ip1::IoOptions {
  std::string camera, interp = "linear";
};
const bool registered = register_command(
    {"distort", Chapter::Cameras,
     "Apply a calibrated lens's distortion to an ideal image (the inverse of undistort)",
     "viscomp distort render.png seen.png --camera camera.json", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--camera", o->camera, "Camera file (JSON, as viscomp calibrate writes)")
           ->required();
       app.add_option("--interp", o->interp, "nearest, linear (default), cubic, lanczos");
       return [o] {
         const calib::CameraFile cam = calib::read_camera(o->camera);
         imgproc::RemapOptions ro;
         ro.interp = ip1::parse_interp_option(o->interp);
         if (ro.interp == imgproc::Interpolation::Area)
           throw UsageError("--interp area is for resize only");
         ip1::run_image_command("distort", *o, [&](const AnyImage& img) {
           const Size2 size{img.width(), img.height()};
           if (!(size == cam.image_size))
             throw Error(ErrorCode::InvalidArgument, "distort", "IN",
                         "the image is " + std::to_string(size.width) + "x" +
                             std::to_string(size.height) + ", the camera is for " +
                             std::to_string(cam.image_size.width) + "x" +
                             std::to_string(cam.image_size.height) + " images");
           const auto map = calib::init_distort_map(cam.camera, cam.distortion, std::nullopt, size,
                                                    calib::MapType::Fixed);
           return ip1::apply_typed("distort", img, [&](auto view) {
             using T = typename decltype(view)::element_type;
             return calib::apply_map<T>(view, map, ro);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_distort
