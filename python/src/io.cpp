// viscomp.io: image files in every format, from paths and from bytes (vc::io).
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "vc/core/any_image.hpp"
#include "vc/core/convert.hpp"
#include "vc/io/compression/jpeg_study.hpp"
#include "vc/io/compression/study_codecs.hpp"
#include "vc/io/image_io.hpp"

namespace vc::python {

namespace {

py::array from_any(AnyImage&& img) {
  return img.visit([](auto& i) -> py::array { return to_numpy(std::move(i)); });
}

// An owning copy of an input, for the encoders that take AnyImage.
AnyImage to_any(const InputImage& in) {
  AnyImage out;
  dispatch<u8, u16, s16, f32>(in, [&](auto v) {
    using T = typename decltype(v)::element_type;
    Image<T> img(v.width(), v.height(), v.channels());
    copy<T>(v, img.view());
    out = AnyImage(std::move(img));
    return py::none();
  });
  return out;
}

io::ImageFormat format_named(std::string_view name, std::string_view op) {
  return parse_name<io::ImageFormat>(io::parse_image_format, name, op, "format",
                                     "png, jpeg, pnm, bmp, tiff, gif, webp, exr, ico");
}

// The keyword options of the writers, named as io::WriteOptions' fields.
io::WriteOptions write_options(const py::kwargs& kw, std::string_view op) {
  io::WriteOptions o;
  for (auto [key, value] : kw) {
    const std::string k = py::str(key);
    if (k == "format") {
      if (!value.is_none()) o.format = format_named(value.cast<std::string>(), op);
    } else if (k == "quality")
      o.quality = value.cast<int>();
    else if (k == "png_compression")
      o.png_compression = value.cast<int>();
    else if (k == "zip_level")
      o.zip_level = value.cast<int>();
    else if (k == "compression")
      o.compression = parse_name<io::Compression>(
          io::parse_compression, value.cast<std::string>(), op, "compression",
          "default, none, lzw, deflate, packbits, jpeg, rle, zips, zip, piz, pxr24, b44");
    else if (k == "lossless")
      o.lossless = value.cast<bool>();
    else if (k == "pnm_ascii")
      o.pnm_ascii = value.cast<bool>();
    else if (k == "pnm_bitmap")
      o.pnm_bitmap = value.cast<bool>();
    else if (k == "indexed")
      o.indexed = value.cast<bool>();
    else if (k == "exr_half")
      o.exr_half = value.cast<bool>();
    else if (k == "tiff_tile")
      o.tiff_tile = value.cast<int>();
    else if (k == "frame_delays_ms")
      o.frame_delays_ms = value.cast<std::vector<int>>();
    else if (k == "loop_count")
      o.loop_count = value.cast<int>();
    else if (k == "ico_png_from")
      o.ico_png_from = value.cast<int>();
    else if (k == "cursor")
      o.cursor = value.cast<bool>();
    else if (k == "hotspot_x")
      o.hotspot_x = value.cast<int>();
    else if (k == "hotspot_y")
      o.hotspot_y = value.cast<int>();
    else if (k != "bgr")
      throw py::type_error(std::string(op) + "() got an unexpected keyword argument '" + k + "'");
  }
  return o;
}

bool bgr_of(const py::kwargs& kw) {
  return kw.contains("bgr") && kw["bgr"].cast<bool>();
}

io::ReadOptions read_options(bool apply_orientation, std::size_t limit_bytes) {
  io::ReadOptions o;
  o.apply_orientation = apply_orientation;
  if (limit_bytes) o.limit_bytes = limit_bytes;
  return o;
}

py::object maybe_bgr(py::object arr, bool bgr) {
  return bgr ? swap_red_blue(std::move(arr)) : arr;
}

std::span<const std::byte> bytes_of(const py::buffer_info& b) {
  return {static_cast<const std::byte*>(b.ptr), std::size_t(b.size * b.itemsize)};
}

py::dict info_dict(const io::ImageInfo& i) {
  py::list delays;
  for (int d : i.delays_ms) delays.append(d);
  return py::dict("format"_a = std::string(io::to_string(i.format)), "width"_a = i.width,
                  "height"_a = i.height, "channels"_a = i.channels, "bit_depth"_a = i.bit_depth,
                  "images"_a = i.images, "orientation"_a = i.orientation, "delays_ms"_a = delays,
                  "loop_count"_a = i.loop_count);
}

std::vector<AnyImage> to_any_list(const py::sequence& images, std::string_view op, bool bgr) {
  std::vector<AnyImage> out;
  for (py::handle h : images) {
    py::object a = maybe_bgr(py::reinterpret_borrow<py::object>(h), bgr);
    out.push_back(to_any(InputImage(a, op, "images")));
  }
  return out;
}

}  // namespace

void bind_io(py::module_& m) {
  m.def(
      "read_image",
      [](const std::string& path, bool apply_orientation, std::size_t limit_bytes, bool bgr) {
        auto opts = read_options(apply_orientation, limit_bytes);
        AnyImage img = nogil([&] { return io::read_image(path, opts); });
        return maybe_bgr(from_any(std::move(img)), bgr);
      },
      "path"_a, py::kw_only(), "apply_orientation"_a = true, "limit_bytes"_a = 0, "bgr"_a = false,
      R"(Reads an image file (PNG, JPEG, PNM, BMP, TIFF, GIF, WebP, OpenEXR, ICO/CUR).

Returns an H×W (grey) or H×W×C array (RGB or RGBA order; bgr=True gives cv2's order) of
uint8, uint16, int16 or float32 as the file stores it. EXIF orientation is applied unless
apply_orientation=False. limit_bytes caps the decoded size (0: the library default).
Raises IoError (an OSError) when the file cannot be read and FormatError when it is corrupt.

>>> img = viscomp.io.read_image("photo.jpg"))");
  m.def(
      "read_images",
      [](const std::string& path, bool apply_orientation, std::size_t limit_bytes, bool bgr) {
        auto opts = read_options(apply_orientation, limit_bytes);
        auto imgs = nogil([&] { return io::read_images(path, opts); });
        py::list out;
        for (auto& i : imgs) out.append(maybe_bgr(from_any(std::move(i)), bgr));
        return out;
      },
      "path"_a, py::kw_only(), "apply_orientation"_a = true, "limit_bytes"_a = 0, "bgr"_a = false,
      R"(Reads every page, frame or entry of a file (TIFF pages, GIF/WebP frames, ICO entries) as a list of arrays.

>>> frames = viscomp.io.read_images("anim.gif"))");
  m.def(
      "decode_image",
      [](py::buffer data, const std::string& name, bool apply_orientation, std::size_t limit_bytes,
         bool bgr) {
        py::buffer_info b = data.request();
        auto opts = read_options(apply_orientation, limit_bytes);
        AnyImage img = nogil([&] { return io::decode_image(bytes_of(b), name, opts); });
        return maybe_bgr(from_any(std::move(img)), bgr);
      },
      "data"_a, "name"_a = "<bytes>", py::kw_only(), "apply_orientation"_a = true,
      "limit_bytes"_a = 0, "bgr"_a = false,
      R"(Decodes an image file held in memory (bytes, bytearray, memoryview or a uint8 array); the format is detected from its first bytes. `name` is used in error messages.

>>> img = viscomp.io.decode_image(open("a.png", "rb").read()))");
  m.def(
      "image_info",
      [](py::buffer data, const std::string& name) {
        py::buffer_info b = data.request();
        auto info = nogil([&] { return io::decode_info(bytes_of(b), name); });
        return info_dict(info);
      },
      "data"_a, "name"_a = "<bytes>",
      R"(The header of an image file in memory, as a dict: format, width, height, channels, bit_depth, images, orientation, delays_ms, loop_count.

>>> viscomp.io.image_info(open("a.png", "rb").read())["width"])");
  m.def(
      "write_image",
      [](const std::string& path, py::object img, const py::kwargs& kw) {
        auto opts = write_options(kw, "write_image");
        InputImage in(maybe_bgr(img, bgr_of(kw)), "write_image");
        dispatch<u8, u16, s16, f32>(in, [&](auto v) {
          using T = typename decltype(v)::element_type;
          nogil([&] { io::write_image<T>(path, v, opts); });
          return py::none();
        });
      },
      "path"_a, "img"_a,
      R"(Writes an array to an image file; the format comes from the extension (or format="png", ...).

Keyword options are io::WriteOptions' fields: quality (JPEG/WebP 1..100), png_compression,
zip_level, compression ("lzw", "deflate", "zip", "piz", ...), lossless (WebP), pnm_ascii,
pnm_bitmap, indexed, exr_half, tiff_tile, frame_delays_ms, loop_count, ico_png_from, cursor,
hotspot_x, hotspot_y; bgr=True for a cv2-ordered array. The file is written atomically
(a temporary file renamed into place). The array is read in place (no copy).

>>> viscomp.io.write_image("out.png", img))");
  m.def(
      "write_images",
      [](const std::string& path, const py::sequence& images, const py::kwargs& kw) {
        auto opts = write_options(kw, "write_images");
        auto list = to_any_list(images, "write_images", bgr_of(kw));
        nogil([&] { io::write_images(path, list, opts); });
      },
      "path"_a, "images"_a,
      R"(Writes several images to one file: TIFF pages, an animated GIF or WebP (frame_delays_ms, loop_count), or ICO/CUR entries.

>>> viscomp.io.write_images("anim.gif", frames, frame_delays_ms=[100] * len(frames)))");
  m.def(
      "encode_image",
      [](py::object img, const std::string& format, const py::kwargs& kw) {
        auto opts = write_options(kw, "encode_image");
        io::ImageFormat f = format_named(format, "encode_image");
        AnyImage any = to_any(InputImage(maybe_bgr(img, bgr_of(kw)), "encode_image"));
        auto bytes = nogil([&] { return io::encode_image(any, f, opts); });
        return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      },
      "img"_a, "format"_a,
      R"(Encodes an array as an image file in memory and returns the bytes (the options of write_image).

>>> data = viscomp.io.encode_image(img, "png"))");
}

void bind_channel_order(py::module_& m) {
  const char* doc =
      R"(Swaps the red and blue channels of an H×W×3 or H×W×4 array (cv2's BGR(A) <-> viscomp's RGB(A)); a copy. Other arrays are returned as they are.

>>> rgb = viscomp.bgr_to_rgb(cv2.imread("a.png")))";
  m.def("bgr_to_rgb", &swap_red_blue, "img"_a, doc);
  m.def("rgb_to_bgr", &swap_red_blue, "img"_a, doc);
}

void bind_io_compression(py::module_ m) {
  namespace cz = io::compression;
  const auto method_of = [](const std::string& name) {
    cz::Method mm{};
    if (!cz::parse_method(name, mm))
      throw_invalid("compression", "method", "must be \"rle\", \"huffman\" or \"lzw\"");
    return mm;
  };
  const auto bytes_of = [](const std::vector<std::uint8_t>& v) {
    return py::bytes(reinterpret_cast<const char*>(v.data()), v.size());
  };
  const auto view_of = [](const py::bytes& b) {
    const std::string_view sv = b;
    return std::vector<std::uint8_t>(sv.begin(), sv.end());
  };
  m.def(
      "encode",
      [=](const std::string& method, const py::bytes& data) {
        const auto in = view_of(data);
        return bytes_of(nogil([&] { return cz::encode(method_of(method), in); }));
      },
      "method"_a, "data"_a,
      R"(A study codec's stream of data (bytes): "rle" (PCX), "huffman" (canonical) or "lzw" (GIF's).

>>> coded = viscomp.io.compression.encode("lzw", pixels.tobytes()))");
  m.def(
      "decode",
      [=](const std::string& method, const py::bytes& stream, std::size_t max_bytes) {
        const auto in = view_of(stream);
        return bytes_of(nogil([&] { return cz::decode(method_of(method), in, max_bytes); }));
      },
      "method"_a, "stream"_a, "max_bytes"_a = cz::kDefaultMaxBytes,
      "The bytes a study codec's stream holds; FormatError for a bad stream, LimitError beyond "
      "max_bytes.\n\n>>> data = viscomp.io.compression.decode(\"lzw\", coded)");
  m.def(
      "huffman_code_lengths",
      [=](const py::bytes& data) { return cz::huffman_code_lengths(view_of(data)); }, "data"_a,
      "The Huffman code length (bits, at most 15; 0 when absent) of each byte value 0..255.");
  m.def(
      "jpeg_study_encode",
      [=](py::object img, int quality, bool subsample) {
        InputImage in(img, "jpeg_study_encode");
        cz::JpegStudyOptions o{.quality = quality, .subsample = subsample};
        return dispatch<u8>(in, [&](auto v) -> py::object {
          return bytes_of(nogil([&] { return cz::jpeg_study_encode(v, o); }));
        });
      },
      "img"_a, "quality"_a = 75, "subsample"_a = true,
      R"(The study JPEG encoder's baseline file (bytes) of a grey or RGB uint8 image: YCbCr, 4:2:0 (or 4:4:4), DCT, libjpeg's quantisation tables, Annex K Huffman tables.

>>> open("study.jpg", "wb").write(viscomp.io.compression.jpeg_study_encode(img, 50)))");
  m.def(
      "quant_table",
      [](bool chroma, int quality) {
        const auto q = cz::quant_table(chroma, quality);
        py::array_t<std::int32_t> out({8, 8});
        std::copy(q.begin(), q.end(), out.mutable_data());
        return out;
      },
      "chroma"_a, "quality"_a,
      "The 8×8 quantisation table (Annex K scaled by libjpeg's quality rule).");
  for (const int dir : {0, 1, 2})
    m.def(
        dir == 0   ? "dct8x8"
        : dir == 1 ? "idct8x8"
                   : "dct8x8_reference",
        [dir](py::array_t<float, py::array::c_style | py::array::forcecast> block) {
          if (block.ndim() != 2 || block.shape(0) != 8 || block.shape(1) != 8)
            throw_invalid("dct8x8", "block", "must be an 8×8 array");
          cz::Block b;
          std::copy(block.data(), block.data() + 64, b.begin());
          const cz::Block r = dir == 0   ? cz::dct8x8(b)
                              : dir == 1 ? cz::idct8x8(b)
                                         : cz::dct8x8_reference(b);
          py::array_t<float> out({8, 8});
          std::copy(r.begin(), r.end(), out.mutable_data());
          return out;
        },
        "block"_a,
        dir == 0   ? "The 8×8 DCT-II of T.81 (separable), float32."
        : dir == 1 ? "The inverse 8×8 DCT, float32."
                   : "The 8×8 DCT as the double sum T.81 writes, float32.");
}

}  // namespace vc::python
