#pragma once
// Helpers shared by the golden-image tests: paths baked in by CMake, running the real binary, temp folders.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace golden_test {

namespace fs = std::filesystem;

inline const fs::path kGoldenDir = ORIENTLAB_GOLDEN_DIR;  // tests/golden in the source tree
inline const fs::path kScenes = kGoldenDir / "scenes";
inline const std::string kExe = ORIENTLAB_EXE;            // build/orientlab

struct RunResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// Runs `orientlab ARGS` through the shell (ARGS already quoted), capturing its output.
inline RunResult orientlab(const std::string& args) {
  RunResult r;
  const std::string cmd = "'" + kExe + "' " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) r.output += buf;
  const int rc = ::pclose(p);
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return r;
}

// Single-quoted for the shell (built up with += : GCC 12 warns falsely on "'" + std::string&&).
inline std::string q(const fs::path& p) {
  std::string s = "'";
  s += p.string();
  s += "'";
  return s;
}

// A fresh temporary folder per test, removed afterwards.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("orientlab-golden-test-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace golden_test
