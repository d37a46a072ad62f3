// viscomp jpeg-study IN: the study JPEG encoder against libjpeg-turbo at the same qualities:
// size, PSNR and SSIM per quality; with -o, the study encoder's own baseline JPEG file.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "imgproc1_cli.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/colour.hpp"
#include "vc/imgproc/quality.hpp"
#include "vc/io/compression/jpeg_study.hpp"

namespace vc::cli::cmd_jpeg_study {
namespace {

namespace cz = io::compression;

struct JpegStudyCliOptions {
  std::string in, out;
  std::string qualities = "10,30,50,70,90";
  int quality = 75;
  bool full_chroma = false;
  CommonOptions common;
};

const bool registered = register_command(
    {"jpeg-study", Chapter::Files,
     "The JPEG pipeline written out (YCbCr, 4:2:0, DCT, quantisation, zig-zag, Huffman) "
     "against libjpeg-turbo: size, PSNR and SSIM per quality; -o writes its baseline JPEG",
     "viscomp jpeg-study photo.png --qualities 10,50,90 && viscomp jpeg-study photo.png "
     "--quality 30 -o study.jpg",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<JpegStudyCliOptions>();
       app.add_option("IN", o->in, "Grey or RGB image (alpha is dropped; 16-bit is scaled)")
           ->required();
       app.add_option("--qualities", o->qualities, "Comma-separated qualities 1..100 to compare");
       app.add_option("--quality", o->quality, "The quality of -o (default 75)")
           ->check(CLI::Range(1, 100));
       app.add_option("-o,--output", o->out, "Write the study encoder's JPEG at --quality");
       app.add_flag("--444", o->full_chroma, "No chroma subsampling (4:4:4)");
       add_common_options(app, o->common);
       return [o] {
         std::vector<int> qs;
         for (double q : ip1::parse_numbers(o->qualities, "--qualities")) {
           if (q < 1 || q > 100 || q != std::floor(q))
             throw UsageError("--qualities wants whole numbers in 1..100");
           qs.push_back(int(q));
         }
         apply_common_options(o->common);
         const AnyImage in = read_input(o->in);
         // To what JPEG holds: 8-bit grey or RGB.
         Image<u8> img = in.visit([](const auto& i) -> Image<u8> {
           using T = typename std::decay_t<decltype(i)>::value_type;
           const int ch = i.channels() >= 3 ? 3 : 1;
           Image<u8> out(i.width(), i.height(), ch);
           const double scale = 255.0 / full_scale<T>();
           for (Index y = 0; y < i.height(); ++y)
             for (Index x = 0; x < i.width(); ++x)
               for (int c = 0; c < ch; ++c)
                 out.at(x, y, c) = saturate<u8>(double(i.at(x, y, c)) * scale);
           return out;
         });
         const cz::JpegStudyOptions base{.quality = o->quality, .subsample = !o->full_chroma};
         if (!o->out.empty()) {
           const auto bytes = cz::jpeg_study_encode(img.cview(), base);
           io::write_file_atomic(o->out,
                                 {reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()});
         }
         std::ostream& report = report_stream(o->out);
         report << fmt::format(
             "{}x{}x{}; study {}, libjpeg-turbo 4:2:0 (its default); sizes in bytes\n", img.width(),
             img.height(), img.channels(), o->full_chroma ? "4:4:4" : "4:2:0");
         report << fmt::format("{:>7} {:>10} {:>8} {:>7} {:>10} {:>8} {:>7}\n", "quality", "study",
                               "PSNR", "SSIM", "libjpeg", "PSNR", "SSIM");
         for (int q : qs) {
           cz::JpegStudyOptions so = base;
           so.quality = q;
           const auto ours = run_timed(fmt::format("jpeg-study q{}", q), o->common,
                                       [&] { return cz::jpeg_study_encode(img.cview(), so); });
           io::WriteOptions wo;
           wo.quality = q;
           const auto theirs = io::encode_image(AnyImage(img.clone()), io::ImageFormat::Jpeg, wo);
           const auto measure = [&](std::span<const std::byte> file) {
             const AnyImage d = io::decode_image(file, "jpeg-study");
             const auto& di = d.get<u8>();
             return std::pair{imgproc::psnr<u8>(img.cview(), di.cview()),
                              imgproc::ssim<u8>(img.cview(), di.cview())};
           };
           const auto [po, so_] =
               measure({reinterpret_cast<const std::byte*>(ours.data()), ours.size()});
           const auto [pt, st] = measure(theirs);
           report << fmt::format("{:>7} {:>10} {:>8.2f} {:>7.4f} {:>10} {:>8.2f} {:>7.4f}\n", q,
                                 ours.size(), po, so_, theirs.size(), pt, st);
         }
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_jpeg_study
