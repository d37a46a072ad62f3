# Benchmarks are programs, never tests: each bench/<name>_bench.cpp is one executable that
# times viscomp against its peer (OpenCV, Mesa) in the same run and prints the ratio.
find_package(benchmark REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa glu)
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
list(REMOVE_ITEM benches ${CMAKE_CURRENT_SOURCE_DIR}/capi_bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/glu_tess_bench.cpp)
foreach(b ${benches})
  get_filename_component(n ${b} NAME_WE)
  add_executable(${n} ${b})
  target_include_directories(${n} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_include_directories(${n} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(${n} PRIVATE vc::vc ${OpenCV_LIBS} benchmark::benchmark PkgConfig::OSMESA)
  if(n STREQUAL "codec_bench")
    target_link_libraries(${n} PRIVATE PkgConfig::GIF)  # giflib called directly, the GIF peer
  elseif(n STREQUAL "composite_bench")
    pkg_check_modules(PIXMAN REQUIRED IMPORTED_TARGET pixman-1)
    target_link_libraries(${n} PRIVATE PkgConfig::PIXMAN)  # the compositing peer
  endif()
endforeach()

# The C API against libOSMesa: both libraries are opened with dlopen (they export the same
# names), so the bench links neither.
if(TARGET viscomp_gl)
  add_executable(capi_bench capi_bench.cpp)
  target_compile_definitions(capi_bench PRIVATE VC_CAPI_LIBRARY="$<TARGET_FILE:viscomp_gl>")
  target_link_libraries(capi_bench PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(capi_bench viscomp_gl)
  add_executable(glu_tess_bench glu_tess_bench.cpp)
  target_compile_definitions(glu_tess_bench PRIVATE VC_CAPI_LIBRARY="$<TARGET_FILE:viscomp_gl>")
  target_link_libraries(glu_tess_bench PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(glu_tess_bench viscomp_gl)
endif()
