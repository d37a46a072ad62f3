# GLUT's semantics once (glut_*.cpp), with a headless backend and an SDL2 window backend.
vc_module(app PUBLIC vc::gl vc::shapes vc::raster vc::io PRIVATE SDL2::SDL2)
