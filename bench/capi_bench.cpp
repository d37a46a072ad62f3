// capi_bench [--threads N] [--frames F]: classic fixed-function workloads through the C API,
// viscomp's libviscomp-gl against Mesa's libOSMesa (llvmpipe), in the same process: both
// libraries are opened with dlopen(RTLD_LOCAL) (they export the same gl* names), their entry
// points taken with dlsym, and each frame is drawn by one and then the other, alternately, so
// that a slow spell of the shared machine falls on both. Prints per workload the median frame
// time of each side and the ratio ours / Mesa (< 1: viscomp faster).
//
// Threads: --threads 1 compares our one thread with LP_NUM_THREADS=0 (llvmpipe on the calling
// thread), --threads 2 ours with 2 against LP_NUM_THREADS=2 (set before either library loads).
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
using GLfloat = float;
using GLuint = unsigned;
constexpr GLenum kTriangles = 0x0004, kQuadStrip = 0x0008, kColorBufferBit = 0x4000,
                 kDepthBufferBit = 0x0100, kDepthTest = 0x0B71, kLighting = 0x0B50,
                 kLight0 = 0x4000, kPosition = 0x1203, kDiffuse = 0x1201, kFront = 0x0404,
                 kModelview = 0x1700, kProjection = 0x1701, kCompile = 0x1300,
                 kUnsignedByte = 0x1401, kRgba = 0x1908, kVertexArray = 0x8074,
                 kNormalArray = 0x8075, kFloat = 0x1406, kUnsignedInt = 0x1405,
                 kTriangleStrip = 0x0005;

// The entry points a workload uses, from one library.
struct Gl {
  void* lib = nullptr;
  void* (*CreateContextExt)(GLenum, int, int, int, void*);
  unsigned char (*MakeCurrent)(void*, void*, GLenum, int, int);
  void (*DestroyContext)(void*);
  void (*Begin)(GLenum);
  void (*End)();
  void (*Vertex3f)(float, float, float);
  void (*Normal3f)(float, float, float);
  void (*Color3f)(float, float, float);
  void (*Clear)(GLenum);
  void (*ClearColor)(float, float, float, float);
  void (*Enable)(GLenum);
  void (*MatrixMode)(GLenum);
  void (*LoadIdentity)();
  void (*Frustum)(double, double, double, double, double, double);
  void (*Ortho)(double, double, double, double, double, double);
  void (*Translatef)(float, float, float);
  void (*Rotatef)(float, float, float, float);
  void (*PushMatrix)();
  void (*PopMatrix)();
  void (*Lightfv)(GLenum, GLenum, const float*);
  void (*Materialfv)(GLenum, GLenum, const float*);
  GLuint (*GenLists)(int);
  void (*NewList)(GLuint, GLenum);
  void (*EndList)();
  void (*CallList)(GLuint);
  void (*VertexPointer)(int, GLenum, int, const void*);
  void (*NormalPointer)(GLenum, int, const void*);
  void (*EnableClientState)(GLenum);
  void (*DrawElements)(GLenum, int, GLenum, const void*);
  void (*Finish)();
  void (*Viewport)(int, int, int, int);
  void* ctx = nullptr;
  std::vector<unsigned char> buffer;
};

template <class F>
void load(Gl& g, F& f, const char* name) {
  f = reinterpret_cast<F>(dlsym(g.lib, name));
  if (!f) {
    std::fprintf(stderr, "capi_bench: %s not found\n", name);
    std::exit(1);
  }
}

Gl open_gl(const char* path) {
  Gl g;
  g.lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!g.lib) {
    std::fprintf(stderr, "capi_bench: %s\n", dlerror());
    std::exit(1);
  }
#define VC_LOAD(name) load(g, g.name, "gl" #name)
  load(g, g.CreateContextExt, "OSMesaCreateContextExt");
  load(g, g.MakeCurrent, "OSMesaMakeCurrent");
  load(g, g.DestroyContext, "OSMesaDestroyContext");
  VC_LOAD(Begin);
  VC_LOAD(End);
  VC_LOAD(Vertex3f);
  VC_LOAD(Normal3f);
  VC_LOAD(Color3f);
  VC_LOAD(Clear);
  VC_LOAD(ClearColor);
  VC_LOAD(Enable);
  VC_LOAD(MatrixMode);
  VC_LOAD(LoadIdentity);
  VC_LOAD(Frustum);
  VC_LOAD(Ortho);
  VC_LOAD(Translatef);
  VC_LOAD(Rotatef);
  VC_LOAD(PushMatrix);
  VC_LOAD(PopMatrix);
  VC_LOAD(Lightfv);
  VC_LOAD(Materialfv);
  VC_LOAD(GenLists);
  VC_LOAD(NewList);
  VC_LOAD(EndList);
  VC_LOAD(CallList);
  VC_LOAD(VertexPointer);
  VC_LOAD(NormalPointer);
  VC_LOAD(EnableClientState);
  VC_LOAD(DrawElements);
  VC_LOAD(Finish);
  VC_LOAD(Viewport);
