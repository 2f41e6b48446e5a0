// PNG I/O through the dlopened OpenImageIO plugin: state round trip, atomic and non-overwriting writes, clear
// errors for bad files, and the comparison the golden tests rely on.
#include <gtest/gtest.h>

#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <filesystem>
#include <fstream>

#include "image/image.hpp"

namespace {

namespace fs = std::filesystem;

class Png : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("orientlab-png-test-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

pixels::Rgba8Image gradient(int w, int h) {
  pixels::Rgba8Image img{w, h, std::vector<std::uint8_t>(std::size_t(w * h * 4))};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &img.rgba[std::size_t((y * w + x) * 4)];
      p[0] = std::uint8_t(x * 255 / (w - 1));
      p[1] = std::uint8_t(y * 255 / (h - 1));
      p[2] = std::uint8_t((x + y) % 256);
      p[3] = std::uint8_t(x == 0 ? 128 : 255);
    }
  return img;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<fs::path> entries(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename());
  return out;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const image::Error& e) {
    return e.what();
  }
  return "";
}

const std::string kJson = "{\n  \"format\": \"orientlab-scene\",\n  \"mesh\": \"/tmp/ä ü.obj\",\n  \"t\": [0.5]\n}\n";

TEST_F(Png, PixelsAndSceneRoundTrip) {
  const auto img = gradient(37, 21);
  image::write_png(dir_ / "a.png", img, kJson, image::Overwrite::no);
  const auto back = image::read_png(dir_ / "a.png");
  EXPECT_EQ(back.image, img);  // top row first both ways, alpha kept
  ASSERT_TRUE(back.scene_json.has_value());
  EXPECT_EQ(*back.scene_json, kJson);
  EXPECT_EQ(entries(dir_), std::vector<fs::path>{"a.png"});  // no temporary left behind
}

TEST_F(Png, ExistingFileIsNeverOverwrittenSilently) {
  const auto first = gradient(8, 8);
  image::write_png(dir_ / "a.png", first, "first", image::Overwrite::no);
  const std::string before = slurp(dir_ / "a.png");
  const std::string e = error_of([&] { image::write_png(dir_ / "a.png", gradient(9, 9), "second", image::Overwrite::no); });
  EXPECT_EQ(e, (dir_ / "a.png").string() + ": already exists (not overwritten)");
  EXPECT_EQ(slurp(dir_ / "a.png"), before);
  EXPECT_EQ(entries(dir_), std::vector<fs::path>{"a.png"});

  image::write_png(dir_ / "a.png", gradient(9, 9), "second", image::Overwrite::yes);
  const auto back = image::read_png(dir_ / "a.png");
  EXPECT_EQ(back.image.width, 9);
  EXPECT_EQ(*back.scene_json, "second");
  EXPECT_EQ(entries(dir_), std::vector<fs::path>{"a.png"});
}

TEST_F(Png, FailedWritesLeaveNothingHalfWritten) {
  // Into a missing directory: no file at all.
  const std::string e = error_of([&] { image::write_png(dir_ / "no" / "a.png", gradient(4, 4), "", image::Overwrite::yes); });
  EXPECT_NE(e.find((dir_ / "no" / "a.png").string() + ": cannot create a temporary file beside it: No such file or "
                   "directory"),
            std::string::npos)
      << e;
  // Onto a directory: the PNG is complete in its temporary, the rename fails, the temporary is removed.
  fs::create_directories(dir_ / "taken.png");
  const std::string e2 = error_of([&] { image::write_png(dir_ / "taken.png", gradient(4, 4), "", image::Overwrite::yes); });
  EXPECT_NE(e2.find("taken.png: cannot put the file in place"), std::string::npos) << e2;
  EXPECT_EQ(entries(dir_), std::vector<fs::path>{"taken.png"});
  EXPECT_TRUE(fs::is_empty(dir_ / "taken.png"));
  // A buffer that does not match its size is refused before anything is written.
  pixels::Rgba8Image bad{4, 4, std::vector<std::uint8_t>(10)};
  EXPECT_NE(error_of([&] { image::write_png(dir_ / "b.png", bad, "", image::Overwrite::yes); }).find("does not match"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "b.png"));
}

