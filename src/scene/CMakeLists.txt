# nlohmann_json is header-only and used only inside scene_file.cpp: not part of the
# installed interface.
vc_module(scene PUBLIC vc::gl vc::glu vc::shapes vc::io vc::mesh
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
