#pragma once
// Every image codec behind one table: the public entry points (image_io.cpp) find a codec by
// format and call it, so adding a format is one row here and no switch elsewhere.

#include <cstddef>
#include <span>
#include <vector>

#include "codec_common.hpp"

namespace vc::io::detail {

struct Codec {
  ImageFormat format;
  std::string_view name;  // in messages: "PNG"
  bool (*detect)(std::span<const std::byte> head);
  ImageInfo (*info)(std::span<const std::byte> data, const Source& src);
  // The first image (all = false) or every image of the file.
  std::vector<AnyImage> (*decode)(std::span<const std::byte> data, const Source& src, bool all);
  std::vector<std::byte> (*encode)(std::span<const AnyImage> images, const WriteOptions& options,
                                   const Target& dst);
  bool several;   // holds several images
  bool has_exif;  // orientation from an EXIF block (TIFF applies its own tag per page)
};

// In the order detection tries them.
std::span<const Codec> codecs();
const Codec& codec_for(ImageFormat f);

}  // namespace vc::io::detail
