// EXIF through libexif 0.6: finding the block in each container format, then reading its
// tags. The block is a little TIFF file (a header and IFD0, with EXIF, GPS and
// interoperability sub-directories); libexif parses it and names and formats every tag.
//
// libexif's option FOLLOW_SPECIFICATION is turned off: it would "fix" a block by adding the
// mandatory tags it lacks, with made-up values (an orientation of 1 among them). Entries that
// are corrupt are skipped by libexif; a block whose TIFF header is not one is BadFormat.

#include <libexif/exif-data.h>
#include <libexif/exif-log.h>
#include <libexif/exif-tag.h>
#include <libexif/exif-utils.h>

#include <algorithm>
#include <cstdarg>
#include <cstring>
#include <memory>
#include <string>

#include "codec_common.hpp"
#include "exif_block.hpp"
#include "vc/io/exif.hpp"

namespace vc::io {
namespace detail {
namespace {

constexpr unsigned char kExifHeader[6] = {'E', 'x', 'i', 'f', 0, 0};

bool starts_with(std::span<const std::byte> s, const void* p, std::size_t n) {
  return s.size() >= n && std::memcmp(s.data(), p, n) == 0;
}

// JPEG: the APP1 segments before the first scan; the one starting "Exif\0\0".
std::span<const std::byte> jpeg_block(std::span<const std::byte> d) {
  std::size_t pos = 2;
  while (pos + 4 <= d.size()) {
    if (d[pos] != std::byte(0xff)) return {};
    const unsigned marker = unsigned(d[pos + 1]);
    if (marker == 0xff) {  // fill byte
      ++pos;
      continue;
    }
    if (marker == 0xd8 || (marker >= 0xd0 && marker <= 0xd7) || marker == 0x01) {
      pos += 2;
      continue;
    }
    if (marker == 0xda || marker == 0xd9) return {};  // start of scan / end: no EXIF
    const std::size_t len = std::size_t(unsigned(d[pos + 2]) << 8 | unsigned(d[pos + 3]));
    if (len < 2 || pos + 2 + len > d.size()) return {};
    const auto payload = d.subspan(pos + 4, len - 2);
    if (marker == 0xe1 && starts_with(payload, kExifHeader, 6)) return payload;
    pos += 2 + len;
  }
  return {};
}

// PNG: the eXIf chunk (PNG 1.5 extension; a TIFF header with no "Exif\0\0").
std::span<const std::byte> png_block(std::span<const std::byte> d) {
  std::size_t pos = 8;
  while (pos + 12 <= d.size()) {
    const std::uint64_t len = be32(d.data() + pos);
    if (len > d.size() - pos - 12) return {};
    if (std::memcmp(d.data() + pos + 4, "eXIf", 4) == 0) return d.subspan(pos + 8, len);
    if (std::memcmp(d.data() + pos + 4, "IDAT", 4) == 0 ||
        std::memcmp(d.data() + pos + 4, "IEND", 4) == 0)
      return {};  // eXIf must come before the image data
    pos += std::size_t(len) + 12;
  }
  return {};
}

// WebP: the EXIF chunk of an extended (VP8X) file.
std::span<const std::byte> webp_block(std::span<const std::byte> d) {
  std::size_t pos = 12;
  while (pos + 8 <= d.size()) {
    const std::uint64_t len = le32(d.data() + pos + 4);
    if (len > d.size() - pos - 8) return {};
    if (std::memcmp(d.data() + pos, "EXIF", 4) == 0) return d.subspan(pos + 8, len);
    pos += 8 + std::size_t(len) + (len & 1);
  }
  return {};
}

struct DataFree {
  void operator()(ExifData* e) const { exif_data_unref(e); }
};
struct LogFree {
  void operator()(ExifLog* l) const { exif_log_unref(l); }
};

void quiet_log(ExifLog*, ExifLogCode, const char*, const char*, va_list, void*) {}

std::optional<double> rational(ExifEntry* e, ExifByteOrder order, unsigned index = 0) {
  if (!e || index >= e->components) return std::nullopt;
  const std::size_t size = exif_format_get_size(e->format);
  if (e->size < (index + 1) * size) return std::nullopt;
  const unsigned char* p = e->data + index * size;
  switch (e->format) {
    case EXIF_FORMAT_RATIONAL: {
      const ExifRational r = exif_get_rational(p, order);
      if (r.denominator == 0) return std::nullopt;
      return double(r.numerator) / double(r.denominator);
    }
    case EXIF_FORMAT_SRATIONAL: {
      const ExifSRational r = exif_get_srational(p, order);
      if (r.denominator == 0) return std::nullopt;
      return double(r.numerator) / double(r.denominator);
    }
    case EXIF_FORMAT_SHORT:
      return double(exif_get_short(p, order));
    case EXIF_FORMAT_SSHORT:
      return double(exif_get_sshort(p, order));
    case EXIF_FORMAT_LONG:
      return double(exif_get_long(p, order));
    case EXIF_FORMAT_SLONG:
      return double(exif_get_slong(p, order));
    case EXIF_FORMAT_BYTE:
      return double(p[0]);
    default:
      return std::nullopt;
  }
}

std::string text(ExifEntry* e) {
  if (!e || e->format != EXIF_FORMAT_ASCII || !e->data) return {};
  std::string s(reinterpret_cast<const char*>(e->data), e->size);
  s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// Degrees, minutes, seconds (three rationals) and a reference letter, to signed degrees.
std::optional<double> gps_angle(ExifEntry* value, ExifEntry* ref, ExifByteOrder order,
                                char negative) {
  if (!value || value->components < 3) return std::nullopt;
  const auto d = rational(value, order, 0), m = rational(value, order, 1),
             s = rational(value, order, 2);
  if (!d || !m || !s) return std::nullopt;
  double deg = *d + *m / 60 + *s / 3600;
  const std::string r = text(ref);
  if (!r.empty() && r[0] == negative) deg = -deg;
  return deg;
}

struct CollectContext {
  Exif* out;
  const char* ifd;
  ExifIfd ifd_id;
};

}  // namespace

std::span<const std::byte> find_exif_block(std::span<const std::byte> file, ImageFormat f) {
  switch (f) {
    case ImageFormat::Jpeg:
      return jpeg_block(file);
    case ImageFormat::Png:
      return png_block(file);
    case ImageFormat::Webp:
      return webp_block(file);
    case ImageFormat::Tiff:
      return file;
    default:
      return {};
  }
}

int exif_orientation(std::span<const std::byte> block) {
  try {
    const Exif e = parse_exif(block, "");
    return e.orientation;
  } catch (const Error&) {
    return 1;  // a broken block does not stop the image from being read, as in OpenCV
  }
}

}  // namespace detail

Exif parse_exif(std::span<const std::byte> block, std::string_view name) {
  const detail::Source src{"parse_exif", name};
  std::span<const std::byte> tiff = block;
  if (detail::starts_with(tiff, detail::kExifHeader, 6)) tiff = tiff.subspan(6);
  if (!(detail::starts_with(tiff, "II*\0", 4) || detail::starts_with(tiff, "MM\0*", 4)))
    detail::bad_format(src, "EXIF block has no TIFF header");
  // libexif wants the "Exif\0\0" header in front of the TIFF structure.
  std::vector<unsigned char> buf(6 + tiff.size());
  std::memcpy(buf.data(), detail::kExifHeader, 6);
  std::memcpy(buf.data() + 6, tiff.data(), tiff.size());

  std::unique_ptr<ExifData, detail::DataFree> ed(exif_data_new());
  std::unique_ptr<ExifLog, detail::LogFree> log(exif_log_new());
  if (!ed || !log) detail::fail(ErrorCode::LimitExceeded, src, "out of memory for libexif");
  exif_log_set_func(log.get(), detail::quiet_log, nullptr);
  exif_data_log(ed.get(), log.get());
  exif_data_unset_option(ed.get(), EXIF_DATA_OPTION_FOLLOW_SPECIFICATION);
  exif_data_set_option(ed.get(), EXIF_DATA_OPTION_DONT_CHANGE_MAKER_NOTE);
  exif_data_load_data(ed.get(), buf.data(),
                      unsigned(std::min<std::size_t>(buf.size(), 0xffffffffu)));
  const ExifByteOrder order = exif_data_get_byte_order(ed.get());

  Exif out;
  auto get = [&](ExifIfd ifd, ::ExifTag tag) { return exif_content_get_entry(ed->ifd[ifd], tag); };
  if (auto o = detail::rational(get(EXIF_IFD_0, EXIF_TAG_ORIENTATION), order);
      o && *o >= 1 && *o <= 8)
    out.orientation = int(*o);
  out.make = detail::text(get(EXIF_IFD_0, EXIF_TAG_MAKE));
  out.model = detail::text(get(EXIF_IFD_0, EXIF_TAG_MODEL));
  out.software = detail::text(get(EXIF_IFD_0, EXIF_TAG_SOFTWARE));
  out.date_time_original = detail::text(get(EXIF_IFD_EXIF, EXIF_TAG_DATE_TIME_ORIGINAL));
  out.lens_model = detail::text(get(EXIF_IFD_EXIF, ::ExifTag(0xa434)));
  out.exposure_time_s = detail::rational(get(EXIF_IFD_EXIF, EXIF_TAG_EXPOSURE_TIME), order);
  out.f_number = detail::rational(get(EXIF_IFD_EXIF, EXIF_TAG_FNUMBER), order);
  out.iso = detail::rational(get(EXIF_IFD_EXIF, EXIF_TAG_ISO_SPEED_RATINGS), order);
  out.focal_length_mm = detail::rational(get(EXIF_IFD_EXIF, EXIF_TAG_FOCAL_LENGTH), order);
  out.exposure_bias_ev = detail::rational(get(EXIF_IFD_EXIF, EXIF_TAG_EXPOSURE_BIAS_VALUE), order);
  out.gps_latitude_deg =
      detail::gps_angle(get(EXIF_IFD_GPS, ::ExifTag(EXIF_TAG_GPS_LATITUDE)),
                        get(EXIF_IFD_GPS, ::ExifTag(EXIF_TAG_GPS_LATITUDE_REF)), order, 'S');
  out.gps_longitude_deg =
      detail::gps_angle(get(EXIF_IFD_GPS, ::ExifTag(EXIF_TAG_GPS_LONGITUDE)),
                        get(EXIF_IFD_GPS, ::ExifTag(EXIF_TAG_GPS_LONGITUDE_REF)), order, 'W');
  if (auto alt = detail::rational(get(EXIF_IFD_GPS, ::ExifTag(EXIF_TAG_GPS_ALTITUDE)), order)) {
    const auto below =
        detail::rational(get(EXIF_IFD_GPS, ::ExifTag(EXIF_TAG_GPS_ALTITUDE_REF)), order);
    out.gps_altitude_m = below && *below == 1 ? -*alt : *alt;
  }

  static const char* ifd_names[EXIF_IFD_COUNT] = {"0", "1", "EXIF", "GPS", "Interoperability"};
  for (int i = 0; i < EXIF_IFD_COUNT; ++i) {
    ExifContent* c = ed->ifd[i];
    if (!c) continue;
    for (unsigned k = 0; k < c->count; ++k) {
      ExifEntry* e = c->entries[k];
      if (!e) continue;
      char value[1024] = {};
      exif_entry_get_value(e, value, sizeof value);
      const char* tag_name = exif_tag_get_name_in_ifd(e->tag, ExifIfd(i));
      out.tags.push_back({ifd_names[i], std::uint16_t(e->tag),
                          tag_name ? tag_name : "Tag" + std::to_string(unsigned(e->tag)), value});
    }
  }
  return out;
}

std::optional<Exif> read_exif(std::span<const std::byte> file, std::string_view name) {
  const auto f = detect_format(file);
  if (!f) return std::nullopt;
  const auto block = detail::find_exif_block(file, *f);
  if (block.empty()) return std::nullopt;
  return parse_exif(block, name);
}

}  // namespace vc::io
