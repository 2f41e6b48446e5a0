// Hostile-input file handling: only regular files are read, within a limit; every write is atomic and checked
// (a full disk, a signal mid-write, threads writing at once leave nothing half-written and no temporary).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "sys/files.hpp"
#include "sys/text.hpp"

namespace fs = std::filesystem;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const sys::FileError& e) {
    return e.what();
  }
  return "";
}

// "tN.bin", built by appending: GCC 12 warns wrongly (-Wrestrict) on "t" + std::string.
std::string numbered(int t) {
  std::string name = std::to_string(t);
  name.insert(0, 1, 't');
  name += ".bin";
  return name;
}

std::string content(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("orientlab_files_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  // out.bin written once without replacing; a second such write is refused and changes nothing.
  void expect_a_second_write_is_refused() {
    sys::write_file_atomically(dir_ / "out.bin", "first", sys::Replace::no);
    EXPECT_EQ(content(dir_ / "out.bin"), "first");
    const std::string e = error_of([&] { sys::write_file_atomically(dir_ / "out.bin", "second", sys::Replace::no); });
    EXPECT_NE(e.find("already exists (not overwritten)"), std::string::npos) << e;
    EXPECT_EQ(content(dir_ / "out.bin"), "first");
  }
  fs::path dir_;
};


TEST_F(Files, ReadsARegularFileWithinItsLimit) {
  std::ofstream(dir_ / "a.txt") << "hello";
  EXPECT_EQ(sys::read_regular_file(dir_ / "a.txt", 5, "a test file"), "hello");
  EXPECT_NE(error_of([&] { sys::read_regular_file(dir_ / "a.txt", 4, "a test file"); })
                .find("5 bytes is larger than the limit for a test file (4 bytes)"),
            std::string::npos);
}

TEST_F(Files, RefusesAFifoWithoutBlocking) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  // Nobody writes to the FIFO: reading it would block forever (ctest's timeout is the failure then).
  EXPECT_NE(error_of([&] { sys::read_regular_file(dir_ / "fifo", 100, "a scene file"); })
                .find("is a FIFO, not a regular file (a scene file)"),
            std::string::npos);
}

TEST_F(Files, RefusesDevicesAndDirectories) {
  EXPECT_NE(error_of([&] { sys::read_regular_file("/dev/zero", 100, "a mesh file"); }).find("is a character device"),
            std::string::npos);
  EXPECT_NE(error_of([&] { sys::read_regular_file(dir_, 100, "a mesh file"); }).find("is a directory"),
            std::string::npos);
  EXPECT_NE(error_of([&] { sys::read_regular_file(dir_ / "missing", 100, "a mesh file"); })
                .find("cannot open a mesh file: No such file or directory"),
            std::string::npos);
}

TEST_F(Files, WritesAtomicallyAndNeverReplacesWithoutBeingTold) {
  expect_a_second_write_is_refused();
  sys::write_file_atomically(dir_ / "out.bin", "second", sys::Replace::yes);
  EXPECT_EQ(content(dir_ / "out.bin"), "second");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.bin"});  // no temporary left
}

TEST_F(Files, AFailedWriteSaysWhyAndLeavesNothing) {
  const std::string e = error_of([&] { sys::write_file_atomically(dir_ / "no" / "out.bin", "x", sys::Replace::yes); });
  EXPECT_NE(e.find("No such file or directory"), std::string::npos) << e;
  {
    sys::AtomicFile abandoned(dir_ / "late.bin", sys::Replace::no);
    abandoned.write("part of it");
  }  // destroyed without commit(): as if an exception had left mid-write
  EXPECT_TRUE(entries().empty());
}

