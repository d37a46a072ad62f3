// viscomp.imgproc, shapes and regions: morphology, connected components with statistics,
// Hough lines and segments, template matching (vc::imgproc's morphology, structuring_element,
// connected_components, hough_lines, hough_lines_p, template_match).
#include <string>
#include <vector>

#include "arrays.hpp"
#include "vc/core/border.hpp"
#include "vc/imgproc/connected_components.hpp"
#include "vc/imgproc/contour_measures.hpp"
#include "vc/imgproc/find_contours.hpp"
#include "vc/imgproc/hough_circles.hpp"
#include "vc/imgproc/hough_lines.hpp"
#include "vc/imgproc/hough_lines_p.hpp"
#include "vc/imgproc/morphology.hpp"
#include "vc/imgproc/structuring_element.hpp"
#include "vc/imgproc/template_match.hpp"

namespace vc::python {

namespace {

// An N×2 array of (x, y) vertices (any integer-valued dtype, or a list of pairs).
std::vector<raster::Point> points_of(py::handle obj, std::string_view op) {
  auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || (a.size() > 0 && (a.ndim() != 2 || a.shape(1) != 2)))
    throw_invalid(op, "contour", "must be an N×2 array of (x, y) points");
  std::vector<raster::Point> pts(std::size_t(a.size() / 2));
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = {a.data()[2 * i], a.data()[2 * i + 1]};
  return pts;
}

py::array points_array(const std::vector<raster::Point>& pts) {
  py::array_t<std::int32_t> out({py::ssize_t(pts.size()), py::ssize_t(2)});
  auto r = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    r(py::ssize_t(i), 0) = std::int32_t(pts[i].x);
    r(py::ssize_t(i), 1) = std::int32_t(pts[i].y);
  }
  return out;
}

// A structuring element: a 2-D array (non-zero = in the element; -1 = "must be background"
// for hitmiss) with its centre as the anchor, or an int k for a k × k rectangle.
ip::StructuringElement element_of(py::handle se, std::string_view op) {
  if (py::isinstance<py::int_>(se)) {
    const Index k = se.cast<Index>();
    return ip::structuring_element(ip::MorphShape::Rect, k, k);
  }
  auto a = py::array_t<std::int8_t, py::array::c_style | py::array::forcecast>::ensure(se);
  if (!a || a.ndim() != 2 || a.size() == 0)
    throw_invalid(op, "se", "must be an int or a non-empty 2-D array");
  ip::StructuringElement out;
  out.width = Index(a.shape(1));
  out.height = Index(a.shape(0));
  out.anchor = {int(out.width / 2), int(out.height / 2)};
  out.values.assign(a.data(), a.data() + a.size());
  return out;
}

py::array element_array(const ip::StructuringElement& se) {
  py::array_t<std::uint8_t> out({py::ssize_t(se.height), py::ssize_t(se.width)});
  for (std::size_t i = 0; i < se.values.size(); ++i)
    out.mutable_data()[i] = std::uint8_t(se.values[i] != 0);
  return out;
}

ip::MatchMethod match_method(const std::string& name) {
  return parse_name<ip::MatchMethod>(
      ip::parse_match_method, name, "match_template", "method",
      "sqdiff, sqdiff_normed, ccorr, ccorr_normed, ccoeff, ccoeff_normed, sad");
}

}  // namespace

void bind_imgproc_regions(py::module_& m) {
  m.def(
      "structuring_element",
      [](const std::string& shape, Index width, Index height) {
        const auto s = choose<ip::MorphShape>(shape, "structuring_element", "shape",
                                              {{"rect", ip::MorphShape::Rect},
                                               {"cross", ip::MorphShape::Cross},
                                               {"ellipse", ip::MorphShape::Ellipse}});
        return element_array(ip::structuring_element(s, width, height));
      },
      "shape"_a, "width"_a, "height"_a,
      "A uint8 0/1 element \"rect\", \"cross\" or \"ellipse\" of width × height, as "
      "cv2.getStructuringElement.\n\n>>> se = viscomp.imgproc.structuring_element(\"ellipse\", 5, "
      "5)");
  m.def(
      "disk", [](Index r) { return element_array(ip::disk(r)); }, "radius"_a,
      "skimage.morphology.disk(radius) as a uint8 0/1 array.\n\n>>> se = viscomp.imgproc.disk(3)");
  m.def(
      "diamond", [](Index r) { return element_array(ip::diamond(r)); }, "radius"_a,
      "skimage.morphology.diamond(radius) as a uint8 0/1 array.\n\n>>> se = "
      "viscomp.imgproc.diamond(2)");
  m.def(
      "morphology",
      [](py::object img, const std::string& op, py::object se, int iterations,
         const std::string& border, py::object border_value) {
        InputImage in(img, "morphology");
        auto mop = parse_name<ip::MorphOp>(
            ip::parse_morph_op, op, "morphology", "op",
            "erode, dilate, open, close, gradient, tophat, blackhat, hitmiss, boundary");
        ip::StructuringElement e = element_of(se, "morphology");
        ip::MorphBorder b;
        b.mode = border_named(border, "morphology");
        if (!border_value.is_none()) b.value = border_value.cast<double>();
        return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::morphology(v, mop, e, iterations, b); }), in);
        });
      },
      "img"_a, "op"_a, "se"_a = 3, "iterations"_a = 1, py::kw_only(), "border"_a = "constant",
      "border_value"_a = py::none(),
      R"(Morphology with a flat structuring element, as cv2.morphologyEx (erode and dilate as cv2.erode/dilate): op "erode", "dilate", "open", "close", "gradient", "tophat", "blackhat", "hitmiss", "boundary". se: a 2-D array (non-zero in the element, anchored at its centre) or k for a k × k rectangle. The default border never wins (OpenCV's). uint8, uint16, int16, float32.