TEST_F(Png, BadFilesAreClearErrorsNamingTheFile) {
  const fs::path absent = dir_ / "absent.png";
  EXPECT_NE(error_of([&] { image::read_png(absent); })
                .find(absent.string() + ": cannot open a PNG file: No such file or directory"),
            std::string::npos)
      << error_of([&] { image::read_png(absent); });

  std::ofstream(dir_ / "garbage.png") << "this is not a picture";
  const std::string g = error_of([&] { image::read_png(dir_ / "garbage.png"); });
  EXPECT_NE(g.find((dir_ / "garbage.png").string() + ":"), std::string::npos) << g;

  std::ofstream(dir_ / "pic.ppm") << "P3\n2 1\n255\n255 0 0 0 255 0\n";
  EXPECT_NE(error_of([&] { image::read_png(dir_ / "pic.ppm"); }).find("pic.ppm: not a PNG file (no PNG signature)"), std::string::npos)
      << error_of([&] { image::read_png(dir_ / "pic.ppm"); });

  image::write_png(dir_ / "whole.png", gradient(64, 64), kJson, image::Overwrite::no);
  const std::string bytes = slurp(dir_ / "whole.png");
  std::ofstream(dir_ / "cut.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const std::string c = error_of([&] { image::read_png(dir_ / "cut.png"); });
  EXPECT_NE(c.find((dir_ / "cut.png").string() + ": truncated PNG (chunk "), std::string::npos) << c;
}


// PNG's CRC-32 (ISO 3309), to forge a valid header.
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

void put_be32(std::string& s, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s[at + std::size_t(i)] = char((v >> (24 - 8 * i)) & 0xFF);
}

TEST_F(Png, AHeaderClaimingAHugeImageIsRefusedBeforeDecoding) {
  // A 300-byte PNG whose header claims 30000 x 30000 cost 3.6 GB before it failed.
  image::write_png(dir_ / "small.png", gradient(4, 4), "", image::Overwrite::no);
  std::string bytes = slurp(dir_ / "small.png");
  ASSERT_EQ(bytes.substr(12, 4), "IHDR");
  put_be32(bytes, 16, 30000);
  put_be32(bytes, 20, 30000);
  put_be32(bytes, 29, crc32(bytes.substr(12, 17)));
  std::ofstream(dir_ / "bomb.png", std::ios::binary) << bytes;
  EXPECT_EQ(error_of([&] { image::read_png(dir_ / "bomb.png"); }),
            (dir_ / "bomb.png").string() + ": 30000 x 30000 pixels, over the limit of 16777216 pixels (width x height)");
}

// Opened once and checked through the descriptor: no FIFO blocks the reader, no device is read without end,
// and a symlink is judged by what it points at (the same open, not an earlier stat of the name).
TEST_F(Png, OnlyRegularFilesAreRead) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo.png").c_str(), 0600), 0);  // reading it would block: ctest's timeout fails it
  EXPECT_NE(error_of([&] { image::read_png(dir_ / "fifo.png"); }).find("is a FIFO, not a regular file (a PNG file)"),
            std::string::npos);
  EXPECT_NE(error_of([&] { image::read_png("/dev/zero"); }).find("is a character device, not a regular file"),
            std::string::npos);
  fs::create_symlink("/dev/zero", dir_ / "zero.png");
  EXPECT_NE(error_of([&] { image::read_png(dir_ / "zero.png"); })
                .find("zero.png: is a character device, not a regular file (a PNG file)"),
            std::string::npos);
  fs::create_symlink(dir_ / "fifo.png", dir_ / "to-fifo.png");
  EXPECT_NE(error_of([&] { image::read_png(dir_ / "to-fifo.png"); }).find("is a FIFO"), std::string::npos);
  EXPECT_NE(error_of([&] { image::read_png(dir_); }).find("is a directory"), std::string::npos);
}

// A small tmpfs: a real "No space left on device" (it linked a truncated PNG into place). Needs root to mount
// (CI runs as root); skipped otherwise.
TEST_F(Png, AFullDiskFailsTheWriteAndLeavesNothing) {
  const fs::path mnt = dir_ / "small";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=16k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root): " << std::strerror(errno);
  std::string e;
  try {
    pixels::Rgba8Image noise = gradient(256, 256);  // 256 KiB that do not compress into 16 KiB
    std::uint32_t x = 12345;
    for (auto& p : noise.rgba) p = std::uint8_t((x = x * 1664525u + 1013904223u) >> 24);
    image::write_png(mnt / "shot.png", noise, "", image::Overwrite::no);
  } catch (const image::WriteError& w) {
    e = w.what();
  }
  const auto left = entries(mnt);
  ::umount(mnt.c_str());
  EXPECT_NE(e.find("shot.png: cannot write: No space left on device"), std::string::npos) << e;
  EXPECT_TRUE(left.empty()) << left.front();
}

TEST(Compare, CountsFailingPixelsAndChecksSizes) {
  const auto a = gradient(16, 16);
  auto b = a;
  const auto same = image::compare(a, b, 0.1f, 0.01f);
  EXPECT_EQ(same.n_fail, 0u);
  EXPECT_EQ(same.max_error, 0.0);
  b.rgba[(5 * 16 + 3) * 4 + 1] ^= 0xff;  // one channel of one pixel far off
  b.rgba[(5 * 16 + 3) * 4 + 2] ^= 0xff;  // and another channel of the same pixel
  b.rgba[(9 * 16 + 9) * 4 + 0] ^= 0x04;  // a small difference elsewhere: warn, not fail
  const auto diff = image::compare(a, b, 0.1f, 0.01f);
  EXPECT_EQ(diff.n_fail, 1u);  // counted per pixel, not per channel
  EXPECT_EQ(diff.n_warn, 2u);
  EXPECT_EQ(diff.max_x, 3);
  EXPECT_EQ(diff.max_y, 5);
  EXPECT_GT(diff.max_error, 0.5);

  const auto picture = image::difference_picture(a, b, 0.1f, 0.01f);
  const std::uint8_t* red = &picture.rgba[(5 * 16 + 3) * 4];
  EXPECT_EQ(red[0], 255);
  EXPECT_EQ(red[1], 40);

  const std::string e = error_of([&] { image::compare(a, gradient(16, 15), 0.1f, 0.01f); });
  EXPECT_EQ(e, "image sizes differ: expected 16x16, actual 16x15");
}

}  // namespace
