// glu_tess_bench [--runs N]: GLU's polygon tessellator through the C API, viscomp's
// libviscomp-gl against Mesa's libGLU, in one process: both libraries are opened with
// dlopen(RTLD_LOCAL) (they export the same glu* names) and each polygon is tessellated by one
// and then the other, alternately, so that a slow spell of the shared machine falls on both.
// The callbacks count what they are given (no drawing: the tessellator alone, which needs no GL
// context). Prints per polygon the median time of each side, the first call's, and the ratio
// ours / Mesa (< 1: viscomp faster). Both tessellators run on the calling thread only.
#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using GLenum = unsigned;
constexpr GLenum kBegin = 100100, kVertex = 100101, kEnd = 100102, kError = 100103,
                 kCombine = 100105, kWindingRule = 100140, kOdd = 100130, kNonzero = 100131;

using Fn = void (*)();
struct Glu {
  void* lib = nullptr;
  void* (*NewTess)();
  void (*DeleteTess)(void*);
  void (*TessCallback)(void*, GLenum, Fn);
  void (*TessProperty)(void*, GLenum, double);
  void (*TessBeginPolygon)(void*, void*);
  void (*TessBeginContour)(void*);
  void (*TessVertex)(void*, double*, void*);
  void (*TessEndContour)(void*);
  void (*TessEndPolygon)(void*);
};

template <class T>
void sym(void* lib, const char* name, T& out) {
  void* p = dlsym(lib, name);
  if (!p) {
    std::fprintf(stderr, "glu_tess_bench: %s not found\n", name);
    std::exit(1);
  }
  out = reinterpret_cast<T>(p);
}

Glu open_glu(const char* path) {
  Glu g;
  g.lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!g.lib) {
    std::fprintf(stderr, "glu_tess_bench: %s\n", dlerror());
    std::exit(1);
  }
  sym(g.lib, "gluNewTess", g.NewTess);
  sym(g.lib, "gluDeleteTess", g.DeleteTess);
  sym(g.lib, "gluTessCallback", g.TessCallback);
  sym(g.lib, "gluTessProperty", g.TessProperty);
  sym(g.lib, "gluTessBeginPolygon", g.TessBeginPolygon);
  sym(g.lib, "gluTessBeginContour", g.TessBeginContour);
  sym(g.lib, "gluTessVertex", g.TessVertex);
  sym(g.lib, "gluTessEndContour", g.TessEndContour);
  sym(g.lib, "gluTessEndPolygon", g.TessEndPolygon);
  return g;
}

long vertices_seen = 0, errors_seen = 0;
std::vector<std::vector<double>> combined;  // storage for the combine callback's vertices

void on_begin(GLenum) {}
void on_vertex(void*) {
  ++vertices_seen;
}
void on_end() {}
void on_error(GLenum) {
  ++errors_seen;
}
void on_combine(double c[3], void* [4], float[4], void** out) {
  combined.push_back({c[0], c[1], c[2]});
  *out = combined.back().data();
}

using Contours = std::vector<std::vector<double>>;  // x, y, z triples

// A star of n points, radii 1 and 0.55 alternating (concave, no crossings).
Contours star(int n) {
  Contours c(1);
  for (int i = 0; i < 2 * n; ++i) {
    const double a = M_PI * i / n, r = i % 2 ? 0.55 : 1.0;
    c[0].insert(c[0].end(), {r * std::cos(a), r * std::sin(a), 0.0});
  }
  return c;
}

// A disc of `outer` points with `holes` × `holes` square-ish holes of `hole_points` points.
Contours disc_with_holes(int outer, int holes, int hole_points) {
  Contours c(1);
  for (int i = 0; i < outer; ++i) {
    const double a = 2 * M_PI * i / outer;
    c[0].insert(c[0].end(), {std::cos(a), std::sin(a), 0.0});
  }
  for (int hy = 0; hy < holes; ++hy)
    for (int hx = 0; hx < holes; ++hx) {
      const double cx = -0.55 + 1.1 * (hx + 0.5) / holes, cy = -0.55 + 1.1 * (hy + 0.5) / holes;
      const double r = 0.35 / holes;
      c.emplace_back();
      for (int i = 0; i < hole_points; ++i) {  // clockwise
        const double a = -2 * M_PI * i / hole_points;
        c.back().insert(c.back().end(), {cx + r * std::cos(a), cy + r * std::sin(a), 0.0});
      }
    }
  return c;
}

