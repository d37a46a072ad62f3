# The Python package `viscomp`: a pybind11 extension (_viscomp) and the pure-Python parts,
# assembled in ${CMAKE_BINARY_DIR}/python so that `PYTHONPATH=build/release/python python3`
# imports it. Built when Python 3 (interpreter and headers), NumPy and pybind11 are found.

# Debian's interpreter is the one with python3-numpy and python3-pybind11; the python3 first
# on PATH may be another one without them. Take the first candidate that imports both.
if(NOT DEFINED Python3_EXECUTABLE)
  find_program(VC_PATH_PYTHON3 NAMES python3)
  foreach(candidate ${VC_PATH_PYTHON3} /usr/bin/python3)
    if(candidate AND EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import numpy, pybind11"
        RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "The interpreter of the viscomp module")
        break()
      endif()
    endif()
  endforeach()
endif()

find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_EXECUTABLE AND NOT DEFINED pybind11_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pybind11; print(pybind11.get_cmake_dir())"
    OUTPUT_VARIABLE vc_pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
find_package(pybind11 CONFIG QUIET HINTS ${vc_pybind11_dir})
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "viscomp Python module: off (needs Python 3 with headers, NumPy and pybind11)")
  return()
endif()
message(STATUS "viscomp Python module: on (${Python3_EXECUTABLE}, NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")

set(VC_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
set(VC_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")

# Few translation units (one per C++ module or chapter) over one precompiled pybind11 header:
# pybind11 is a heavy template library and the build is on CI's critical path.
file(GLOB vc_py_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
Python3_add_library(_viscomp MODULE WITH_SOABI ${vc_py_srcs})
target_link_libraries(_viscomp PRIVATE pybind11::headers vc::imgproc vc::io vc::scene vc::core)
target_include_directories(_viscomp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_precompile_headers(_viscomp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/pch.hpp)
target_compile_definitions(_viscomp PRIVATE VC_VERSION="${PROJECT_VERSION}")
# The bindings are glue around the library's kernels: -O2 is enough for the call overhead
# and compiles faster than -O3; hidden visibility keeps the module's symbol table small.
target_compile_options(_viscomp PRIVATE ${VC_WARNINGS} $<$<BOOL:${VC_WERROR}>:-Werror>
  $<$<CONFIG:Release>:-O2>)
set_target_properties(_viscomp PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${VC_PYTHON_DIR}/viscomp)

# The pure-Python files, copied next to the extension.
file(GLOB vc_py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viscomp/*.py ${CMAKE_CURRENT_SOURCE_DIR}/viscomp/*.pyi
  ${CMAKE_CURRENT_SOURCE_DIR}/viscomp/py.typed)
set(vc_py_copies "")
foreach(f ${vc_py_files})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${VC_PYTHON_DIR}/viscomp/${n}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${VC_PYTHON_DIR}/viscomp/${n}
    DEPENDS ${f} VERBATIM)
  list(APPEND vc_py_copies ${VC_PYTHON_DIR}/viscomp/${n})
endforeach()
add_custom_target(python_files ALL DEPENDS ${vc_py_copies})

# Type stubs of the submodules, from the built extension's signatures (editors complete them).
set(vc_py_stubs ${VC_PYTHON_DIR}/viscomp/io.pyi ${VC_PYTHON_DIR}/viscomp/imgproc.pyi
  ${VC_PYTHON_DIR}/viscomp/scene.pyi)
add_custom_command(OUTPUT ${vc_py_stubs}
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${VC_PYTHON_DIR} PYTHONDONTWRITEBYTECODE=1
    ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/gen-python-stubs.py ${VC_PYTHON_DIR}/viscomp
  DEPENDS _viscomp ${vc_py_copies} ${PROJECT_SOURCE_DIR}/scripts/gen-python-stubs.py VERBATIM)
add_custom_target(python_stubs ALL DEPENDS ${vc_py_stubs})
add_custom_target(python DEPENDS _viscomp python_files python_stubs)

# `make install` puts the package into the interpreter's site directory under the install
# prefix (Debian: lib/python3.N/dist-packages; its sysconfig scheme adds a local/ that the
# prefix /usr/local already holds).
if(NOT DEFINED VC_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
    "import sysconfig,os; p=sysconfig.get_path('platlib', vars={'platbase': '/PREFIX', 'base': '/PREFIX'}); r=os.path.relpath(p, '/PREFIX'); print(r[6:] if r.startswith('local/') else r)"
    OUTPUT_VARIABLE vc_site OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(VC_PYTHON_INSTALL_DIR ${vc_site} CACHE STRING "Install directory of the Python package, relative to the prefix")
endif()
install(TARGETS _viscomp LIBRARY DESTINATION ${VC_PYTHON_INSTALL_DIR}/viscomp COMPONENT python)
install(FILES ${vc_py_files} ${vc_py_stubs} DESTINATION ${VC_PYTHON_INSTALL_DIR}/viscomp COMPONENT python)
