# libFuzzer targets, one per decoder (configure with the `fuzz` preset: clang, VC_FUZZ=ON).
# The image library is built with coverage instrumentation and ASan so that the fuzzer sees
# its branches and its memory errors; the system codec libraries are not instrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VC_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()

foreach(lib vc_core vc_io)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
endforeach()

foreach(format png jpeg pnm bmp)
  add_executable(fuzz_${format} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_decoder.cpp)
  string(SUBSTRING ${format} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${format} 1 -1 rest)
  target_compile_definitions(fuzz_${format} PRIVATE VC_FUZZ_FORMAT=${first}${rest})
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address)
  target_link_libraries(fuzz_${format} PRIVATE vc::io)
endforeach()

# Mesh readers (the mesh engineer's): fuzz_obj, fuzz_ply, fuzz_stl.
target_compile_options(vc_mesh PRIVATE -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
set(vc_mesh_fuzz_index 0)
foreach(format obj ply stl)
  add_executable(fuzz_${format} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_mesh.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE VC_FUZZ_MESH=${vc_mesh_fuzz_index})
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address)
  target_link_libraries(fuzz_${format} PRIVATE vc::io)
  math(EXPR vc_mesh_fuzz_index "${vc_mesh_fuzz_index} + 1")
endforeach()

# Scene files: the JSON reader alone (scene_file.cpp, not the renderer, so that the gl layer
# need not be built with clang here).
target_compile_options(vc_shapes PRIVATE -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
add_executable(fuzz_scene ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_scene.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/scene_file.cpp)
target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_scene PRIVATE vc::io vc::shapes nlohmann_json::nlohmann_json)

# Text: put_text and text_size on arbitrary bytes (the UTF-8 decoder, the font tables).
target_compile_options(vc_raster PRIVATE -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
add_executable(fuzz_text ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_text.cpp)
target_compile_options(fuzz_text PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
target_link_options(fuzz_text PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_text PRIVATE vc::raster)

# GLUT events files: the parser alone (events_file.cpp, not the GLUT state).
add_executable(fuzz_events ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_events.cpp
  ${PROJECT_SOURCE_DIR}/src/app/events_file.cpp)
target_compile_options(fuzz_events PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
target_link_options(fuzz_events PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_events PRIVATE vc::core)
