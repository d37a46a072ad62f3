# libFuzzer targets, one per decoder and one for EXIF blocks (configure with the `fuzz` preset: clang, VC_FUZZ=ON).
# The image library is built with coverage instrumentation and ASan so that the fuzzer sees
# its branches and its memory errors; the system codec libraries are not instrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VC_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()

foreach(lib vc_core vc_io)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
endforeach()

foreach(format png jpeg pnm bmp tiff gif webp exr ico)
  add_executable(fuzz_${format} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_decoder.cpp)
  string(SUBSTRING ${format} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${format} 1 -1 rest)
  target_compile_definitions(fuzz_${format} PRIVATE VC_FUZZ_FORMAT=${first}${rest})
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address)
  target_link_libraries(fuzz_${format} PRIVATE vc::io)
endforeach()

# The study codecs' streams (viscomp compress --decode).
add_executable(fuzz_study ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_study.cpp)
target_compile_options(fuzz_study PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
target_link_options(fuzz_study PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_study PRIVATE vc::io)

# EXIF blocks (libexif and our reading of its tags).
add_executable(fuzz_exif ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_exif.cpp)
target_compile_options(fuzz_exif PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
target_link_options(fuzz_exif PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_exif PRIVATE vc::io)

# Mesh readers: fuzz_obj, fuzz_ply, fuzz_stl, fuzz_off and the material libraries, fuzz_mtl.
target_compile_options(vc_mesh PRIVATE -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
set(vc_mesh_fuzz_index 0)
foreach(format obj ply stl off mtl)
  add_executable(fuzz_${format} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_mesh.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE VC_FUZZ_MESH=${vc_mesh_fuzz_index})
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address)
  target_link_libraries(fuzz_${format} PRIVATE vc::io)
  math(EXPR vc_mesh_fuzz_index "${vc_mesh_fuzz_index} + 1")
endforeach()

# Scene files: the JSON reader and the mesh objects it makes (scene_file.cpp, mesh_object.cpp;
# not the renderer, so that the gl layer need not be built with clang here).
target_compile_options(vc_shapes PRIVATE -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
add_executable(fuzz_scene ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_scene.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/scene_file.cpp ${PROJECT_SOURCE_DIR}/src/scene/mesh_object.cpp)
target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_scene PRIVATE vc::io vc::shapes vc::pipeline nlohmann_json::nlohmann_json)

# Text: put_text and text_size on arbitrary bytes (the UTF-8 decoder, the font tables).
target_compile_options(vc_raster PRIVATE -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
add_executable(fuzz_text ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_text.cpp)
target_compile_options(fuzz_text PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
target_link_options(fuzz_text PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_text PRIVATE vc::raster)

# Structuring-element text (viscomp morph --shape FILE): the parser's source alone, so that the
# SIMD kernels of vc_imgproc need not be built with the fuzzer's instrumentation.
add_executable(fuzz_element ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_element.cpp
  ${PROJECT_SOURCE_DIR}/src/imgproc/morphology/structuring_element.cpp)
target_include_directories(fuzz_element PRIVATE ${PROJECT_SOURCE_DIR}/src/imgproc ${PROJECT_SOURCE_DIR}/src)
target_compile_options(fuzz_element PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
target_link_options(fuzz_element PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_element PRIVATE vc::core vc::raster)
# Camera files (JSON): the reader and the writer's round trip. Built from the three files it
# needs, so that the image-processing library (calib's dependency) need not be built here.
add_executable(fuzz_camera ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_camera.cpp
  ${PROJECT_SOURCE_DIR}/src/calib/camera_file.cpp ${PROJECT_SOURCE_DIR}/src/calib/intrinsics.cpp
  ${PROJECT_SOURCE_DIR}/src/calib/distortion.cpp)
target_compile_options(fuzz_camera PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
target_link_options(fuzz_camera PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_camera PRIVATE vc::io nlohmann_json::nlohmann_json)
# GLUT events files: the parser alone (events_file.cpp, not the GLUT state).
add_executable(fuzz_events ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_events.cpp
  ${PROJECT_SOURCE_DIR}/src/app/events_file.cpp)
target_compile_options(fuzz_events PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
target_link_options(fuzz_events PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_events PRIVATE vc::core)
