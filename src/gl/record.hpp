#pragma once
// Context::record and record_call, shared by the files that define Context's calls
// (context.cpp, raster_pos.cpp).

#include "vc/gl/context.hpp"

namespace vc::gl {

// A call that changes state draws the gathered batches first, then records itself (below).
template <class F>
bool Context::record(F&& f) {
  if (s_->batch.active) flush();
  return record_call(std::forward<F>(f));
}

// While a list is being compiled (and not while one is being called), f joins it; true when
// the call must not run now (GL_COMPILE).
template <class F>
bool Context::record_call(F&& f) {
  if (s_->list_name == 0 || s_->list_depth > 0) return false;
  s_->list_new->commands.emplace_back(std::forward<F>(f));
  return !s_->list_execute;
}

}  // namespace vc::gl
