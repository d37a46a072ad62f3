# One small program per course topic. Each takes an output folder (and, for the image
# examples, an optional picture of your own), writes NAME.png and NAME.txt for the gallery
# (`make demo`), and returns non-zero when the fact it shows does not hold; the test suite
# runs every one.
set(vc_examples
  images_conversion raster_2d point_operations histograms thresholds colour
  geometric_transforms convolution noise_filters edges template_matching meshes
  math_viewing pipeline_sphere fixed_function_gl glu scene_files)
set(list_file ${CMAKE_CURRENT_BINARY_DIR}/examples.txt)
string(REPLACE ";" "\n" list_text "${vc_examples}")
file(WRITE ${list_file} "${list_text}\n")
foreach(name ${vc_examples})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE vc::vc)
  target_compile_options(${name} PRIVATE ${VC_WARNINGS} $<$<BOOL:${VC_WERROR}>:-Werror>)
  if(VC_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND ${name} ${CMAKE_CURRENT_BINARY_DIR}/test-out)
    set_tests_properties(example.${name} PROPERTIES FIXTURES_REQUIRED example_out)
  endif()
endforeach()
add_custom_target(examples DEPENDS ${vc_examples})
if(VC_BUILD_TESTS)
  add_test(NAME example.setup COMMAND ${CMAKE_COMMAND} -E make_directory
           ${CMAKE_CURRENT_BINARY_DIR}/test-out)
  set_tests_properties(example.setup PROPERTIES FIXTURES_SETUP example_out)
endif()
