#pragma once
// Runs a test body once per Highway target compiled into the binary and runnable on this CPU,
// with dynamic dispatch restricted to it (hwy::SetSupportedTargetsForTest), so every SIMD
// kernel is held to its reference on AVX-512, AVX2, SSE4, ... and the scalar fallback, not
// only on the best target of the machine the tests run on.

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cstdint>
#include <string>

namespace vc::test {

template <class F>
void for_each_target(F&& body) {
  const std::int64_t all = HWY_TARGETS & hwy::SupportedTargets();
  ASSERT_NE(all, 0);
  for (std::int64_t bits = all; bits != 0; bits &= bits - 1) {
    const std::int64_t t = bits & -bits;
    hwy::SetSupportedTargetsForTest(t);
    SCOPED_TRACE(std::string("Highway target ") + hwy::TargetName(t));
    body();
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace vc::test
