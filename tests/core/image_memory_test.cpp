// The cache of large image blocks (image_memory.hpp): reuse, size classes, bounds, release,
// and concurrent use. The cache is process-wide: each test starts from an empty cache with
// the default limit and leaves it so.
#include "vc/core/image_memory.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <random>
#include <thread>
#include <vector>

#include "vc/core/image.hpp"

using namespace vc;

namespace {

struct FreshCache : ::testing::Test {
  void SetUp() override { reset(); }
  void TearDown() override { reset(); }
  static void reset() {
    set_image_cache_limit(kDefaultImageCacheLimitBytes);
    trim_image_cache();
  }
};

// An image of about `mib` MiB (grey u8, 1024-byte rows).
Image<u8> image_mib(double mib) {
  return Image<u8>(1024, Index(mib * 1024), 1);
}

}  // namespace

TEST_F(FreshCache, SizeClassesRoundUpByAtMostAnEighth) {
  EXPECT_EQ(detail::image_block_capacity(1000), 1000u);  // small blocks: as asked
  EXPECT_EQ(detail::image_block_capacity(kImageCacheMinBytes), kImageCacheMinBytes);
  for (std::size_t b : {std::size_t(300000), std::size_t(6220800), std::size_t(1) << 24,
                        (std::size_t(1) << 24) + 1, std::size_t(123456789)}) {
    const std::size_t c = detail::image_block_capacity(b);
    EXPECT_GE(c, b);
    EXPECT_LE(double(c), double(b) * 1.125) << b;
    EXPECT_EQ(c % 4096, 0u) << b;                        // whole pages
    EXPECT_EQ(detail::image_block_capacity(c), c) << b;  // a class is its own class
  }
}

TEST_F(FreshCache, SecondImageOfTheSameClassReusesTheFirstsBlock) {
  const u8* first = nullptr;
  {
    Image<u8> a(1920, 1080, 3);
    first = a.data();
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(first) % 64, 0u);
  }
  auto s = image_cache_stats();
  EXPECT_EQ(s.cached_blocks, 1u);
  EXPECT_EQ(s.cached_bytes, detail::image_block_capacity(std::size_t(5760) * 1080));
  const std::size_t hits = s.hits;
  {
    Image<u8> b(1920, 1079, 3);  // a row less: the same size class
    EXPECT_EQ(b.data(), first);
    EXPECT_EQ(image_cache_stats().cached_blocks, 0u);
    Image<u8> c(1920, 1080, 3);  // the block is taken: new memory
    EXPECT_NE(c.data(), first);
  }
  s = image_cache_stats();
  EXPECT_EQ(s.hits, hits + 1);
  EXPECT_EQ(s.cached_blocks, 2u);
  {
    Image<u8> d(3840, 2160, 3);  // another class: not served by the cached blocks
    EXPECT_NE(d.data(), first);
    EXPECT_EQ(image_cache_stats().cached_blocks, 2u);
  }
}

TEST_F(FreshCache, SmallImagesAreNotCached) {
  { Image<u8> a(100, 100, 3); }
  EXPECT_EQ(image_cache_stats().cached_blocks, 0u);
}

TEST_F(FreshCache, HoldsAtMostItsLimitAndDropsTheOldestFirst) {
  const std::size_t cap = detail::image_block_capacity(std::size_t(1024) * 1024);
  set_image_cache_limit(3 * cap);
  std::vector<Image<u8>> live;
  std::vector<const u8*> ptrs;
  for (int i = 0; i < 5; ++i) {
    live.push_back(image_mib(1));
    ptrs.push_back(live.back().data());
  }
  live.clear();  // destroyed in order 0..4: 0 and 1 are released, 2..4 kept
  auto s = image_cache_stats();
  EXPECT_EQ(s.cached_blocks, 3u);
  EXPECT_EQ(s.cached_bytes, 3 * cap);
  // The kept blocks come back, most recently cached first.
  Image<u8> a = image_mib(1), b = image_mib(1), c = image_mib(1);
  EXPECT_EQ(a.data(), ptrs[4]);
  EXPECT_EQ(b.data(), ptrs[3]);
  EXPECT_EQ(c.data(), ptrs[2]);
  EXPECT_EQ(image_cache_stats().cached_blocks, 0u);
}

TEST_F(FreshCache, HoldsAtMostMaxBlocks) {
  {
    std::vector<Image<u8>> live;
    for (std::size_t i = 0; i < kImageCacheMaxBlocks + 10; ++i) live.push_back(image_mib(0.25));
  }
  EXPECT_EQ(image_cache_stats().cached_blocks, kImageCacheMaxBlocks);
}

TEST_F(FreshCache, LoweringTheLimitTrimmingAndZeroRelease) {
  const std::size_t cap = detail::image_block_capacity(std::size_t(1024) * 1024);
  {
    std::vector<Image<u8>> live;
    for (int i = 0; i < 4; ++i) live.push_back(image_mib(1));
  }
  EXPECT_EQ(image_cache_stats().cached_blocks, 4u);
  set_image_cache_limit(2 * cap);  // releases down to the new limit at once
  EXPECT_EQ(image_cache_stats().cached_bytes, 2 * cap);
  EXPECT_EQ(image_cache_limit(), 2 * cap);
  trim_image_cache();
  EXPECT_EQ(image_cache_stats().cached_blocks, 0u);
  set_image_cache_limit(0);  // off: nothing is kept
  { Image<u8> a = image_mib(1); }
  EXPECT_EQ(image_cache_stats().cached_blocks, 0u);
  set_image_cache_limit(cap / 2);  // a block larger than the limit is never kept
  { Image<u8> a = image_mib(1); }
  EXPECT_EQ(image_cache_stats().cached_blocks, 0u);
}

TEST_F(FreshCache, ThreadsShareItSafely) {
  // Threads allocate and free images of a few classes at random, each filling its image with
  // its own pattern and checking it before freeing: a block handed to two live images at
  // once, or torn bookkeeping, shows as a wrong pixel or a broken bound.
  const std::size_t cap = detail::image_block_capacity(std::size_t(1024) * 1024);
  set_image_cache_limit(6 * cap);
  const auto before = image_cache_stats();
  std::atomic<int> bad{0};
  std::atomic<std::size_t> large{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < 4; ++t)
    pool.emplace_back([&, t] {
      std::mt19937 rng{unsigned(t)};
      std::vector<Image<u8>> mine;
      for (int i = 0; i < 150; ++i) {
        if (mine.size() < 3 && rng() % 3 != 0) {
          mine.push_back(image_mib(0.25 * double(1 + rng() % 4)));
          ++large;
          Image<u8>& img = mine.back();
          for (Index y = 0; y < img.height(); y += 61)
            std::fill(img.row(y), img.row(y) + img.width(), u8(t * 50 + i % 50));
          img.at(0, 0) = u8(t * 50 + i % 50);
        } else if (!mine.empty()) {
          Image<u8>& img = mine.front();
          const u8 v = img.at(0, 0);
          for (Index y = 0; y < img.height(); y += 61)
            for (Index x = 0; x < img.width(); x += 97)
              if (img.at(x, y) != v) ++bad;
          mine.erase(mine.begin());
        }
      }
    });
  for (auto& th : pool) th.join();
  EXPECT_EQ(bad.load(), 0);
  const auto s = image_cache_stats();
  EXPECT_EQ(s.hits + s.misses - before.hits - before.misses, large.load());
  EXPECT_LE(s.cached_bytes, 6 * cap);
  EXPECT_GT(s.hits, before.hits);  // freed blocks were taken again
}
