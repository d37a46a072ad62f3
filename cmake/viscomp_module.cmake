# vc_module(NAME DEPS...) makes library vc_NAME (alias vc::NAME) from every .cpp in
# src/NAME, public headers in include/vc/NAME. Files ending in _hwy.cpp are Highway
# dynamic-dispatch kernels: they re-include themselves, so their folder is on the path.
set(VC_MODULES "" CACHE INTERNAL "")
set(VC_WARNINGS -Wall -Wextra -Wpedantic)
# GCC 12 at -O3 reports -Wrestrict inside libstdc++'s std::string for correct code (GCC bug
# 105329); it is a false positive in the standard library, not in ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND VC_WARNINGS -Wno-restrict)
endif()

function(vc_module name)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT srcs)  # a module whose sources have not been written yet: an empty library
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/vc_${name}_empty.cpp "")
    set(srcs ${CMAKE_CURRENT_BINARY_DIR}/vc_${name}_empty.cpp)
  endif()
  add_library(vc_${name} ${srcs})
  add_library(vc::${name} ALIAS vc_${name})
  set_target_properties(vc_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(vc_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(vc_${name} PRIVATE ${VC_WARNINGS} $<$<BOOL:${VC_WERROR}>:-Werror>)
  target_link_libraries(vc_${name} ${ARGN})
  install(TARGETS vc_${name} EXPORT viscompTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set(VC_MODULES ${VC_MODULES} vc_${name} CACHE INTERNAL "")
endfunction()

# vc_test(MODULE LIBS...) makes test executable test_MODULE from tests/MODULE/**/*.cpp (a
# module's tests may sit in a folder per chapter, as its sources do).
function(vc_test name)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${name} ${srcs})
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(test_${name} PRIVATE ${VC_WARNINGS} $<$<BOOL:${VC_WERROR}>:-Werror>)
  target_compile_definitions(test_${name} PRIVATE
    VC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    VC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_link_libraries(test_${name} PRIVATE GTest::gtest_main GTest::gmock ${ARGN})
  # GoogleTest's headers, parsed once per test executable instead of once per file.
  target_precompile_headers(test_${name} PRIVATE <gtest/gtest.h> <gmock/gmock.h>)
  # Batches of files (unity build): GoogleTest's and the library headers' inline code is
  # compiled once per batch instead of once per file. GCC's -Wsubobject-linkage is meant for
  # headers, and in a batch every file but the first looks like one.
  set_target_properties(test_${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(test_${name} PRIVATE -Wno-subobject-linkage)
  endif()
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()
