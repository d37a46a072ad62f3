#pragma once
// The subcommand registry of viscomp and the pieces every subcommand shares: input and
// output paths ("-" for stdin/stdout), --threads, --bench, and error conventions.
//
// A subcommand lives in its own file and registers itself at start-up:
//
//   static const bool registered = vc::cli::register_command({
//       "negate", Chapter::Point, "Invert every pixel: I' = max - I",
//       "viscomp negate in.png out.png",
//       [](CLI::App& app) {
//         auto o = std::make_shared<Options>();
//         app.add_option("IN", o->in)->required(); ...
//         return [o] { ... };   // runs after parsing
//       }});
//
// Exit codes: 0 success; 1 runtime failure (vc::Error, one line on stderr); 2 bad usage
// (CLI11 parse errors and UsageError).

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "vc/core/any_image.hpp"
#include "vc/io/image_io.hpp"

namespace vc::cli {

using Runner = std::function<void()>;

// The chapter a subcommand belongs to: `viscomp --help` lists the chapters in this order and
// the commands of each alphabetically.
enum class Chapter {
  Files,
  Point,
  Colour,
  Geometry,
  Filters,
  Edges,
  Features,
  Regions,
  Drawing,
  Cameras,
  Rendering,
  Meshes,
  Gallery,
};
const char* chapter_title(Chapter chapter);

struct CommandSpec {
  std::string name;
  Chapter chapter;
  std::string summary;
  std::string example;  // shown at the end of the subcommand's --help
  std::function<Runner(CLI::App&)> setup;
};

bool register_command(CommandSpec spec);
// Every registered command, sorted by chapter and then by name.
std::vector<CommandSpec> registered_commands();
// The registered names nearest to a mistyped one (edit distance, then prefix), best first.
std::vector<std::string> nearest_commands(const std::string& name);

// Bad usage found after parsing (exit 2), e.g. two options that exclude each other.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// --threads N and --bench N, shared by every processing subcommand.
struct CommonOptions {
  int threads = 0;     // 0: VC_THREADS or all hardware threads
  int bench = 0;       // 0: run once; N: one warm-up, then N timed runs
  bool quiet = false;  // no progress line on the terminal (progress.hpp)
};
void add_common_options(CLI::App& app, CommonOptions& options);
// Sets the thread count from the options (call first in a runner).
void apply_common_options(const CommonOptions& options);

// Runs fn once, or with --bench N once more than N times, all timed, printing
//   bench: <name> median_ms=… min_ms=… max_ms=… first_ms=… runs=N[ <extra>]
// on stderr: the steady state (median, min, max of the N calls after the first) and the
// first call apart, as a new user meets it (one-time set-up, the output's page faults).
// Returns the result of the last run.
template <class F>
auto run_timed(const std::string& name, const CommonOptions& options, F&& fn,
               const std::string& extra = {}) -> decltype(fn());
void report_bench(const std::string& name, double first_ms, std::vector<double> ms,
                  const std::string& extra);

// Image input and output; "-" is stdin/stdout. Output is written atomically.
AnyImage read_input(const std::string& path);
void write_output(const std::string& path, const AnyImage& image,
                  const io::WriteOptions& options = {});
// Where a subcommand prints its report: stdout, or stderr when stdout carries image data.
std::ostream& report_stream(const std::string& out_path);

template <class F>
auto run_timed(const std::string& name, const CommonOptions& options, F&& fn,
               const std::string& extra) -> decltype(fn()) {
  if (options.bench <= 0) return fn();
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  auto t0 = Clock::now();
  (void)fn();
  const double first_ms = since(t0);
  std::vector<double> ms;
  for (int i = 0; i + 1 < options.bench; ++i) {
    t0 = Clock::now();
    (void)fn();
    ms.push_back(since(t0));
  }
  t0 = Clock::now();
  if constexpr (std::is_void_v<decltype(fn())>) {
    fn();
    ms.push_back(since(t0));
    report_bench(name, first_ms, ms, extra);
  } else {
    auto result = fn();
    ms.push_back(since(t0));
    report_bench(name, first_ms, ms, extra);
    return result;
  }
}

}  // namespace vc::cli
