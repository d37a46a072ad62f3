#pragma once
// MatrixStack: one of GL's matrix stacks (OpenGL 2.1 §2.11.2). The top is the current matrix;
// push copies it, pop discards it. Depths as Mesa 22 reports them through
// glGetIntegerv(GL_MAX_*_STACK_DEPTH): modelview 32, projection 32, texture 10 (GL's minimums
// are 32, 2 and 2). Overflow and underflow, which GL reports as GL_STACK_OVERFLOW /
// GL_STACK_UNDERFLOW and ignores, throw vc::Error here (LimitExceeded / InvalidArgument), and
// leave the stack as it was.

#include <vector>

#include "vc/math/mat.hpp"

namespace vc::gl {

using math::Mat4;

inline constexpr int kMaxModelviewStackDepth = 32;
inline constexpr int kMaxProjectionStackDepth = 32;
inline constexpr int kMaxTextureStackDepth = 10;

class MatrixStack {
 public:
  // A stack of one identity matrix that may grow to max_depth (>= 1) matrices; `name` names
  // the stack in error messages ("modelview").
  MatrixStack(int max_depth, const char* name);

  const Mat4& top() const { return stack_.back(); }
  Mat4& top() { return stack_.back(); }
  int depth() const { return int(stack_.size()); }
  int max_depth() const { return max_depth_; }

  void push();  // throws LimitExceeded when depth() == max_depth()
  void pop();   // throws InvalidArgument when depth() == 1

 private:
  std::vector<Mat4> stack_;
  int max_depth_;
  const char* name_;
};

}  // namespace vc::gl