#undef VC_LOAD
  return g;
}

void bind(Gl& g, int w, int h) {
  if (!g.ctx) g.ctx = g.CreateContextExt(kRgba, 24, 8, 0, nullptr);
  g.buffer.assign(std::size_t(w) * std::size_t(h) * 4, 0);
  if (!g.ctx || !g.MakeCurrent(g.ctx, g.buffer.data(), kUnsignedByte, w, h)) {
    std::fprintf(stderr, "capi_bench: no context\n");
    std::exit(1);
  }
  g.Viewport(0, 0, w, h);  // only a context's first MakeCurrent sets it (GL)
}

// A unit sphere as quad strips through immediate mode (as GLUT's solid sphere is sent).
void sphere_immediate(Gl& g, int slices, int stacks) {
  for (int j = 0; j < stacks; ++j) {
    g.Begin(kQuadStrip);
    for (int i = 0; i <= slices; ++i)
      for (int k = 1; k >= 0; --k) {
        const float th = 3.14159265f * float(j + k) / float(stacks);
        const float ph = 6.2831853f * float(i) / float(slices);
        const float x = std::sin(th) * std::cos(ph), y = std::cos(th),
                    z = std::sin(th) * std::sin(ph);
        g.Normal3f(x, y, z);
        g.Vertex3f(x, y, z);
      }
    g.End();
  }
}

void lit_camera(Gl& g, int w, int h) {
  const float pos[4] = {1.f, 1.f, 1.f, 0.f}, diff[4] = {0.3f, 0.6f, 0.9f, 1.f};
  g.MatrixMode(kProjection);
  g.LoadIdentity();
  g.Frustum(-0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 1.0, 30.0);
  g.MatrixMode(kModelview);
  g.LoadIdentity();
  g.Enable(kDepthTest);
  g.Enable(kLighting);
  g.Enable(kLight0);
  g.Lightfv(kLight0, kPosition, pos);
  g.Materialfv(kFront, kDiffuse, diff);
}

struct Workload {
  const char* name;
  int w, h;
  void (*setup)(Gl&, int, int);
  void (*frame)(Gl&, int, int);
};

GLuint g_list[1];  // the list of the side being drawn
std::vector<float> g_sphere_xyz;
std::vector<unsigned> g_sphere_ix;

void setup_small_batches(Gl& g, int w, int h) {
  g.MatrixMode(kProjection);
  g.LoadIdentity();
  g.Ortho(0, w, 0, h, -1, 1);
  g.MatrixMode(kModelview);
  g.LoadIdentity();
}
// 5000 glBegin/glEnd batches of one small smooth triangle each (call overhead dominates).
void frame_small_batches(Gl& g, int w, int h) {
  g.Clear(kColorBufferBit);
  for (int i = 0; i < 5000; ++i) {
    const float x = float((i * 37) % (w - 12)) + 0.3f, y = float((i * 53) % (h - 12)) + 0.6f;
    g.Begin(kTriangles);
    g.Color3f(1.f, 0.2f, 0.1f);
    g.Vertex3f(x, y, 0.f);
    g.Color3f(0.1f, 1.f, 0.2f);
    g.Vertex3f(x + 9.f, y + 2.f, 0.f);
    g.Color3f(0.2f, 0.3f, 1.f);
    g.Vertex3f(x + 3.f, y + 10.f, 0.f);
    g.End();
  }
  g.Finish();
}

void setup_lit(Gl& g, int w, int h) {
  lit_camera(g, w, h);
}
void setup_lit_list(Gl& g, int w, int h) {
  lit_camera(g, w, h);
  const GLuint n = g.GenLists(1);
  g.NewList(n, kCompile);
  sphere_immediate(g, 32, 16);
  g.EndList();
  g_list[0] = n;  // main keeps each side's name
}
// A display list of a lit solid (a 32×16 sphere) called 25 times per frame.
void frame_lit_list(Gl& g, int, int) {
  g.Clear(kColorBufferBit | kDepthBufferBit);
  for (int i = 0; i < 25; ++i) {
    g.PushMatrix();
    g.Translatef(-2.4f + 1.2f * float(i % 5), -2.f + 1.f * float(i / 5), -8.f);
    g.Rotatef(float(i) * 13.f, 0.3f, 1.f, 0.2f);
    g.CallList(g_list[0]);
    g.PopMatrix();
  }
  g.Finish();
}

