find_package(GTest REQUIRED)
include(GoogleTest)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(glm REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa glu)

# One test executable per module: tests/<module>/*.cpp. Oracle tests link the peer they
# compare against (OpenCV, GLM, OSMesa).
# Files whose helpers share names with another file's are batched apart: the point, colour
# and geometry tests (imgproc1_util.hpp) and the filter tests (filter_test_util.hpp) each
# define random_image; interpolation_test.cpp and osmesa_oracle_test.cpp have helpers of the
# same names as other pipeline tests.
file(GLOB imgproc1_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/imgproc/*.cpp)
foreach(f ${imgproc1_tests})
  file(STRINGS ${f} uses_imgproc1_util REGEX "imgproc1_util.hpp")
  if(uses_imgproc1_util)
    set_source_files_properties(${f} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
endforeach()
set_source_files_properties(pipeline/interpolation_test.cpp pipeline/osmesa_oracle_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
vc_test(core vc::core ${OpenCV_LIBS})
vc_test(math vc::math glm::glm)
vc_test(raster vc::raster ${OpenCV_LIBS})
vc_test(mesh vc::mesh)
vc_test(io vc::io ${OpenCV_LIBS} ZLIB::ZLIB hwy::hwy)
vc_test(imgproc vc::imgproc vc::io ${OpenCV_LIBS})
vc_test(pipeline vc::pipeline vc::io PkgConfig::OSMESA)
vc_test(gl vc::gl vc::io PkgConfig::OSMESA)
vc_test(glu vc::glu vc::io PkgConfig::OSMESA)
vc_test(shapes vc::shapes)
vc_test(scene vc::scene)
foreach(t core raster imgproc io)
  if(TARGET test_${t})
    target_include_directories(test_${t} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  endif()
endforeach()

# The CLI: shell tests in tests/cli/*.sh run against the built viscomp.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t ${cli_tests})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME cli.${n} COMMAND bash ${t} $<TARGET_FILE:viscomp> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  # Under ASan every viscomp start costs ~0.3 s: bad_files runs it a thousand times.
  if(VC_SANITIZE)
    set_tests_properties(cli.${n} PROPERTIES TIMEOUT 1500)
  else()
    set_tests_properties(cli.${n} PROPERTIES TIMEOUT 300)
  endif()
endforeach()
