#pragma once
// What the rendering benchmarks (pipeline_bench, render_bench) share: frame timing, Mesa in a
// child process answering scene by scene, and the bench texture.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <vector>

#include <GL/gl.h>

#include "vc/core/image.hpp"
#include "vc/pipeline/framebuffer.hpp"
#include "vc/pipeline/texture.hpp"

namespace vc::bench {

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// The median ms of `frames` calls of frame() after one warm-up call.
template <class F>
double time_frames(int frames, F&& frame) {
  frame();
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    frame();
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return median(ms);
}

// A child process with one Mesa driver and thread setting, forked before we draw anything:
// a child inherits this process's heap copy-on-write, and Mesa's allocations landing on
// pages we had freed cost a page copy each (it made llvmpipe up to 4x slower once we had
// drawn). llvmpipe reads LP_NUM_THREADS once, when its screen is created, hence a process per
// setting. It runs scene i (run_scene(i), ms per frame) when asked, so Mesa's and our figure
// of a scene are taken one right after the other: this VM's slow spells (one core at times
// runs about 1.5x slower for seconds) then fall on both sides alike, where timing all of Mesa
// first and all of ours after let a spell land on one side only.
class MesaServer {
 public:
  MesaServer(const std::function<double(int)>& run_scene, const char* driver,
             const char* lp_threads) {
    int down[2], up[2];
    if (pipe(down) != 0) return;
    if (pipe(up) != 0) {
      close(down[0]), close(down[1]);
      return;
    }
    pid_ = fork();
    if (pid_ == 0) {
      close(down[1]), close(up[0]);
      setenv("GALLIUM_DRIVER", driver, 1);
      setenv("LP_NUM_THREADS", lp_threads, 1);
      int i = 0;
      while (read(down[0], &i, sizeof i) == sizeof i && i >= 0) {
        const double ms = run_scene(i);
        if (write(up[1], &ms, sizeof ms) != sizeof ms) break;
      }
      _exit(0);
    }
    close(down[0]), close(up[1]);
    if (pid_ < 0) {
      close(down[1]), close(up[0]);
      return;
    }
    to_ = down[1], from_ = up[0];
  }
  MesaServer(const MesaServer&) = delete;
  MesaServer& operator=(const MesaServer&) = delete;
  ~MesaServer() {
    if (pid_ <= 0) return;
    // -1 asks the child to leave (end of file alone would not come: the children forked
    // after it hold copies of its pipe's write end).
    const int stop = -1;
    if (write(to_, &stop, sizeof stop) != sizeof stop) kill(pid_, SIGTERM);
    close(to_), close(from_);
    int status = 0;
    waitpid(pid_, &status, 0);
  }

  // Ms per frame of scene i, or -1 when the child is not there.
  double run(int i) {
    double ms = -1;
    if (pid_ <= 0 || write(to_, &i, sizeof i) != sizeof i) return -1;
    if (read(from_, &ms, sizeof ms) != sizeof ms) return -1;
    return ms;
  }

 private:
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
};

// The benchmarks' texture, 1024² RGBA8: R = x xor y, G = 3x xor 5y, B = 200 on a 64-texel
// checker, A = 255.
inline Image<u8> bench_texture_image() {
  Image<u8> img(1024, 1024, 4);
  for (Index y = 0; y < 1024; ++y)
    for (Index x = 0; x < 1024; ++x) {
      img.at(x, y, 0) = u8(x ^ y);
      img.at(x, y, 1) = u8((x * 3) ^ (y * 5));
      img.at(x, y, 2) = u8(((x / 64) + (y / 64)) % 2 * 200);
      img.at(x, y, 3) = 255;
    }
  return img;
}

// Gives the bound GL texture every level of t as GL_RGBA8 (in Mesa's current context).
inline void gl_tex_image_levels(const pipeline::Texture2D& t) {
  for (int l = 0; l < t.levels(); ++l) {
    std::vector<u8> texels(std::size_t(t.width(l) * t.height(l) * 4));
    for (Index y = 0; y < t.height(l); ++y)
      for (Index x = 0; x < t.width(l); ++x) {
        const math::Vec4 c = t.fetch(l, x, y);
        for (int k = 0; k < 4; ++k)
          texels[std::size_t((y * t.width(l) + x) * 4 + k)] = pipeline::unorm8_from_float(c[k]);
      }
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, GLsizei(t.width(l)), GLsizei(t.height(l)), 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, texels.data());
  }
}

}  // namespace vc::bench
