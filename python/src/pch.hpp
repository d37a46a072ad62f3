#pragma once
// The headers every binding file includes, precompiled once (pybind11 is most of the parse).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "vc/core/image.hpp"
