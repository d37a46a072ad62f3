// read_file / write_file_atomic and the path-level read_image / write_image: formats from
// extensions and magic bytes, and the atomic-write promise (a failed write leaves the old
// file whole and no temporary behind).

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "io_test_util.hpp"

namespace vc::io::test {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FileIo, AtomicWriteCreatesAndReplaces) {
  const auto dir = temp_dir("atomic_basic");
  const std::string path = (dir / "a.bin").string();
  const std::string first = "first contents", second = "second";
  write_file_atomic(path, std::as_bytes(std::span(first)));
  EXPECT_EQ(slurp(path), first);
  write_file_atomic(path, std::as_bytes(std::span(second)));
  EXPECT_EQ(slurp(path), second);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"a.bin"});  // no temporary left
  const auto back = read_file(path);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(back.data()), back.size()), second);
}

TEST(FileIo, NewFilesGetTheUsualMode) {
  const auto dir = temp_dir("atomic_mode");
  const std::string path = (dir / "m.bin").string();
  write_file_atomic(path, {});
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);  // not mkstemp's 0600
}

// The failure the task names: a f32 image to JPEG cannot be encoded. The old file keeps its
// bytes and nothing else appears in the folder.
TEST(FileIo, FailedEncodeLeavesTheOldFileUntouched) {
  const auto dir = temp_dir("atomic_fail");
  const std::string path = (dir / "keep.jpg").string();
  write_image(path, AnyImage(make_pattern<u8>(8, 8, 3)));
  const std::string before = slurp(path);
  ASSERT_FALSE(before.empty());
  Image<f32> f(8, 8, 3);
  EXPECT_THROW(write_image(path, AnyImage(std::move(f))), Error);
  EXPECT_EQ(slurp(path), before);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"keep.jpg"});
}

TEST(FileIo, FailedWriteLeavesNoTemporary) {
  const auto dir = temp_dir("atomic_dir");
  // The destination is a folder: rename fails after the temporary was written.
  fs::create_directory(dir / "taken");
  fs::create_directory(dir / "taken" / "inside");  // a non-empty folder cannot be replaced
  const std::string data = "x";
  try {
    write_file_atomic((dir / "taken").string(), std::as_bytes(std::span(data)));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("taken"));
  }
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"taken"});
  // A missing folder: Io naming the file, nothing created.
  EXPECT_THROW(
      write_file_atomic((dir / "no" / "such.png").string(), std::as_bytes(std::span(data))), Error);
}

TEST(FileIo, ReadErrorsNameTheFile) {
  try {
    read_file("/nonexistent/dir/x.png");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'/nonexistent/dir/x.png'"));
  }
  const auto dir = temp_dir("read_limit");
  const std::string path = (dir / "big.bin").string();
  const std::string data(1000, 'z');
  write_file_atomic(path, std::as_bytes(std::span(data)));
  try {
    read_file(path, 999);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
  }
  EXPECT_EQ(read_file(path, 1000).size(), 1000u);
  EXPECT_THROW(read_file(dir.string()), Error);  // a folder
}

TEST(FileIo, FormatNames) {
  EXPECT_EQ(format_from_extension("a/b/c.PNG"), ImageFormat::Png);
  EXPECT_EQ(format_from_extension("x.jpeg"), ImageFormat::Jpeg);
  EXPECT_EQ(format_from_extension("x.jpg"), ImageFormat::Jpeg);
  EXPECT_EQ(format_from_extension("x.pgm"), ImageFormat::Pnm);
  EXPECT_EQ(format_from_extension("x.bmp"), ImageFormat::Bmp);
  EXPECT_EQ(format_from_extension("x.tiff"), ImageFormat::Tiff);
  EXPECT_EQ(format_from_extension("x.TIF"), ImageFormat::Tiff);
  EXPECT_EQ(format_from_extension("x.cur"), ImageFormat::Ico);
  EXPECT_EQ(format_from_extension("x.jp2"), std::nullopt);
  EXPECT_EQ(format_from_extension("dir.png/noext"), std::nullopt);
  EXPECT_EQ(format_from_extension(".png"), std::nullopt);  // a hidden file, no extension
  EXPECT_EQ(parse_image_format("PPM"), ImageFormat::Pnm);
  EXPECT_EQ(parse_image_format("gif"), ImageFormat::Gif);
  EXPECT_EQ(parse_image_format("heic"), std::nullopt);
  for (auto f :
       {ImageFormat::Png, ImageFormat::Jpeg, ImageFormat::Pnm, ImageFormat::Bmp, ImageFormat::Tiff,
        ImageFormat::Gif, ImageFormat::Webp, ImageFormat::Exr, ImageFormat::Ico})
    EXPECT_EQ(parse_image_format(to_string(f)), f);
}

