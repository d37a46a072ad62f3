// viscomp compress IN: the study codecs (RLE, Huffman, LZW) on an image's pixels or a file's
// bytes: sizes and ratios; -o writes the coded stream, --decode reads one back.
#include <fmt/format.h>

#include <cstring>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "vc/io/compression/study_stream.hpp"

namespace vc::cli::cmd_compress {
namespace {

namespace cz = io::compression;

struct CompressOptions {
  std::string in, out;
  std::string method = "all";
  bool decode = false, bytes = false;
  CommonOptions common;
};

std::vector<std::uint8_t> as_u8(const std::vector<std::byte>& b) {
  std::vector<std::uint8_t> out(b.size());
  if (!b.empty()) std::memcpy(out.data(), b.data(), b.size());
  return out;
}

const bool registered = register_command(
    {"compress", Chapter::Files,
     "The course's compression methods (PCX run-length, Huffman, LZW) on an image's pixels or "
     "a file's bytes: sizes and ratios; -o writes the coded stream, --decode reads it back",
     "viscomp compress scan.png --method lzw -o scan.lzw && viscomp compress scan.lzw --decode "
     "-o back.png",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<CompressOptions>();
       app.add_option("IN", o->in, "Image, file (--bytes) or, with --decode, a coded stream")
           ->required();
       app.add_option("--method", o->method,
                      "rle | huffman | lzw | all (default: all, sizes only)");
       app.add_option("-o,--output", o->out,
                      "Write the coded stream (one --method), or with --decode the decoded "
                      "image (format from the extension) or bytes");
       app.add_flag("--decode", o->decode, "IN is a stream written by -o: decode it into -o");
       app.add_flag("--bytes", o->bytes, "Code IN's bytes as they are, not an image's pixels");
       add_common_options(app, o->common);
       return [o] {
         apply_common_options(o->common);
         if (o->decode) {
           if (o->out.empty()) throw UsageError("--decode needs -o OUT");
           const auto file = as_u8(io::read_file(o->in));
           cz::StudyStream s = run_timed("compress --decode", o->common,
                                         [&] { return cz::read_study_stream(file); });
           if (s.is_image) {
             write_output(o->out, s.image);
           } else {
             const auto* p = reinterpret_cast<const std::byte*>(s.bytes.data());
             io::write_file_atomic(o->out, {p, s.bytes.size()});
           }
           report_stream(o->out) << fmt::format("{}: {} bytes decoded\n", cz::method_name(s.method),
                                                s.bytes.size());
           return;
         }
         std::vector<cz::Method> methods;
         cz::Method m{};
         if (o->method == "all")
           methods = {cz::Method::Rle, cz::Method::Huffman, cz::Method::Lzw};
         else if (cz::parse_method(o->method, m))
           methods = {m};
         else
           throw UsageError("--method: unknown method '" + o->method + "' (rle|huffman|lzw|all)");
         if (!o->out.empty() && methods.size() != 1)
           throw UsageError("-o writes one method's stream: give --method rle|huffman|lzw");
         AnyImage image;
         std::vector<std::uint8_t> data;
         if (o->bytes) {
           data = as_u8(io::read_file(o->in));
         } else {
           image = read_input(o->in);
           data = cz::pixel_bytes(image);
         }
         std::ostream& report = report_stream(o->out);
         if (o->bytes)
           report << fmt::format("input: {} bytes\n", data.size());
         else
           report << fmt::format("input: {}x{}x{} image, {} bytes of pixels\n", image.width(),
                                 image.height(), image.channels(), data.size());
         for (cz::Method mm : methods) {
           const std::vector<std::uint8_t> coded = run_timed(
               std::string("compress ") + std::string(cz::method_name(mm)), o->common,
               [&] { return cz::write_study_stream(mm, data, o->bytes ? nullptr : &image); });
           report << fmt::format(
               "{}: {} bytes, ratio {:.3f}, {:.3f} bits per byte\n", cz::method_name(mm),
               coded.size(), coded.empty() ? 0.0 : double(data.size()) / double(coded.size()),
               data.empty() ? 0.0 : 8.0 * double(coded.size()) / double(data.size()));
           if (!o->out.empty()) {
             const auto* p = reinterpret_cast<const std::byte*>(coded.data());
             io::write_file_atomic(o->out, {p, coded.size()});
           }
         }
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_compress
