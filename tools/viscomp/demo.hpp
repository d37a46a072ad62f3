#pragma once
// The gallery of `viscomp demo`: every capability adds its pictures by registering a
// section from its own file (tools/viscomp/demo_<topic>.cpp):
//
//   static const bool registered = vc::cli::register_demo_section(
//       {"Image processing: thresholds", 40, [](vc::cli::DemoGallery& g) {
//          g.add("Otsu threshold of the test card", "otsu.png", image, "T = 117",
//                "viscomp threshold ip1_grey.png otsu.png --otsu");
//        }});
//
// `order` sorts the sections in the page; add() writes the image as PNG into the output
// folder and records it for out/index.html with its caption and the command that makes it.
// A command runs in the gallery folder on pictures the gallery holds (core_test_card.png, …)
// and writes exactly the picture shown (tests/cli/gallery_commands.sh runs every one); a
// figure without one is made by `viscomp demo --only '<section title>'`.

#include <functional>
#include <string>
#include <vector>

#include "vc/core/any_image.hpp"

namespace vc::cli {

class DemoGallery {
 public:
  virtual ~DemoGallery() = default;
  // Writes image to <out>/<file> (PNG unless the extension says otherwise) and lists it.
  virtual void add(const std::string& title, const std::string& file, const AnyImage& image,
                   const std::string& caption = {}, const std::string& command = {}) = 0;
  virtual const std::string& out_dir() const = 0;
};

struct DemoSection {
  std::string title;
  int order = 100;
  std::function<void(DemoGallery&)> make;
};

bool register_demo_section(DemoSection section);
// The registered sections in page order (by order, then title).
std::vector<DemoSection> demo_sections();

// The gallery's test card, RGB u8, for any section to process (demo_core.cpp): colour bars,
// grey and R/G/B ramps, a zone plate (cos(pi r^2 / (2 R)), reaching 0.5 cycles/pixel at its
// rim) and checkerboards of 16, 4 and 1 pixel. width >= 64 and height >= 64.
Image<u8> demo_test_card(Index width = 512, Index height = 384);

}  // namespace vc::cli
