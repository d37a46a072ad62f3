#pragma once
// A one-line status on a terminal for work that takes long enough to wonder about (a render
// at 16 samples, the demo gallery, a calibration over many views): what is being done, step i
// of n, and the time so far. It writes to stderr only when stderr is a terminal and --quiet
// was not given, so pipes, logs and tests see nothing; the line is erased when done.

#include <chrono>
#include <string>

namespace vc::cli {

class Progress {
 public:
  // name: the subcommand ("render"); enabled: false for --quiet.
  Progress(std::string name, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // What is being done now ("drawing 2.1 M triangles").
  void stage(const std::string& what);
  // Step `done` of `total` of the current stage (shown as "done/total").
  void step(long long done, long long total);
  // Erases the line (also done by the destructor).
  void finish();

  bool active() const { return active_; }

 private:
  void draw(const std::string& text);

  std::string name_, stage_;
  bool active_ = false;
  std::size_t drawn_ = 0;  // width of the line on screen, to erase it
  std::chrono::steady_clock::time_point start_;
};

}  // namespace vc::cli
