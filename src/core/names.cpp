// Names of the core enums, for messages and the CLI.
#include "vc/core/border.hpp"
#include "vc/core/pixel.hpp"

namespace vc {

std::string_view to_string(Depth d) {
  switch (d) {
    case Depth::U8: return "u8";
    case Depth::U16: return "u16";
    case Depth::S16: return "s16";
    case Depth::F32: return "f32";
    case Depth::S32: return "s32";
  }
  return "?";
}

std::string_view to_string(Border mode) {
  switch (mode) {
    case Border::Constant: return "constant";
    case Border::Replicate: return "replicate";
    case Border::Reflect: return "reflect";
    case Border::Reflect101: return "reflect101";
    case Border::Wrap: return "wrap";
  }
  return "?";
}

std::optional<Border> parse_border(std::string_view name) {
  if (name == "constant") return Border::Constant;
  if (name == "replicate") return Border::Replicate;
  if (name == "reflect") return Border::Reflect;
  if (name == "reflect101" || name == "reflect-101" || name == "default") return Border::Reflect101;
  if (name == "wrap") return Border::Wrap;
  return std::nullopt;
}

}  // namespace vc
