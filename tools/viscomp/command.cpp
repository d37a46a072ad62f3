#include "command.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <iostream>

#include "vc/core/parallel.hpp"

namespace vc::cli {

static std::vector<CommandSpec>& registry() {
  static std::vector<CommandSpec> commands;
  return commands;
}

bool register_command(CommandSpec spec) {
  registry().push_back(std::move(spec));
  return true;
}

const std::vector<CommandSpec>& registered_commands() {
  return registry();
}

void add_common_options(CLI::App& app, CommonOptions& options) {
  app.add_option("--threads", options.threads,
                 "Worker threads (0 = VC_THREADS or all hardware threads)")
      ->check(CLI::Range(0, 1024));
  app.add_option("--bench", options.bench,
                 "Time the operation's first call, then N more calls (file I/O excluded), and "
                 "print the first call apart from the steady state on stderr")
      ->check(CLI::Range(0, 100000));
}

void apply_common_options(const CommonOptions& options) {
  if (options.threads > 0) set_threads(options.threads);
}

void report_bench(const std::string& name, double first_ms, std::vector<double> ms,
                  const std::string& extra) {
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  const double median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  std::cerr << fmt::format(
      "bench: {} median_ms={:.3f} min_ms={:.3f} max_ms={:.3f} first_ms={:.3f} runs={}{}{}\n", name,
      median, ms.front(), ms.back(), first_ms, n, extra.empty() ? "" : " ", extra);
}

AnyImage read_input(const std::string& path) {
  return io::read_image(path);
}

void write_output(const std::string& path, const AnyImage& image, const io::WriteOptions& options) {
  io::WriteOptions o = options;
  if (!o.format && path == "-") o.format = io::ImageFormat::Png;  // stdout: PNG unless told
  io::write_image(path, image, o);
}

std::ostream& report_stream(const std::string& out_path) {
  return out_path == "-" ? std::cerr : std::cout;
}

}  // namespace vc::cli
