#pragma once
// A signed integer colour component as GL converts it to float (GL 2.1 table 2.9):
// [-2^31, 2^31 - 1] onto [-1, 1]. glColor*i, glMaterialiv, glLightiv, glFogiv, glTexEnviv and
// glTexParameteriv's colours all go through it.
#include <GL/gl.h>

namespace vc::capi {

inline float int_colour(GLint v) {
  return float((2.0 * double(v) + 1.0) / 4294967295.0);
}

}  // namespace vc::capi
