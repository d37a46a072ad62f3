# One small program per course topic.
add_executable(math_viewing math_viewing.cpp)
target_link_libraries(math_viewing PRIVATE vc::math)
add_executable(pipeline_sphere pipeline_sphere.cpp)
target_link_libraries(pipeline_sphere PRIVATE vc::pipeline vc::io)
