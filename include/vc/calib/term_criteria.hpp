#pragma once
// When an iteration stops, as cv::TermCriteria: after max_count iterations (COUNT), when the
// change falls below epsilon (EPS), or at whichever comes first when both are set. At least one
// must be set.

#include <optional>

namespace vc::calib {

struct TermCriteria {
  std::optional<int> max_count;   // >= 0
  std::optional<double> epsilon;  // >= 0
};

}  // namespace vc::calib
