# The C API: GL/gl.h, GL/glu.h, GL/glut.h and GL/osmesa.h (include/viscomp-gl/GL) implemented
# over vc::gl and vc::glu as one shared library with a C ABI, libviscomp-gl.so (why GLU is in
# it rather than in a libviscomp-glu beside it: docs/gl-c-api.md, "GLU"). Its name cannot
# clash with the system's libGL/libOSMesa/libGLU (nor its SONAME, libviscomp-gl.so.0), so both
# can be installed side by side and a program chooses by what it links; only the GL, GLU, GLUT
# and OSMesa names are exported, the C++ inside (vc::gl, vc::glu, vc::pipeline, oneTBB users)
# stays hidden.
file(GLOB capi_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(viscomp_gl SHARED ${capi_srcs})
add_library(vc::GL ALIAS viscomp_gl)
set_target_properties(viscomp_gl PROPERTIES
  OUTPUT_NAME viscomp-gl EXPORT_NAME GL
  VERSION ${PROJECT_VERSION} SOVERSION 0
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(viscomp_gl
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/viscomp-gl>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/viscomp-gl>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(viscomp_gl PRIVATE ${VC_WARNINGS} $<$<BOOL:${VC_WERROR}>:-Werror>)
target_compile_definitions(viscomp_gl PRIVATE VC_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(viscomp_gl PRIVATE vc::gl vc::glu vc::app)
# -Bsymbolic-functions: the library's calls of its own gl* functions (glTranslated ->
# glTranslatef) stay inside it even when another libGL is loaded first.
target_link_options(viscomp_gl PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined
  -Wl,-Bsymbolic-functions
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
set_property(TARGET viscomp_gl APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
install(TARGETS viscomp_gl EXPORT viscompTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/viscomp-gl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# viscomp-gl.pc, relocatable: the prefix is found from the .pc file's own folder.
file(RELATIVE_PATH VC_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" VC_PC_TO_PREFIX "${VC_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/viscomp-gl.pc.in
  ${PROJECT_BINARY_DIR}/viscomp-gl.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/viscomp-gl.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