TEST(FileIo, DetectFormatFromMagic) {
  auto b = [](std::string_view s) {
    return to_bytes(std::vector<unsigned char>(s.begin(), s.end()));
  };
  EXPECT_EQ(detect_format(b("\x89PNG\r\n\x1a\n....")), ImageFormat::Png);
  EXPECT_EQ(detect_format(b("\xff\xd8\xff\xe0")), ImageFormat::Jpeg);
  EXPECT_EQ(detect_format(b("P6 1 1 255\n")), ImageFormat::Pnm);
  EXPECT_EQ(detect_format(b("BM....")), ImageFormat::Bmp);
  EXPECT_EQ(detect_format(b("P7")), std::nullopt);
  EXPECT_EQ(detect_format(b(std::string_view("II*\0", 4))), ImageFormat::Tiff);
  EXPECT_EQ(detect_format(b(std::string_view("MM\0*", 4))), ImageFormat::Tiff);
  EXPECT_EQ(detect_format(b("GIF89a")), ImageFormat::Gif);
  EXPECT_EQ(detect_format(b("GIF87a")), ImageFormat::Gif);
  EXPECT_EQ(detect_format(b(std::string_view("RIFF\x10\0\0\0WEBPVP8 ", 16))), ImageFormat::Webp);
  EXPECT_EQ(detect_format(b(std::string_view("RIFF\x10\0\0\0WAVEfmt ", 16))), std::nullopt);
  EXPECT_EQ(detect_format(b(std::string_view("v/1\x01\x02\0\0\0", 8))), ImageFormat::Exr);
  EXPECT_EQ(detect_format(b(std::string_view("\0\0\1\0\1\0", 6))), ImageFormat::Ico);
  EXPECT_EQ(detect_format(b(std::string_view("\0\0\2\0\1\0", 6))), ImageFormat::Ico);
  EXPECT_EQ(detect_format(b(std::string_view("\0\0\1\0\0\0", 6))), std::nullopt);  // no entries
  EXPECT_EQ(detect_format(b("GIF88a")), std::nullopt);
  EXPECT_EQ(detect_format({}), std::nullopt);
}

// Every extension through the file system; the magic bytes decide on read, not the name.
TEST(FileIo, WriteAndReadEveryFormatByPath) {
  const auto dir = temp_dir("by_path");
  auto rgb = make_pattern<u8>(12, 10, 3);
  for (const char* ext : {"png", "ppm", "bmp"}) {
    const std::string path = (dir / (std::string("x.") + ext)).string();
    write_image(path, AnyImage(rgb.clone()));
    const AnyImage back = read_image(path);
    EXPECT_EQ(count_differences<u8>(back.get<u8>().view(), rgb.view()), 0) << ext;
  }
  write_image((dir / "x.jpg").string(), AnyImage(rgb.clone()));
  EXPECT_EQ(read_image((dir / "x.jpg").string()).channels(), 3);
  // The typed-view overload, with a sub-view (strided).
  write_image<u8>((dir / "sub.png").string(), rgb.cview().sub({2, 3, 5, 4}));
  const AnyImage sub = read_image((dir / "sub.png").string());
  EXPECT_EQ(count_differences<u8>(sub.get<u8>().view(), rgb.cview().sub({2, 3, 5, 4})), 0);
  // options.format wins over the extension.
  WriteOptions as_bmp;
  as_bmp.format = ImageFormat::Bmp;
  write_image((dir / "really_bmp.png").string(), AnyImage(rgb.clone()), as_bmp);
  EXPECT_EQ(detect_format(read_file((dir / "really_bmp.png").string())), ImageFormat::Bmp);
  // .pbm writes a bitmap.
  Image<u8> bw = Image<u8>::zeros(9, 2, 1);
  bw.at(3, 1) = 255;
  write_image((dir / "b.pbm").string(), AnyImage(bw.clone()));
  EXPECT_EQ(slurp(dir / "b.pbm").substr(0, 2), "P4");
  EXPECT_EQ(count_differences<u8>(read_image((dir / "b.pbm").string()).get<u8>().view(), bw.view()),
            0);
  // An unknown extension writes nothing.
  EXPECT_THROW(write_image((dir / "x.jp2").string(), AnyImage(rgb.clone())), Error);
  EXPECT_FALSE(fs::exists(dir / "x.jp2"));
}

TEST(FileIo, EmptyAndUnknownFilesAreBadFormat) {
  const auto dir = temp_dir("unknown");
  write_file_atomic((dir / "empty.png").string(), {});
  const std::string gif = "GIF88a....";
  write_file_atomic((dir / "g.png").string(), std::as_bytes(std::span(gif)));
  for (const char* n : {"empty.png", "g.png"}) {
    try {
      read_image((dir / n).string());
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::BadFormat);
      EXPECT_THAT(e.what(),
                  ::testing::HasSubstr(std::string("read_image: file '") + (dir / n).string()));
    }
  }
}

}  // namespace
}  // namespace vc::io::test
