#include "progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace vc::cli {

Progress::Progress(std::string name, bool enabled)
    : name_(std::move(name)),
      active_(enabled && isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  finish();
}

void Progress::stage(const std::string& what) {
  stage_ = what;
  draw(stage_);
}

void Progress::step(long long done, long long total) {
  draw(fmt::format("{} {}/{}", stage_, done, total));
}

void Progress::draw(const std::string& text) {
  if (!active_) return;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string line = fmt::format("{}: {} ({:.1f} s)", name_, text, s);
  const std::size_t width = line.size();
  if (width < drawn_) line.append(drawn_ - width, ' ');
  std::fprintf(stderr, "\r%s", line.c_str());
  std::fflush(stderr);
  drawn_ = width;
}

void Progress::finish() {
  if (!active_ || drawn_ == 0) return;
  std::fprintf(stderr, "\r%s\r", std::string(drawn_, ' ').c_str());
  std::fflush(stderr);
  drawn_ = 0;
}

}  // namespace vc::cli
