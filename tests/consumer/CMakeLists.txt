# A project outside the viscomp tree that uses the installed package, as a user would:
# find_package(viscomp) and link vc::vc. Built and run by scripts/check-consumer.sh.
cmake_minimum_required(VERSION 3.25)
project(viscomp_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(viscomp REQUIRED)
add_executable(app main.cpp)
target_link_libraries(app PRIVATE vc::vc)

# The C API through its CMake target: a C program, GL/gl.h and GL/osmesa.h from vc::GL.
enable_language(C)
add_executable(gl_app gl_main.c)
target_link_libraries(gl_app PRIVATE vc::GL)
