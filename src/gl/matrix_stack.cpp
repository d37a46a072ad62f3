#include "vc/gl/matrix_stack.hpp"

#include <string>

#include "vc/core/error.hpp"

namespace vc::gl {

MatrixStack::MatrixStack(int max_depth, const char* name) : max_depth_(max_depth), name_(name) {
  check_arg(max_depth >= 1, "gl::MatrixStack", "max_depth", "must be >= 1");
  stack_.reserve(std::size_t(max_depth));
  stack_.push_back(Mat4::identity());
}

void MatrixStack::push() {
  if (depth() >= max_depth_)
    throw Error(ErrorCode::LimitExceeded, "gl::push_matrix", std::string(name_) + " stack",
                "stack overflow (depth " + std::to_string(max_depth_) + " reached)");
  stack_.push_back(stack_.back());
}

void MatrixStack::pop() {
  if (depth() <= 1)
    throw Error(ErrorCode::InvalidArgument, "gl::pop_matrix", std::string(name_) + " stack",
                "stack underflow (pop with one matrix left)");
  stack_.pop_back();
}

}  // namespace vc::gl
