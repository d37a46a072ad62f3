cmake_minimum_required(VERSION 3.25)
project(viscomp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VC_WERROR "Treat warnings as errors" OFF)
option(VC_BUILD_TESTS "Build the tests" ON)
option(VC_BUILD_BENCH "Build the benchmarks" ON)
option(VC_BUILD_EXAMPLES "Build the examples" ON)
option(VC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VC_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# The Python module is off under the sanitizers: an instrumented extension needs the ASan
# runtime preloaded into an uninstrumented interpreter, whose own allocations then fill the
# leak reports; its C++ underneath is the library the sanitizer suite already covers.
if(VC_SANITIZE OR VC_FUZZ)
  set(vc_python_default OFF)
else()
  set(vc_python_default ON)
endif()
option(VC_BUILD_PYTHON "Build the Python module when Python 3, NumPy and pybind11 are found" ${vc_python_default})

# Floating-point results must not depend on whether the compiler fuses a*b+c (SIMD kernels
# are held to scalar references bit for bit, on every Highway target).
add_compile_options(-ffp-contract=off)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

include(GNUInstallDirs)
include(cmake/viscomp_module.cmake)

if(VC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC keeps one writable descriptor per UBSan check, and ASan pads and registers each of them
  # as a global: 94 MB of .data in viscomp, 0.35 s at every start (registration, shadow
  # poisoning, LeakSanitizer's scan of .data). Our globals are a few constant tables, so
  # global-buffer-overflow checks are not worth that; heap and stack checks stay on.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(--param=asan-globals=0)
  endif()
endif()

find_package(TBB REQUIRED)
find_package(hwy REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(JPEG REQUIRED IMPORTED_TARGET libjpeg)
# The formats chapter: TIFF, GIF, WebP (with animation), OpenEXR, EXIF.
pkg_check_modules(TIFF REQUIRED IMPORTED_TARGET libtiff-4)
pkg_check_modules(GIF REQUIRED IMPORTED_TARGET libgif)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp libwebpdemux libwebpmux)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
pkg_check_modules(EXIF REQUIRED IMPORTED_TARGET libexif)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(SDL2 REQUIRED)

# Library modules, in dependency order (see docs/architecture.md).
add_subdirectory(src/core)
add_subdirectory(src/math)
add_subdirectory(src/raster)
add_subdirectory(src/mesh)
add_subdirectory(src/io)
add_subdirectory(src/imgproc)
add_subdirectory(src/calib)
add_subdirectory(src/pipeline)
add_subdirectory(src/gl)
add_subdirectory(src/glu)
add_subdirectory(src/shapes)
add_subdirectory(src/scene)
add_subdirectory(src/app)
add_subdirectory(src/capi)

add_library(vc_vc INTERFACE)
add_library(vc::vc ALIAS vc_vc)
set_target_properties(vc_vc PROPERTIES EXPORT_NAME vc)
target_link_libraries(vc_vc INTERFACE ${VC_MODULES})
install(TARGETS vc_vc EXPORT viscompTargets)

find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
add_subdirectory(tools/viscomp)
if(VC_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(VC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(VC_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(VC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Package config for find_package(viscomp) and a pkg-config file.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/vc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT viscompTargets NAMESPACE vc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/viscomp)
configure_package_config_file(cmake/viscompConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/viscompConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/viscomp)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/viscompConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/viscompConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/viscompConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/viscomp)
# Static libraries link users before what they use: vc_scene ... vc_core.
set(VC_PC_MODULES ${VC_MODULES})
list(REVERSE VC_PC_MODULES)
list(TRANSFORM VC_PC_MODULES REPLACE "^vc_" "-lvc_" OUTPUT_VARIABLE VC_PC_LIBS)
list(JOIN VC_PC_LIBS " " VC_PC_LIBS)
configure_file(cmake/viscomp.pc.in ${CMAKE_CURRENT_BINARY_DIR}/viscomp.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/viscomp.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
