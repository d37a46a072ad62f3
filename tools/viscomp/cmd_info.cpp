// viscomp info FILE...: what each file holds (format, size, channels, bit depth, the number
// of images and their timing, the bytes per pixel it takes), the EXIF camera, exposure and
// GPS tags (--exif: every tag), and the minimum, maximum and mean of each channel.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.hpp"
#include "image_stats.hpp"
#include "vc/io/exif.hpp"

namespace vc::cli::cmd_info {
namespace {

struct InfoOptions {
  std::vector<std::string> files;
  bool all_tags = false;
};

std::string channel_name(int channels, int c) {
  static const char* rgba = "RGBA";
  if (channels == 1) return "grey";
  if (channels == 2) return c == 0 ? "grey" : "alpha";
  return std::string(1, rgba[c]);
}

// The EXIF lines: camera, exposure, GPS (what photographs carry), or every tag.
std::string exif_lines(const io::Exif& e, bool all_tags) {
  std::string out;
  if (!e.make.empty() || !e.model.empty())
    out += fmt::format("camera: {}{}{}\n", e.make, e.make.empty() || e.model.empty() ? "" : " ",
                       e.model);
  if (!e.lens_model.empty()) out += fmt::format("lens: {}\n", e.lens_model);
  if (!e.date_time_original.empty()) out += fmt::format("taken: {}\n", e.date_time_original);
  if (e.exposure_time_s)
    out += *e.exposure_time_s < 1
               ? fmt::format("exposure_time: 1/{:g} s\n", std::round(1 / *e.exposure_time_s))
               : fmt::format("exposure_time: {:g} s\n", *e.exposure_time_s);
  if (e.f_number) out += fmt::format("f_number: f/{:g}\n", *e.f_number);
  if (e.iso) out += fmt::format("iso: {:g}\n", *e.iso);
  if (e.focal_length_mm) out += fmt::format("focal_length: {:g} mm\n", *e.focal_length_mm);
  if (e.exposure_bias_ev) out += fmt::format("exposure_bias: {:+g} EV\n", *e.exposure_bias_ev);
  if (e.gps_latitude_deg && e.gps_longitude_deg) {
    out += fmt::format("gps: {:.6f}, {:.6f}", *e.gps_latitude_deg, *e.gps_longitude_deg);
    if (e.gps_altitude_m) out += fmt::format(", {:g} m", *e.gps_altitude_m);
    out += "\n";
  }
  if (all_tags)
    for (const auto& t : e.tags) out += fmt::format("exif {}.{}: {}\n", t.ifd, t.name, t.value);
  return out;
}

std::string describe(const std::string& path, bool all_tags) {
  const auto bytes = io::read_file(path);
  const std::string name = path == "-" ? "<stdin>" : path;
  const io::ImageInfo info = io::decode_info(bytes, name);
  const AnyImage image = io::decode_image(bytes, name);
  std::string out = fmt::format(
      "file: {}\nformat: {}\nwidth: {}\nheight: {}\nchannels: {}\nbit_depth: {}\n", name,
      io::to_string(info.format), image.width(), image.height(), image.channels(), info.bit_depth);
  // The file's size against the pixels it holds (the course's ASCII vs binary PNM, 1-bit PBM).
  out += fmt::format("file_bytes: {}\nbits_per_pixel: {:.3f}\n", bytes.size(),
                     8.0 * double(bytes.size()) / double(info.width * info.height));
  if (info.images > 1) {
    out += fmt::format("images: {}\n", info.images);
    if (!info.delays_ms.empty()) {
      out += "delays_ms:";
      for (int d : info.delays_ms) out += fmt::format(" {}", d);
      out += fmt::format("\nloop_count: {}\n", info.loop_count);
    }
  }
  if (info.orientation != 1)
    out += fmt::format("orientation: {} (applied: stored {}x{})\n", info.orientation, info.width,
                       info.height);
  if (info.format != io::ImageFormat::Tiff || all_tags)
    if (const auto exif = io::read_exif(bytes, name)) out += exif_lines(*exif, all_tags);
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
     "Print format, size, channels, bit depth, frames, EXIF camera/exposure/GPS and "
     "per-channel min/max/mean of images",
     "viscomp info photo.jpg scan.png   (one block per file; '-' reads stdin; --exif: all tags)",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<InfoOptions>();
       app.add_option("FILE", o->files,
                      "Image files (PNG, JPEG, PNM, BMP, TIFF, GIF, WebP, EXR, ICO); '-' is stdin")
           ->required();
       app.add_flag("--exif", o->all_tags, "Print every EXIF tag (exif IFD.Name: value)");
       return [o] {
         // Describe every file before printing any, so a failure prints nothing on stdout.
         std::vector<std::string> blocks;
         for (const auto& f : o->files) blocks.push_back(describe(f, o->all_tags));
         for (std::size_t i = 0; i < blocks.size(); ++i) std::cout << (i ? "\n" : "") << blocks[i];
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_info
