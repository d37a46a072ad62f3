#pragma once
// Where the EXIF block of each format is (exif.cpp), for the orientation on read.

#include <cstddef>
#include <span>

#include "vc/io/image_io.hpp"

namespace vc::io::detail {

// The EXIF block of a file of format f (with or without its "Exif\0\0" header); empty when
// there is none. For TIFF it is the whole file (IFD0 is the TIFF's own first directory).
std::span<const std::byte> find_exif_block(std::span<const std::byte> file, ImageFormat f);
// The orientation tag of a block (1..8), or 1 when the block is absent or unreadable.
int exif_orientation(std::span<const std::byte> block);

}  // namespace vc::io::detail
