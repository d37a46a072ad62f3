// parallel_for: fixed chunking, deterministic results at 1, 2 and 7 threads, exceptions,
// thread-count validation and the VC_THREADS environment variable.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"

using namespace vc;

namespace {

struct Chunk {
  Index b, e;
  friend bool operator<(const Chunk& x, const Chunk& y) { return x.b < y.b; }
};

std::vector<Chunk> chunks_at(int threads, Index begin, Index end, Index grain) {
  set_threads(threads);
  std::mutex m;
  std::vector<Chunk> out;
  parallel_for(begin, end, grain, [&](Index b, Index e) {
    std::lock_guard lock(m);
    out.push_back({b, e});
  });
  std::sort(out.begin(), out.end());
  return out;
}

// A float sum that depends on order: per chunk, then combined in chunk order.
float chunked_sum(int threads, const std::vector<float>& v) {
  set_threads(threads);
  const Index grain = 1000;
  const Index chunks = (Index(v.size()) + grain - 1) / grain;
  std::vector<float> partial(static_cast<std::size_t>(chunks), 0.f);
  parallel_for(0, Index(v.size()), grain, [&](Index b, Index e) {
    float s = 0;
    for (Index i = b; i < e; ++i) s += v[std::size_t(i)];
    partial[std::size_t(b / grain)] = s;
  });
  float total = 0;
  for (float p : partial) total += p;
  return total;
}

class ThreadsRestored : public ::testing::Test {
 protected:
  void TearDown() override { set_threads(0); }
};

}  // namespace

TEST_F(ThreadsRestored, ChunksAreFixedWhateverTheThreadCount) {
  const auto one = chunks_at(1, 5, 1003, 64);
  ASSERT_EQ(one.size(), 16u);  // ceil(998 / 64)
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].b, 5 + Index(i) * 64);
    EXPECT_EQ(one[i].e, std::min<Index>(1003, 5 + Index(i + 1) * 64));
  }
  for (int n : {2, 7}) {
    const auto other = chunks_at(n, 5, 1003, 64);
    ASSERT_EQ(other.size(), one.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      EXPECT_EQ(other[i].b, one[i].b);
      EXPECT_EQ(other[i].e, one[i].e);
    }
  }
  EXPECT_TRUE(chunks_at(2, 10, 10, 4).empty());
  EXPECT_TRUE(chunks_at(2, 10, 3, 4).empty());
  EXPECT_EQ(chunks_at(2, 0, 10, 0).size(), 10u);  // grain < 1 means 1
}

TEST_F(ThreadsRestored, ChunkedReductionsAreBitIdenticalAt1_2_7Threads) {
  std::vector<float> v(100003);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(std::sin(double(i))) * 1e3f + 1e-3f;
  const float s1 = chunked_sum(1, v), s2 = chunked_sum(2, v), s7 = chunked_sum(7, v);
  EXPECT_EQ(std::memcmp(&s1, &s2, sizeof s1), 0);
  EXPECT_EQ(std::memcmp(&s1, &s7, sizeof s1), 0);
}

TEST_F(ThreadsRestored, WorkReallyRunsOnSeveralThreads) {
  // Not a timing test: with 2 threads and chunks that wait for each other, two different
  // threads must have run chunks (one thread alone would wait forever, so it is bounded).
  set_threads(2);
  std::atomic<int> arrived{0};
  std::mutex m;
  std::vector<std::thread::id> ids;
  parallel_for(0, 2, 1, [&](Index, Index) {
    arrived++;
    for (int spin = 0; spin < 2000000 && arrived.load() < 2; ++spin) std::this_thread::yield();
    std::lock_guard lock(m);
    ids.push_back(std::this_thread::get_id());
  });
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_NE(ids[0], ids[1]);
}

TEST_F(ThreadsRestored, ExceptionsPropagate) {
  for (int n : {1, 2}) {
    set_threads(n);
    EXPECT_THROW(parallel_for(0, 100, 10,
                              [](Index b, Index) {
                                if (b == 50) throw std::runtime_error("chunk 5");
                              }),
                 std::runtime_error);
  }
}

TEST_F(ThreadsRestored, ThreadCountIsValidated) {
  set_threads(3);
  EXPECT_EQ(threads(), 3);
  set_threads(0);
  EXPECT_EQ(threads(), int(std::max(1u, std::thread::hardware_concurrency())));
  EXPECT_THROW(set_threads(-1), Error);
  EXPECT_THROW(set_threads(1025), Error);
  set_threads(1024);
  EXPECT_EQ(threads(), 1024);
}

// VC_THREADS is read once, at the first use; each case runs in a fresh process
// (death-test style "threadsafe" re-executes the test binary).
namespace {
int threads_with_env(const char* value) {
  if (value)
    setenv("VC_THREADS", value, 1);
  else
    unsetenv("VC_THREADS");
  try {
    return threads();
  } catch (const Error& e) {
    const bool named = std::strstr(e.what(), "VC_THREADS") != nullptr;
    return named && e.code() == ErrorCode::InvalidArgument ? -1 : -2;
  }
}
}  // namespace

TEST(ThreadsEnv, ParsesVcThreads) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const int hw = int(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EXIT(std::exit(threads_with_env("3") == 3 ? 0 : 1), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(std::exit(threads_with_env("1") == 1 ? 0 : 1), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(std::exit(threads_with_env("0") == hw ? 0 : 1), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(std::exit(threads_with_env("") == hw ? 0 : 1), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(std::exit(threads_with_env(nullptr) == hw ? 0 : 1), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(std::exit(threads_with_env("1024") == 1024 ? 0 : 1), ::testing::ExitedWithCode(0),
              "");
  for (const char* bad : {"-1", "1025", "two", "2x", "99999999999999999999"})
    EXPECT_EXIT(std::exit(threads_with_env(bad) == -1 ? 0 : 1), ::testing::ExitedWithCode(0), "")
        << "VC_THREADS=" << bad;
}

TEST(ThreadsEnv, SetThreadsOverridesTheEnvironment) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setenv("VC_THREADS", "5", 1);
        set_threads(2);
        std::exit(threads() == 2 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}
