find_package(GTest REQUIRED)
include(GoogleTest)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(glm REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa glu)
# freeglut: its bitmap and stroke font tables are exported data symbols the font tests read.
pkg_check_modules(FREEGLUT REQUIRED IMPORTED_TARGET glut)
# pixman: the compositing tests' oracle (Cairo's and X's Porter–Duff operators).
pkg_check_modules(PIXMAN REQUIRED IMPORTED_TARGET pixman-1)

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
vc_test(raster vc::raster ${OpenCV_LIBS} PkgConfig::FREEGLUT)
vc_test(mesh vc::mesh)
vc_test(io vc::io ${OpenCV_LIBS} PkgConfig::TIFF PkgConfig::GIF PkgConfig::WEBP PkgConfig::OPENEXR
  PkgConfig::SPNG ZLIB::ZLIB nlohmann_json::nlohmann_json hwy::hwy)
vc_test(imgproc vc::imgproc vc::io ${OpenCV_LIBS} nlohmann_json::nlohmann_json PkgConfig::PIXMAN)
vc_test(pipeline vc::pipeline vc::io PkgConfig::OSMESA)
vc_test(gl vc::gl vc::io PkgConfig::OSMESA)
vc_test(glu vc::glu vc::io PkgConfig::OSMESA)
vc_test(shapes vc::shapes)
vc_test(scene vc::scene)
vc_test(calib vc::calib ${OpenCV_LIBS})
vc_test(app vc::app vc::io)
foreach(t core raster imgproc io calib)
  if(TARGET test_${t})
    target_include_directories(test_${t} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  endif()
endforeach()

# The committed font tables are what scripts/gen-fonts.py makes from the installed Debian font
# packages (deps/debian.txt).
add_test(NAME raster.font_data_is_current
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/raster/check_font_data.sh ${PROJECT_SOURCE_DIR})

# The CLI: shell tests in tests/cli/*.sh run against the built viscomp.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t ${cli_tests})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME cli.${n} COMMAND bash ${t} $<TARGET_FILE:viscomp> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  # Under ASan every viscomp start costs ~0.15 s: bad_files runs it hundreds of times.
  if(VC_SANITIZE)
    set_tests_properties(cli.${n} PROPERTIES TIMEOUT 1500 ENVIRONMENT VC_BAD_FILES_EVERY=3)
  else()
    set_tests_properties(cli.${n} PROPERTIES TIMEOUT 300)
  endif()
endforeach()

# The C API (src/capi): each tests/capi/*.c program is built twice, as C, against viscomp's
# headers and library and against the system's Mesa (libOSMesa), and the two runs' records are
# compared (tests/capi/record.h, compare_records.cpp). Plus the header compile checks and the
# check that GL/gl.h is what the generator writes from gl.xml.
if(TARGET viscomp_gl)
  add_executable(capi_compare_records capi/compare_records.cpp)
  pkg_check_modules(OSMESA_ONLY IMPORTED_TARGET osmesa)
  # Mesa's libGLU for the GLU programs, linked after libOSMesa so that its GL calls resolve to
  # OSMesa's entry points (libGLU itself links GLVND's libOpenGL, which comes later).
  pkg_check_modules(GLU_ONLY IMPORTED_TARGET glu)
  file(GLOB capi_programs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capi/*.c)
  list(REMOVE_ITEM capi_programs ${CMAKE_CURRENT_SOURCE_DIR}/capi/headers_check.c)
  foreach(src ${capi_programs})
    get_filename_component(n ${src} NAME_WE)
    foreach(side vc mesa)
      add_executable(capi_${n}_${side} ${src})
      set_target_properties(capi_${n}_${side} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
      target_compile_options(capi_${n}_${side} PRIVATE -Wall -Wextra -Wno-unused-function
        $<$<BOOL:${VC_WERROR}>:-Werror>)
      target_include_directories(capi_${n}_${side} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/capi)
    endforeach()
    target_link_libraries(capi_${n}_vc PRIVATE vc::GL m)
    target_link_libraries(capi_${n}_mesa PRIVATE PkgConfig::OSMESA_ONLY PkgConfig::GLU_ONLY m)
    add_test(NAME capi.${n} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/capi/run_pair.sh
      $<TARGET_FILE:capi_${n}_vc> $<TARGET_FILE:capi_${n}_mesa> $<TARGET_FILE:capi_compare_records>)
    set_tests_properties(capi.${n} PROPERTIES TIMEOUT 120)
  endforeach()
  # Programs that check viscomp alone (what Mesa cannot be held to), tests/capi/self/*.c.
  file(GLOB capi_self CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capi/self/*.c)
  foreach(src ${capi_self})
    get_filename_component(n ${src} NAME_WE)
    add_executable(capi_${n} ${src})
    set_target_properties(capi_${n} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
    target_compile_options(capi_${n} PRIVATE -Wall -Wextra $<$<BOOL:${VC_WERROR}>:-Werror>)
    target_link_libraries(capi_${n} PRIVATE vc::GL)
    add_test(NAME capi.${n} COMMAND capi_${n})
  endforeach()
  # GLU's quadrics make the GL calls Mesa's libGLU makes (tests/capi/calls): a recorder that
  # defines the GL entry points, linked with our quadric source and with libGLU.
  if(GLU_ONLY_FOUND)
    add_executable(capi_quadric_calls_vc capi/calls/quadric_calls.c
      ${PROJECT_SOURCE_DIR}/src/capi/glu_quadric.cpp)
    target_include_directories(capi_quadric_calls_vc PRIVATE ${PROJECT_SOURCE_DIR}/include/viscomp-gl)
    add_executable(capi_quadric_calls_mesa capi/calls/quadric_calls.c)
    target_link_libraries(capi_quadric_calls_mesa PRIVATE PkgConfig::GLU_ONLY)
    foreach(t capi_quadric_calls_vc capi_quadric_calls_mesa)
      set_target_properties(${t} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
      target_compile_options(${t} PRIVATE -Wall -Wextra $<$<BOOL:${VC_WERROR}>:-Werror>)
    endforeach()
    add_test(NAME capi.glu_quadric_calls COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/capi/calls/calls.sh
      $<TARGET_FILE:capi_quadric_calls_vc> $<TARGET_FILE:capi_quadric_calls_mesa>)
  endif()
  add_test(NAME capi.headers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/capi/headers.sh
    ${PROJECT_SOURCE_DIR}/include/viscomp-gl)
  find_program(VC_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(VC_PYTHON3 AND EXISTS /usr/share/khronos-api/gl.xml)
    add_test(NAME capi.generated_header COMMAND ${VC_PYTHON3}
      ${PROJECT_SOURCE_DIR}/scripts/gen-gl-header.py --check --root ${PROJECT_SOURCE_DIR})
  endif()
endif()

# GLUT (tests/glut): a classic GLUT program built unchanged against viscomp and against
# freeglut + Mesa (freeglut_driver.c delivers the events file there), run headless, under its
# own Xvfb, and driven with xdotool (teapot.sh).
if(TARGET viscomp_gl)
  pkg_check_modules(SYSTEM_GL REQUIRED IMPORTED_TARGET gl)
  add_executable(glut_teapot_vc glut/teapot.c)
  target_link_libraries(glut_teapot_vc PRIVATE vc::GL)
  add_executable(glut_teapot_freeglut glut/teapot.c glut/freeglut_driver.c)
  target_link_libraries(glut_teapot_freeglut PRIVATE PkgConfig::FREEGLUT PkgConfig::SYSTEM_GL)
  set(wrapped glutSwapBuffers glutIdleFunc glutKeyboardFunc glutSpecialFunc glutMouseFunc
    glutMotionFunc glutPassiveMotionFunc glutCreateMenu glutAddMenuEntry glutAddSubMenu
    glutAttachMenu glutMainLoop)
  list(TRANSFORM wrapped PREPEND "-Wl,--wrap=")
  target_link_options(glut_teapot_freeglut PRIVATE ${wrapped})
  foreach(t glut_teapot_vc glut_teapot_freeglut)
    set_target_properties(${t} PROPERTIES C_STANDARD 99 C_EXTENSIONS ON)
    target_compile_options(${t} PRIVATE -Wall -Wextra $<$<BOOL:${VC_WERROR}>:-Werror>)
  endforeach()
  add_executable(glut_frames glut/glut_frames.cpp)
  target_compile_options(glut_frames PRIVATE ${VC_WARNINGS} $<$<BOOL:${VC_WERROR}>:-Werror>)
  add_test(NAME glut.teapot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/glut/teapot.sh
    $<TARGET_FILE:glut_teapot_vc> $<TARGET_FILE:glut_teapot_freeglut> $<TARGET_FILE:glut_frames>
    ${CMAKE_CURRENT_SOURCE_DIR}/glut/teapot.events)
  set_tests_properties(glut.teapot PROPERTIES TIMEOUT 180)
  # A Red-Book-style program with gluPerspective, gluLookAt and GLU quadrics, as gnu17 (its
  # untyped GLU callback), against viscomp and against freeglut + Mesa's GL and libGLU. Debian's
  # libGLU header declares _GLUfuncptr as void (*)(void), so the untyped callback is a warning
  # there (not with viscomp's GL/glu.h, which keeps SGI's void (*)()).
  if(GLU_ONLY_FOUND)
    add_executable(glut_planet_vc glut/planet.c)
    target_link_libraries(glut_planet_vc PRIVATE vc::GL)
    add_executable(glut_planet_freeglut glut/planet.c glut/freeglut_driver.c)
    target_link_libraries(glut_planet_freeglut PRIVATE PkgConfig::FREEGLUT PkgConfig::SYSTEM_GL
      PkgConfig::GLU_ONLY)
    target_link_options(glut_planet_freeglut PRIVATE ${wrapped})
    target_compile_options(glut_planet_freeglut PRIVATE -Wno-incompatible-pointer-types)
    foreach(t glut_planet_vc glut_planet_freeglut)
      set_target_properties(${t} PROPERTIES C_STANDARD 17 C_EXTENSIONS ON)
      target_compile_options(${t} PRIVATE -Wall -Wextra $<$<BOOL:${VC_WERROR}>:-Werror>)
    endforeach()
    add_test(NAME glut.planet COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/glut/planet.sh
      $<TARGET_FILE:glut_planet_vc> $<TARGET_FILE:glut_planet_freeglut>
      $<TARGET_FILE:glut_frames> ${CMAKE_CURRENT_SOURCE_DIR}/glut/planet.events)
    set_tests_properties(glut.planet PROPERTIES TIMEOUT 120)
  endif()
endif()

# The Python module's tests (pytest), one ctest entry per file so that they run in parallel.
if(TARGET _viscomp)
  file(GLOB vc_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(t ${vc_py_tests})
    get_filename_component(n ${t} NAME_WE)
    string(REGEX REPLACE "^test_" "" n ${n})
    add_test(NAME python.${n}
      COMMAND ${VC_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t})
    set_tests_properties(python.${n} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${VC_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR}/python;PYTHONDONTWRITEBYTECODE=1;VC_THREADS=2")
  endforeach()
  # The notebook-style tour of docs/python.md runs to the end.
  add_test(NAME python.tour COMMAND ${VC_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python_tour.py
    ${CMAKE_CURRENT_BINARY_DIR}/python_tour)
  set_tests_properties(python.tour PROPERTIES ENVIRONMENT "PYTHONPATH=${VC_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