// The star polygon {n/k}: n points joined every k-th, crossing itself n (k - 1) times.
Contours star_polygon(int n, int k) {
  Contours c(1);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * double(i * k % n) / n + 0.1;
    c[0].insert(c[0].end(), {std::cos(a), std::sin(a), 0.0});
  }
  return c;
}

double run(const Glu& g, Contours& c, GLenum rule, bool combine) {
  void* t = g.NewTess();
  g.TessCallback(t, kBegin, reinterpret_cast<Fn>(on_begin));
  g.TessCallback(t, kVertex, reinterpret_cast<Fn>(on_vertex));
  g.TessCallback(t, kEnd, reinterpret_cast<Fn>(on_end));
  g.TessCallback(t, kError, reinterpret_cast<Fn>(on_error));
  if (combine) g.TessCallback(t, kCombine, reinterpret_cast<Fn>(on_combine));
  g.TessProperty(t, kWindingRule, rule);
  combined.clear();
  combined.reserve(1 << 20);
  const auto t0 = std::chrono::steady_clock::now();
  g.TessBeginPolygon(t, nullptr);
  for (auto& contour : c) {
    g.TessBeginContour(t);
    for (std::size_t i = 0; i + 2 < contour.size(); i += 3)
      g.TessVertex(t, &contour[i], &contour[i]);
    g.TessEndContour(t);
  }
  g.TessEndPolygon(t);
  const auto t1 = std::chrono::steady_clock::now();
  g.DeleteTess(t);
  return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 9;
  for (int i = 1; i + 1 < argc; i += 2)
    if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
  if (runs < 1) {
    std::fprintf(stderr, "usage: glu_tess_bench [--runs N]\n");
    return 2;
  }
  Glu sides[2] = {open_glu(VC_CAPI_LIBRARY), open_glu("libGLU.so.1")};
  struct Case {
    const char* name;
    Contours contours;
    GLenum rule;
    bool combine;
  } cases[] = {
      {"star_concave_2x50", star(50), kOdd, false},
      {"star_concave_2x1000", star(1000), kOdd, false},
      {"disc_400_holes_5x5x24", disc_with_holes(400, 5, 24), kOdd, false},
      {"star_polygon_31_12_crossing", star_polygon(31, 12), kNonzero, true},
      {"star_polygon_201_80_crossing", star_polygon(201, 80), kOdd, true},
  };
  std::printf("glu_tess_bench: %d runs, medians (one thread both sides)\n", runs);
  std::printf("%-30s %12s %12s %8s %10s %10s %9s %9s\n", "polygon", "viscomp_ms", "mesa_ms",
              "ratio", "first_vc", "first_mesa", "verts_vc", "verts_m");
  for (Case& c : cases) {
    std::vector<double> t[2];
    double first[2] = {0, 0};
    long verts[2] = {0, 0};
    for (int r = 0; r <= runs; ++r)
      for (int s = 0; s < 2; ++s) {
        vertices_seen = 0;
        const double ms = run(sides[s], c.contours, c.rule, c.combine);
        verts[s] = vertices_seen;
        if (r == 0)
          first[s] = ms;
        else
          t[s].push_back(ms);
      }
    const double a = median(t[0]), b = median(t[1]);
    std::printf("%-30s %12.3f %12.3f %8.2f %10.3f %10.3f %9ld %9ld\n", c.name, a, b, a / b,
                first[0], first[1], verts[0], verts[1]);
  }
  if (errors_seen) std::printf("tessellation errors reported: %ld\n", errors_seen);
  return 0;
}
