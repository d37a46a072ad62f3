// viscomp noise IN OUT (--salt-pepper P | --gaussian SIGMA) --seed S: seeded synthetic noise,
// the same bytes on every machine and thread count.
#include <cstdint>
#include <memory>

#include "command.hpp"
#include "vc/imgproc/noise.hpp"

namespace vc::cli::cmd_noise {
namespace {

struct NoiseOptions {
  std::string in, out;
  double salt_pepper = 0, gaussian = 0;
  std::uint64_t seed = 0;
  CommonOptions common;
};

const bool registered = register_command(
    {"noise", Chapter::Filters, "Add salt-and-pepper or Gaussian noise from a seed",
     "viscomp noise in.png out.png --gaussian 10 --seed 42   |   --salt-pepper 0.05 --seed 1",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<NoiseOptions>();
       app.add_option("IN", o->in, "Input image ('-' for stdin)")->required();
       app.add_option("OUT", o->out, "Output image ('-' for stdout)")->required();
       auto* sp = app.add_option("--salt-pepper", o->salt_pepper,
                                 "Probability that a pixel becomes black or white (0..1)");
       auto* g = app.add_option("--gaussian", o->gaussian,
                                "Standard deviation of additive Gaussian noise (pixel units)");
       app.add_option("--seed", o->seed, "Seed of the generator (default 0)");
       add_common_options(app, o->common);
       return [o, sp, g] {
         apply_common_options(o->common);
         if ((sp->count() > 0) == (g->count() > 0))
           throw UsageError("give exactly one of --salt-pepper, --gaussian");
         AnyImage image = read_input(o->in);
         AnyImage result = run_timed("noise", o->common, [&] {
           return image.visit([&](const auto& img) -> AnyImage {
             using T = typename std::decay_t<decltype(img)>::value_type;
             return sp->count() ? imgproc::add_salt_pepper<T>(img.view(), o->salt_pepper, o->seed)
                                : imgproc::add_gaussian_noise<T>(img.view(), o->gaussian, o->seed);
           });
         });
         write_output(o->out, result);
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_noise