// The same solid through immediate mode, 5 per frame.
void frame_lit_immediate(Gl& g, int, int) {
  g.Clear(kColorBufferBit | kDepthBufferBit);
  for (int i = 0; i < 5; ++i) {
    g.PushMatrix();
    g.Translatef(-2.f + 1.f * float(i), 0.f, -6.f);
    sphere_immediate(g, 32, 16);
    g.PopMatrix();
  }
  g.Finish();
}

void setup_arrays(Gl& g, int w, int h) {
  lit_camera(g, w, h);
  if (g_sphere_xyz.empty()) {
    const int sl = 64, st = 32;
    for (int j = 0; j <= st; ++j)
      for (int i = 0; i <= sl; ++i) {
        const float th = 3.14159265f * float(j) / float(st), ph = 6.2831853f * float(i) / float(sl);
        g_sphere_xyz.insert(g_sphere_xyz.end(), {std::sin(th) * std::cos(ph), std::cos(th),
                                                 std::sin(th) * std::sin(ph)});
      }
    for (int j = 0; j < st; ++j)
      for (int i = 0; i < sl; ++i) {
        const unsigned a = unsigned(j * (sl + 1) + i), b = a + unsigned(sl + 1);
        g_sphere_ix.insert(g_sphere_ix.end(), {a, b, a + 1, a + 1, b, b + 1});
      }
  }
  g.EnableClientState(kVertexArray);
  g.EnableClientState(kNormalArray);
  g.VertexPointer(3, kFloat, 0, g_sphere_xyz.data());
  g.NormalPointer(kFloat, 0, g_sphere_xyz.data());
}
// glDrawElements of a 64×32 lit sphere (4096 triangles), 10 per frame.
void frame_arrays(Gl& g, int, int) {
  g.Clear(kColorBufferBit | kDepthBufferBit);
  for (int i = 0; i < 10; ++i) {
    g.PushMatrix();
    g.Translatef(-2.f + 1.f * float(i % 5), i < 5 ? -0.7f : 0.7f, -6.f);
    g.DrawElements(kTriangles, int(g_sphere_ix.size()), kUnsignedInt, g_sphere_ix.data());
    g.PopMatrix();
  }
  g.Finish();
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 1, frames = 15;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
  }
  if (threads < 1 || frames < 1) {
    std::fprintf(stderr, "usage: capi_bench [--threads 1|2] [--frames N]\n");
    return 2;
  }
  setenv("LP_NUM_THREADS", threads == 1 ? "0" : std::to_string(threads).c_str(), 1);
  setenv("VC_THREADS", std::to_string(threads).c_str(), 1);
  Gl sides[2] = {open_gl(VC_CAPI_LIBRARY), open_gl("libOSMesa.so.8")};
  const Workload workloads[] = {
      {"immediate_small_batches_5000", 256, 256, setup_small_batches, frame_small_batches},
      {"display_list_lit_spheres_25", 512, 384, setup_lit_list, frame_lit_list},
      {"immediate_lit_spheres_5", 512, 384, setup_lit, frame_lit_immediate},
      {"draw_elements_lit_spheres_10", 509, 381, setup_arrays, frame_arrays},
  };
  std::printf("capi_bench: threads %d (viscomp VC_THREADS=%d, Mesa LP_NUM_THREADS=%s), %d frames\n",
              threads, threads, threads == 1 ? "0" : std::to_string(threads).c_str(), frames);
  std::printf("%-32s %12s %12s %8s %10s %10s\n", "workload", "viscomp_ms", "mesa_ms", "ratio",
              "first_vc", "first_mesa");
  for (const Workload& w : workloads) {
    std::vector<double> t[2];
    double first[2] = {0, 0};
    GLuint lists[2] = {0, 0};
    for (int s = 0; s < 2; ++s) {
      bind(sides[s], w.w, w.h);
      w.setup(sides[s], w.w, w.h);
      lists[s] = g_list[0];
    }
    for (int f = 0; f < frames + 2; ++f)
      for (int s = 0; s < 2; ++s) {
        Gl& g = sides[s];
        g.MakeCurrent(g.ctx, g.buffer.data(), kUnsignedByte, w.w, w.h);
        g_list[0] = lists[s];
        const auto t0 = std::chrono::steady_clock::now();
        w.frame(g, w.w, w.h);
        const double ms = ms_since(t0);
        if (f == 0) first[s] = ms;
        if (f >= 2) t[s].push_back(ms);  // two warm-up frames
      }
    const double a = median(t[0]), b = median(t[1]);
    std::printf("%-32s %12.3f %12.3f %8.2f %10.3f %10.3f\n", w.name, a, b, a / b, first[0],
                first[1]);
  }
  for (Gl& g : sides) g.DestroyContext(g.ctx);
  return 0;
}
