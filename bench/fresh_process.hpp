#pragma once
// First-call timing in fresh processes: a bench runs itself as a child (`cmd`) that makes
// one call and prints its time in ms on stdout; this is the median over `runs` children
// (-1 when none printed a time).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace vc::bench {

inline double median_child_ms(const std::string& cmd, int runs) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    FILE* p = popen(cmd.c_str(), "r");
    double v = -1;
    if (p) {
      if (std::fscanf(p, "%lf", &v) != 1) v = -1;
      pclose(p);
    }
    if (v >= 0) ms.push_back(v);
  }
  if (ms.empty()) return -1;
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace vc::bench