TEST_F(Files, ThreadsWritingAtOnceNeverShareATemporary) {
  // The temporaries' names come from one atomic counter: with a plain counter two threads could pick the same
  // name, and one would put the other's half-written bytes in place.
  std::vector<std::thread> threads;
  std::atomic<int> failures{0};
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&, t] {
      const std::string text(100000, char('a' + t));
      for (int i = 0; i < 20; ++i) {
        try {
          sys::write_file_atomically(dir_ / numbered(t), text, sys::Replace::yes);
          sys::write_file_atomically(dir_ / "shared.bin", text, sys::Replace::yes);
        } catch (const sys::FileError&) {
          ++failures;
        }
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
  for (int t = 0; t < 8; ++t) EXPECT_EQ(content(dir_ / numbered(t)), std::string(100000, char('a' + t)));
  const std::string shared = content(dir_ / "shared.bin");
  ASSERT_EQ(shared.size(), 100000u);
  EXPECT_EQ(shared, std::string(100000, shared[0]));  // one writer's bytes, whole
  EXPECT_EQ(entries().size(), 9u);                  // no temporary left
  EXPECT_EQ(sys::temporaries_in_flight(), 0);
}

// vfat and exFAT (a USB stick) have no hard links: link(2) fails with EPERM there. The seam's link says so, as
// those file systems do; the write then goes through renameat2(RENAME_NOREPLACE), which refuses an existing
// file in the same way.
int link_without_hard_links(const char*, const char*) {
  errno = EPERM;
  return -1;
}
int rename_noreplace_unsupported(const char*, const char*) {
  errno = EINVAL;
  return -1;
}

struct SelectedPlaceOperations {
  explicit SelectedPlaceOperations(sys::PlaceOperations ops) : previous(sys::select_place_operations(ops)) {}
  ~SelectedPlaceOperations() { sys::select_place_operations(previous); }
  sys::PlaceOperations previous;
};

TEST_F(Files, WithoutHardLinksARenameThatRefusesToReplacePutsTheFileInPlace) {
  const SelectedPlaceOperations vfat({link_without_hard_links, sys::system_place_operations().rename_noreplace});
  expect_a_second_write_is_refused();
  EXPECT_EQ(entries(), std::vector<std::string>{"out.bin"});  // no temporary left
}

TEST_F(Files, WithNeitherHardLinksNorANoReplaceRenameNothingIsWrittenAndTheMessageSaysWhy) {
  const SelectedPlaceOperations neither({link_without_hard_links, rename_noreplace_unsupported});
  const std::string e = error_of([&] { sys::write_file_atomically(dir_ / "out.bin", "x", sys::Replace::no); });
  EXPECT_NE(e.find("no hard links and no rename that refuses to replace (Invalid argument); not written"),
            std::string::npos)
      << e;
  EXPECT_TRUE(entries().empty());
  sys::write_file_atomically(dir_ / "out.bin", "x", sys::Replace::yes);  // replacing needs neither
  EXPECT_EQ(content(dir_ / "out.bin"), "x");
}

TEST_F(Files, AScratchFileIsPrivateAndRemovedWithItsOwner) {
  ::setenv("TMPDIR", dir_.c_str(), 1);
  std::string path;
  {
    const sys::ScratchFile scratch("orientlab-test");
    path = scratch.path();
    EXPECT_EQ(fs::path(path).parent_path(), dir_);
    EXPECT_EQ(fs::path(path).filename().string().rfind("orientlab-test-", 0), 0u) << path;
    EXPECT_EQ(fs::status(path).permissions() & fs::perms::others_read, fs::perms::none);
    EXPECT_EQ(sys::temporaries_in_flight(), 1);
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(sys::temporaries_in_flight(), 0);
  ::setenv("TMPDIR", (dir_ / "missing").c_str(), 1);
  const std::string e = error_of([] { const sys::ScratchFile scratch("orientlab-test"); });
  ::unsetenv("TMPDIR");
  EXPECT_NE(e.find("missing: cannot make a scratch file there: No such file or directory"), std::string::npos) << e;
}

// A small tmpfs: a real "No space left on device". Mounting needs root (CI runs as root); skipped otherwise.
TEST_F(Files, AFullDiskIsAnErrorWithTheOsReasonAndLeavesNothing) {
  const fs::path mnt = dir_ / "small";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root): " << std::strerror(errno);
  const std::string e = error_of([&] { sys::write_file_atomically(mnt / "big.bin", std::string(1 << 20, 'x'), sys::Replace::no); });
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(mnt)) left.push_back(entry.path().filename().string());
  ::umount(mnt.c_str());
  EXPECT_NE(e.find("cannot write: No space left on device"), std::string::npos) << e;
  EXPECT_TRUE(left.empty()) << left.front();
}

// A real child process killed by SIGTERM in the middle of a write: the temporary must go with it. The child
// says (through a pipe) when its temporary exists, then waits; the test waits for that word, never a time.
// A real child process killed by SIGTERM/SIGINT while its temporary (or scratch file) exists: the file must go
// with it. The child says (through a pipe) when its file exists, then waits; the test waits for that word,
// never a time.
void expect_a_signal_removes_what(const fs::path& dir, const std::function<void()>& make_and_wait,
                                  const std::string& prefix) {
  for (int sig : {SIGTERM, SIGINT}) {
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(ready[0]);
      ::dup2(ready[1], 100);  // make_and_wait writes its word to fd 100
      make_and_wait();
      ::_exit(3);
    }
    ::close(ready[1]);
    char word = 0;
    ASSERT_EQ(::read(ready[0], &word, 1), 1);
    ::close(ready[0]);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    ASSERT_EQ(names.size(), 1u);  // the file, in flight
    EXPECT_EQ(names[0].rfind(prefix, 0), 0u) << names[0];
    ASSERT_EQ(::kill(child, sig), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;  // the signal's own exit, re-raised
    EXPECT_TRUE(fs::is_empty(dir));
  }
}

void say_ready_and_wait() {
  const char word = 'w';
  if (::write(100, &word, 1) != 1) ::_exit(3);
  for (;;) ::pause();  // until the signal arrives
}

TEST_F(Files, SigtermMidWriteRemovesTheTemporary) {
  expect_a_signal_removes_what(
      dir_,
      [&] {
        sys::AtomicFile f(dir_ / "out.bin", sys::Replace::no);
        f.write(std::string(4096, 'x'));
        say_ready_and_wait();
      },
      ".out.bin.tmp-");
}

TEST_F(Files, SigtermRemovesAScratchFile) {
  expect_a_signal_removes_what(
      dir_,
      [&] {
        ::setenv("TMPDIR", dir_.c_str(), 1);
        const sys::ScratchFile scratch("orientlab-gif");
        say_ready_and_wait();
      },
      "orientlab-gif-");
}

TEST(Text, EscapesControlCharactersAndShortensTokens) {
  EXPECT_EQ(sys::escaped("a\x1b[31mb\x07"), "a\\x1b[31mb\\x07");
  EXPECT_EQ(sys::escaped("\xc2\x9b" "2J"), "\\xc2\\x9b2J");  // U+009B, the one-byte CSI
  EXPECT_EQ(sys::escaped("grüße"), "grüße");
  EXPECT_EQ(sys::short_token("abcdefgh", 4), "abcd...");
  EXPECT_EQ(sys::short_token("ééé", 3), "é...");  // never cut inside a character
}

}  // namespace