>>> opened = viscomp.imgproc.morphology(mask, "open", viscomp.imgproc.disk(2)))");
  m.def(
      "erode",
      [](py::object img, py::object se, int iterations) {
        InputImage in(img, "erode");
        ip::StructuringElement e = element_of(se, "erode");
        return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
          return like_input(
              nogil([&] { return ip::morphology(v, ip::MorphOp::Erode, e, iterations); }), in);
        });
      },
      "img"_a, "se"_a = 3, "iterations"_a = 1,
      "Erosion (the minimum over the element), as cv2.erode.\n\n>>> thin = "
      "viscomp.imgproc.erode(mask, 3)");
  m.def(
      "dilate",
      [](py::object img, py::object se, int iterations) {
        InputImage in(img, "dilate");
        ip::StructuringElement e = element_of(se, "dilate");
        return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
          return like_input(
              nogil([&] { return ip::morphology(v, ip::MorphOp::Dilate, e, iterations); }), in);
        });
      },
      "img"_a, "se"_a = 3, "iterations"_a = 1,
      "Dilation (the maximum over the element), as cv2.dilate.\n\n>>> thick = "
      "viscomp.imgproc.dilate(mask, 3)");

  m.def(
      "connected_components",
      [](py::object img, int connectivity) {
        InputImage in(img, "connected_components");
        check_channels(in, 1, 1);
        if (connectivity != 4 && connectivity != 8)
          throw_invalid("connected_components", "connectivity", "must be 4 or 8");
        return dispatch<u8>(in, [&](auto v) -> py::object {
          auto c =
              nogil([&] { return ip::connected_components(v, ip::Connectivity(connectivity)); });
          const auto n = py::ssize_t(c.stats.size());
          py::array_t<std::int32_t> stats({n, py::ssize_t(5)});
          py::array_t<double> centroids({n, py::ssize_t(2)});
          auto s = stats.mutable_unchecked<2>();
          auto ct = centroids.mutable_unchecked<2>();
          for (py::ssize_t i = 0; i < n; ++i) {
            const auto& st = c.stats[std::size_t(i)];
            s(i, 0) = std::int32_t(st.left);
            s(i, 1) = std::int32_t(st.top);
            s(i, 2) = std::int32_t(st.width);
            s(i, 3) = std::int32_t(st.height);
            s(i, 4) = std::int32_t(st.area);
            ct(i, 0) = st.cx;
            ct(i, 1) = st.cy;
          }
          return py::make_tuple(py::int_(c.count), to_numpy(std::move(c.labels)), stats, centroids);
        });
      },
      "img"_a, "connectivity"_a = 8,
      R"(Labels the non-zero pixels of a grey uint8 image, as cv2.connectedComponentsWithStats: returns (count, labels int32 H×W, stats int32 count×5 of left, top, width, height, area, centroids float64 count×2), label 0 the background, numbered as OpenCV 4.6 numbers them.

>>> n, labels, stats, centroids = viscomp.imgproc.connected_components(mask))");
  m.def(
      "label_colours",
      [](py::object labels) {
        InputImage in(labels, "label_colours", "labels");
        return dispatch<s32>(in, [&](auto v) -> py::object {
          return to_numpy(nogil([&] { return ip::label_colours(v); }));
        });
      },
      "labels"_a,
      "An RGB picture of an int32 label image (background black, each label its own "
      "colour).\n\n>>> pic = viscomp.imgproc.label_colours(labels)");

  m.def(
      "hough_lines",
      [](py::object edges, double rho, double theta, int threshold, double srn, double stn,
         double min_theta, double max_theta) {
        InputImage in(edges, "hough_lines", "edges");
        ip::HoughLinesOptions o{rho, theta, threshold, srn, stn, min_theta, max_theta};
        return dispatch<u8>(in, [&](auto v) -> py::object {
          auto lines = nogil([&] { return ip::hough_lines(v, o); });
          py::array_t<float> out({py::ssize_t(lines.size()), py::ssize_t(3)});
          auto r = out.mutable_unchecked<2>();
          for (std::size_t i = 0; i < lines.size(); ++i) {
            r(py::ssize_t(i), 0) = lines[i].rho;
            r(py::ssize_t(i), 1) = lines[i].theta;
            r(py::ssize_t(i), 2) = float(lines[i].votes);
          }
          return out;
        });
      },
      "edges"_a, "rho"_a = 1.0, "theta"_a = 3.14159265358979323846 / 180, "threshold"_a = 100,
      py::kw_only(), "srn"_a = 0.0, "stn"_a = 0.0, "min_theta"_a = 0.0,
      "max_theta"_a = 3.14159265358979323846,
      R"(Standard Hough transform for lines, as cv2.HoughLinesWithAccumulator: an N×3 float32 array of (rho, theta, votes), most votes first.

>>> lines = viscomp.imgproc.hough_lines(edges, 1, numpy.pi / 180, 80))");
  m.def(
      "hough_lines_p",
      [](py::object edges, double rho, double theta, int threshold, double min_length,
         double max_gap) {
        InputImage in(edges, "hough_lines_p", "edges");
        ip::HoughLinesPOptions o;
        o.rho = rho;
        o.theta = theta;
        o.threshold = threshold;
        o.min_length = min_length;
        o.max_gap = max_gap;
        return dispatch<u8>(in, [&](auto v) -> py::object {
          auto segs = nogil([&] { return ip::hough_lines_p(v, o); });
          py::array_t<std::int32_t> out({py::ssize_t(segs.size()), py::ssize_t(4)});
          auto r = out.mutable_unchecked<2>();
          for (std::size_t i = 0; i < segs.size(); ++i) {
            const auto j = py::ssize_t(i);
            r(j, 0) = segs[i].x0;
            r(j, 1) = segs[i].y0;
            r(j, 2) = segs[i].x1;
            r(j, 3) = segs[i].y1;
          }
          return out;
        });
      },
      "edges"_a, "rho"_a = 1.0, "theta"_a = 3.14159265358979323846 / 180, "threshold"_a = 50,
      py::kw_only(), "min_length"_a = 0.0, "max_gap"_a = 0.0,
      R"(Probabilistic Hough transform for segments, as cv2.HoughLinesP (same random sequence): an N×4 int32 array of (x0, y0, x1, y1).

>>> segs = viscomp.imgproc.hough_lines_p(edges, threshold=40, min_length=20, max_gap=3))");

  m.def(
      "hough_circles",
      [](py::object img, const std::string& method, double dp, double min_dist, double param1,
         double param2, int min_radius, int max_radius) {
        InputImage in(img, "hough_circles");
        ip::HoughCirclesOptions o;
        o.method =
            choose<ip::HoughCirclesMethod>(method, "hough_circles", "method",
                                           {{"gradient", ip::HoughCirclesMethod::Gradient},
                                            {"gradient_alt", ip::HoughCirclesMethod::GradientAlt}});
        o.dp = dp, o.min_dist = min_dist, o.param1 = param1, o.param2 = param2;
        o.min_radius = min_radius, o.max_radius = max_radius;
        return dispatch<u8>(in, [&](auto v) -> py::object {
          auto circles = nogil([&] { return ip::hough_circles(v, o); });
          py::array_t<float> out({py::ssize_t(circles.size()), py::ssize_t(4)});
          auto r = out.mutable_unchecked<2>();
          for (std::size_t i = 0; i < circles.size(); ++i) {
            const auto j = py::ssize_t(i);
            r(j, 0) = circles[i].x, r(j, 1) = circles[i].y, r(j, 2) = circles[i].r;
            r(j, 3) = float(circles[i].votes);
          }
          return out;
        });
      },
      "img"_a, "method"_a = "gradient", "dp"_a = 1.0, "min_dist"_a = 20.0, py::kw_only(),
      "param1"_a = 100.0, "param2"_a = 100.0, "min_radius"_a = 0, "max_radius"_a = 0,
      R"(Circles as cv2.HoughCircles (HOUGH_GRADIENT or HOUGH_GRADIENT_ALT, the same circles in the same order): an N×4 float32 array of (x, y, r, votes) on a grey uint8 image.

>>> circles = viscomp.imgproc.hough_circles(grey, "gradient", 1.5, 20, param1=100, param2=30))");

  m.def(
      "find_contours",
      [](py::object img, const std::string& mode, const std::string& method,
         std::pair<Index, Index> offset) {
        InputImage in(img, "find_contours");
        const auto cm = parse_name<ip::ContourMode>(ip::parse_contour_mode, mode, "find_contours",
                                                    "mode", "external, list, ccomp, tree");
        const auto ca = parse_name<ip::ContourApprox>(ip::parse_contour_approx, method,
                                                      "find_contours", "method", "none, simple");
        return dispatch<u8>(in, [&](auto v) -> py::object {
          auto c = nogil([&] {
            return ip::find_contours(v, cm, ca, {offset.first, offset.second});
          });
          py::list contours;
          for (const auto& pts : c.contours) contours.append(points_array(pts));
          py::array_t<std::int32_t> h({py::ssize_t(c.hierarchy.size()), py::ssize_t(4)});
          auto r = h.mutable_unchecked<2>();
          for (std::size_t i = 0; i < c.hierarchy.size(); ++i)
            for (int k = 0; k < 4; ++k) r(py::ssize_t(i), k) = c.hierarchy[i][std::size_t(k)];
          return py::make_tuple(contours, h);
        });
      },
      "mask"_a, "mode"_a = "tree", "method"_a = "none", py::kw_only(),
      "offset"_a = std::pair<Index, Index>{0, 0},
      R"(Contours of a binary uint8 mask (non-zero is foreground), as cv2.findContours with the same points, order and hierarchy: (contours, hierarchy), contours a list of N×2 int32 arrays of (x, y) (cv2's are N×1×2), hierarchy a K×4 int32 array of [next, previous, first_child, parent] (cv2's is 1×K×4). mode "external", "list", "ccomp" or "tree"; method "none" or "simple".

>>> contours, hierarchy = viscomp.imgproc.find_contours(mask, "tree", "simple"))");
  m.def(
      "contour_area",
      [](py::object c, bool oriented) {
        return ip::contour_area(points_of(c, "contour_area"), oriented);
      },
      "contour"_a, "oriented"_a = false,
      "Area of a closed polygon (N×2 points), as cv2.contourArea; signed with oriented.");
  m.def(
      "arc_length",
      [](py::object c, bool closed) { return ip::arc_length(points_of(c, "arc_length"), closed); },
      "curve"_a, "closed"_a, "Length of a polyline (N×2 points), closed or not, as cv2.arcLength.");
  m.def(
      "bounding_rect",
      [](py::object c) {
        const Rect r = ip::bounding_rect(points_of(c, "bounding_rect"));
        return py::make_tuple(r.x, r.y, r.width, r.height);
      },
      "points"_a, "The smallest rectangle (x, y, w, h) holding the points, as cv2.boundingRect.");
  m.def(
      "point_polygon_test",
      [](py::object c, std::pair<double, double> pt, bool measure_dist) {
        return ip::point_polygon_test(points_of(c, "point_polygon_test"), {pt.first, pt.second},
                                      measure_dist);
      },
      "contour"_a, "pt"_a, "measure_dist"_a,
      "Where pt = (x, y) lies against a closed polygon, as cv2.pointPolygonTest: +1 inside, -1 "
      "outside, 0 on it; with measure_dist the signed distance to the nearest edge.");

  m.def(
      "match_template",
      [](py::object img, py::object templ, const std::string& method) {
        InputImage in(img, "match_template"), t(templ, "match_template", "templ");
        auto mm = match_method(method);
        return dispatch<u8, f32>(in, [&](auto v) -> py::object {
          using T = elem_t<decltype(v)>;
          if (t.depth() != in.depth()) throw_dtype(t, {in.depth()});
          return to_numpy(nogil([&] { return ip::match_template<T>(v, t.view<T>(), mm); }));
        });
      },
      "img"_a, "templ"_a, "method"_a = "ccoeff_normed",
      R"(Template matching scores (float32, (H - h + 1) × (W - w + 1)), as cv2.matchTemplate: method "sqdiff", "sqdiff_normed", "ccorr", "ccorr_normed", "ccoeff", "ccoeff_normed" or "sad". uint8, float32.

>>> scores = viscomp.imgproc.match_template(img, patch))");
}

}  // namespace vc::python
