#pragma once
// EXIF metadata (JEITA CP-3451, the TIFF 6.0 tag structure inside an image file) through
// libexif: the camera, exposure, GPS and orientation tags of a photograph.
//
//   std::optional<vc::io::Exif> e = vc::io::read_exif(bytes, "photo.jpg");
//   if (e && e->exposure_time_s) std::printf("1/%.0f s\n", 1 / *e->exposure_time_s);
//
// Where the block is found: JPEG APP1 "Exif\0\0", PNG eXIf chunk, WebP "EXIF" chunk, and a
// TIFF file's own first directory (with its EXIF and GPS sub-directories).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vc/core/any_image.hpp"

namespace vc::io {

struct ExifField {
  std::string ifd;  // "0", "1", "EXIF", "GPS", "Interoperability"
  std::uint16_t id = 0;
  std::string name;   // libexif's name, e.g. "ExposureTime"
  std::string value;  // libexif's text for it, e.g. "1/125 sec."
};

struct Exif {
  int orientation = 1;  // 1..8 (TIFF 6.0 tag 274); 1 is upright
  std::string make, model, software, date_time_original, lens_model;
  std::optional<double> exposure_time_s, f_number, iso, focal_length_mm, exposure_bias_ev;
  // Signed decimal degrees (south and west negative) and metres above sea level.
  std::optional<double> gps_latitude_deg, gps_longitude_deg, gps_altitude_m;
  std::vector<ExifField> tags;  // every tag, in file order
};

// The EXIF block of an image file of any format; nullopt when there is none. A block that is
// present but corrupt is BadFormat naming `name`.
std::optional<Exif> read_exif(std::span<const std::byte> file, std::string_view name);
// A block as stored: "Exif\0\0" followed by a TIFF header, or the TIFF header alone.
Exif parse_exif(std::span<const std::byte> block, std::string_view name);

// Turns an image upright for an EXIF orientation of 1..8 (2: mirrored, 3: rotated 180°,
// 4: flipped, 5: transposed, 6: rotated 90° clockwise to view, 7: transverse, 8: 90°
// anticlockwise), as cv::imread and Pillow's exif_transpose do. Orientation 1 returns the
// image as it is; other values are InvalidArgument.
AnyImage apply_orientation(AnyImage image, int orientation);

}  // namespace vc::io
