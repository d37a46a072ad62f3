// Every file of the generated bad corpus (scripts/make-bad-corpus.sh) is rejected with a
// vc::Error naming the file — no crash, no hang, no unbounded allocation (the suite also runs
// under ASan) — and every valid file the corruptions were made from decodes, so each
// rejection is due to the corruption.

#include <cstdlib>
#include <filesystem>

#include "io_test_util.hpp"

namespace vc::io::test {
namespace {

namespace fs = std::filesystem;

// A fresh corpus per test: ctest runs the tests of this file as parallel processes, and a
// shared folder would be replaced under a running test's feet.
fs::path corpus_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path out = fs::path(VC_BINARY_DIR) / "io_bad_corpus" / info->name();
  const std::string cmd = "bash '" VC_TEST_DATA_DIR "/../../scripts/make-bad-corpus.sh' '" +
                          out.string() + "' 2>/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return out;
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(BadCorpus, ValidSeedsDecode) {
  const auto files = files_in(corpus_dir() / "valid");
  ASSERT_GE(files.size(), 20u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    EXPECT_NO_THROW({
      const AnyImage img = read_image(f.string());
      EXPECT_FALSE(img.empty());
    });
  }
}

TEST(BadCorpus, EveryBadFileIsAnError) {
  const auto files = files_in(corpus_dir() / "bad");
  ASSERT_GE(files.size(), 500u);
  ReadOptions small;
  small.limit_bytes = std::size_t(64) << 20;  // what a server would set
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    for (const ReadOptions& o : {ReadOptions{}, small}) {
      try {
        const auto images = read_images(f.string(), o);
        ADD_FAILURE() << "accepted: " << images.size() << " image(s), first " << images[0].width()
                      << "x" << images[0].height();
      } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_THAT(msg, ::testing::HasSubstr(f.filename().string()));
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;  // one line
        EXPECT_NE(e.code(), ErrorCode::InvalidArgument) << msg;
      }
    }
  }
}

}  // namespace
}  // namespace vc::io::test
