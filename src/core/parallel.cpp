#include "vc/core/parallel.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "vc/core/error.hpp"

namespace vc {
namespace {

int hardware_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : int(n);
}

int threads_from_env() {
  const char* s = std::getenv("VC_THREADS");
  if (!s || !*s) return 0;
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (*end != '\0' || v < 0 || v > 1024)
    throw Error(ErrorCode::InvalidArgument, "threads", "environment variable VC_THREADS",
                std::string("'") + s + "' is not a thread count in 0..1024");
  return int(v);
}

struct ThreadState {
  std::mutex mutex;
  int count = -1;  // -1: not decided yet
  std::unique_ptr<oneapi::tbb::task_arena> arena;

  void set(int n) {
    count = n == 0 ? hardware_threads() : n;
    arena = count > 1 ? std::make_unique<oneapi::tbb::task_arena>(count) : nullptr;
  }
  void ensure() {
    if (count < 0) set(threads_from_env());
  }
};

ThreadState& state() {
  static ThreadState s;
  return s;
}

}  // namespace

void set_threads(int n) {
  check_arg(n >= 0 && n <= 1024, "set_threads", "n", "must be in 0..1024 (0 = all hardware threads)");
  auto& s = state();
  std::lock_guard lock(s.mutex);
  s.set(n);
}

int threads() {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  s.ensure();
  return s.count;
}

namespace detail {

void parallel_for_chunks(Index begin, Index end, Index grain, ChunkFn fn, const void* ctx) {
  if (end <= begin) return;
  if (grain < 1) grain = 1;
  const Index chunks = (end - begin + grain - 1) / grain;
  oneapi::tbb::task_arena* arena = nullptr;
  {
    auto& s = state();
    std::lock_guard lock(s.mutex);
    s.ensure();
    arena = s.arena.get();
  }
  if (arena == nullptr || chunks == 1) {
    for (Index c = 0; c < chunks; ++c) {
      const Index b = begin + c * grain;
      fn(ctx, b, std::min(end, b + grain));
    }
    return;
  }
  arena->execute([&] {
    oneapi::tbb::parallel_for(
        oneapi::tbb::blocked_range<Index>(0, chunks, 1),
        [&](const oneapi::tbb::blocked_range<Index>& r) {
          for (Index c = r.begin(); c < r.end(); ++c) {
            const Index b = begin + c * grain;
            fn(ctx, b, std::min(end, b + grain));
          }
        },
        oneapi::tbb::simple_partitioner());
  });
}

}  // namespace detail
}  // namespace vc
