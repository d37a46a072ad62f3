#pragma once
// The process's GLUT (GL/glut.h): one vc::app::Glut whose windows draw with C API contexts,
// so that the gl* entry points reach the current window's framebuffer.

#include "vc/app/glut.hpp"

namespace vc::capi {

app::Glut& glut();

// A C function pointer as a callback (an empty function for NULL, as GLUT unregisters).
template <class R, class... A>
std::function<R(A...)> callback(R (*f)(A...)) {
  if (!f) return {};
  return [f](A... a) { return f(a...); };
}

}  // namespace vc::capi
