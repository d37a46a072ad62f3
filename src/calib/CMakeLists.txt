# nlohmann_json is header-only and used only inside camera_file.cpp: not part of the installed
# interface.
vc_module(calib PUBLIC vc::imgproc vc::io vc::math vc::core
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
