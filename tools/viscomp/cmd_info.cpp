// viscomp info FILE...: what each file holds (format, size, channels, bit depth) and the
// minimum, maximum and mean of each channel.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <sstream>

#include "command.hpp"
#include "image_stats.hpp"

namespace vc::cli::cmd_info {
namespace {

struct InfoOptions {
  std::vector<std::string> files;
};

std::string channel_name(int channels, int c) {
  static const char* rgba = "RGBA";
  if (channels == 1) return "grey";
  if (channels == 2) return c == 0 ? "grey" : "alpha";
  return std::string(1, rgba[c]);
}

std::string describe(const std::string& path) {
  const auto bytes = io::read_file(path);
  const std::string name = path == "-" ? "<stdin>" : path;
  const io::ImageInfo info = io::decode_info(bytes, name);
  const AnyImage image = io::decode_image(bytes, name);
  std::string out = fmt::format(
      "file: {}\nformat: {}\nwidth: {}\nheight: {}\nchannels: {}\nbit_depth: {}\n", name,
      io::to_string(info.format), image.width(), image.height(), image.channels(), info.bit_depth);
  const auto stats = channel_stats(image);
  for (int c = 0; c < image.channels(); ++c) {
    const ChannelStats& s = stats[std::size_t(c)];
    out += fmt::format("channel {} ({}): min={:g} max={:g} mean={:.3f}\n", c,
                       channel_name(image.channels(), c), s.min, s.max, s.mean);
  }
  return out;
}

const bool registered = register_command(
    {"info", Chapter::Files,
     "Print format, size, channels, bit depth and per-channel min/max/mean of images",
     "viscomp info photo.jpg scan.png   (one block per file; '-' reads stdin)",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<InfoOptions>();
       app.add_option("FILE", o->files, "Image files (PNG, JPEG, PNM, BMP); '-' is stdin")
           ->required();
       return [o] {
         // Describe every file before printing any, so a failure prints nothing on stdout.
         std::vector<std::string> blocks;
         for (const auto& f : o->files) blocks.push_back(describe(f));
         for (std::size_t i = 0; i < blocks.size(); ++i) std::cout << (i ? "\n" : "") << blocks[i];
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_info
