#include "command.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <iostream>
#include <tuple>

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

const char* chapter_title(Chapter chapter) {
  switch (chapter) {
    case Chapter::Files:
      return "Files";
    case Chapter::Point:
      return "Point operations, histograms and thresholds";
    case Chapter::Colour:
      return "Colour";
    case Chapter::Geometry:
      return "Geometric transforms";
    case Chapter::Filters:
      return "Filters and noise";
    case Chapter::Edges:
      return "Gradients and edges";
    case Chapter::Features:
      return "Features and matching";
    case Chapter::Regions:
      return "Regions and morphology";
    case Chapter::Drawing:
      return "Drawing and text";
    case Chapter::Cameras:
      return "Cameras and calibration";
    case Chapter::Rendering:
      return "Rendering";
    case Chapter::Meshes:
      return "Meshes";
    case Chapter::Gallery:
      return "Gallery";
  }
  return "Other";
}

std::vector<CommandSpec> registered_commands() {
  std::vector<CommandSpec> commands = registry();
  std::sort(commands.begin(), commands.end(), [](const CommandSpec& a, const CommandSpec& b) {
    return std::tie(a.chapter, a.name) < std::tie(b.chapter, b.name);
  });
  return commands;
}

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of two
// neighbours cost one each ("lable" is one swap from "label").
static std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

std::vector<std::string> nearest_commands(const std::string& name) {
  // A name within a third of its length (at least one edit), or one the typed text begins.
  const std::size_t limit = std::max<std::size_t>(1, name.size() / 3);
  std::vector<std::pair<std::size_t, std::string>> found;
  for (const CommandSpec& spec : registry()) {
    const std::size_t d = edit_distance(name, spec.name);
    const bool prefix = name.size() >= 2 && spec.name.rfind(name, 0) == 0;
    if (d <= limit || prefix) found.emplace_back(prefix ? 0 : d, spec.name);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> names;
  for (std::size_t i = 0; i < found.size() && i < 3; ++i) names.push_back(found[i].second);
  return names;
}

void add_common_options(CLI::App& app, CommonOptions& options) {
  app.add_option("--threads", options.threads,
                 "Worker threads (0 = VC_THREADS or all hardware threads)")
      ->check(CLI::Range(0, 1024));
  app.add_option("--bench", options.bench,
                 "Time the operation's first call, then N more calls (file I/O excluded), and "
                 "print the first call apart from the steady state on stderr")
      ->check(CLI::Range(0, 100000));
  app.add_flag("--quiet", options.quiet, "No progress line on the terminal");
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
