// The real binary against hostile input and failing output: a full disk, a full or closed stdout, NaN and
// out-of-range numeric options, a shared PNG whose embedded scene reaches for files or nests without end.
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "golden_test_util.hpp"
#include "image/image.hpp"

namespace {

using namespace golden_test;

class HostileCli : public TempDirTest {
 protected:
  fs::path scene(const std::string& name, const std::string& body) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << R"({"format": "orientlab-scene", "version": 1, "width": 96, "height": 64)" << body << "}";
    return p;
  }
  // A PNG as a classmate could share it: any pixels, any text as its embedded scene.
  fs::path forged_png(const std::string& name, const std::string& json) {
    image::write_png(dir_ / name, image::Rgba8{2, 2, std::vector<std::uint8_t>(16, 200)}, json, image::Overwrite::no);
    return dir_ / name;
  }
  std::vector<std::string> entries(const fs::path& d) const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
    return out;
  }
};

TEST_F(HostileCli, RenderOntoAFullDiskFailsWithTheReasonAndLeavesNothing) {
  const fs::path mnt = dir_ / "small";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=8k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root): " << std::strerror(errno);
  const auto r = orientlab("render --scene " + q(kScenes / "quat_identity.json") + " --out " + q(mnt / "shot.png"));
  const auto left = entries(mnt);
  ::umount(mnt.c_str());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("shot.png: cannot write: No space left on device"), std::string::npos) << r.output;
  EXPECT_TRUE(left.empty()) << left.front();  // no truncated PNG, no temporary
}

// `orientlab ARGS` with stdout sent to `stdout_to`, stderr captured.
RunResult with_stdout(const std::string& args, const std::string& stdout_to) {
  RunResult r;
  const std::string cmd = "'" + kExe + "' " + args + " 2>&1 " + stdout_to;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) r.output += buf;
  const int rc = ::pclose(p);
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return r;
}

TEST_F(HostileCli, ConvertToAFullOrClosedStdoutSaysWhy) {
  const auto full = with_stdout("convert --from quat --to matrix 1 0 0 0", ">/dev/full");
  EXPECT_EQ(full.status, 1);
  EXPECT_NE(full.output.find("cannot write the output to standard output: No space left on device"), std::string::npos)
      << full.output;
  const auto closed = with_stdout("convert --from quat --to matrix 1 0 0 0", ">&-");
  EXPECT_EQ(closed.status, 1);
  EXPECT_NE(closed.output.find("cannot write the output to standard output: Bad file descriptor"), std::string::npos)
      << closed.output;
}

TEST_F(HostileCli, NumericOptionsRefuseNanAndInfNamingTheOption) {
  const std::string s = q(scene("s.json", ""));
  const std::string out = " --out " + q(dir_ / "o.png");
  struct Case {
    std::string args, expected;
  };
  for (const Case& c : {
           Case{"render --scene " + s + out + " --width nan", "--width: expected a finite number in [16, 8192], got 'nan'"},
           Case{"render --scene " + s + out + " --height inf", "--height: expected a finite number in [16, 8192], got 'inf'"},
           Case{"render --scene " + s + out + " --frames -nan", "--frames: expected a finite number in [2, 100000]"},
           Case{"render --scene " + s + out + " --width 99999999999",
                "--width: expected an integer in [16, 8192], got '99999999999'"},
           Case{"compare --time nan", "--time: expected a finite number in [0, 60], got 'nan'"},
           Case{"integrate --rep quat --omega 0 0 1 --dt 0.1 --steps -1",
                "--steps: expected an integer in [0, 2147483647], got '-1'"},
           Case{"integrate --rep quat --omega 0 0 1 --dt 0.1 --steps 1e999",
                "--steps: expected an integer in [0, 2147483647], got '1e999'"},
           Case{"integrate --rep quat --omega 0 0 1 --dt 0.1 --steps inf",
                "--steps: expected a finite number in [0, 2147483647], got 'inf'"},
           Case{"--ui-scale nan", "--ui-scale: expected a finite number in [0.5, 4], got 'nan'"},
           Case{"--fixed-dt nan", "--fixed-dt: expected a finite number in [0.0001, 1], got 'nan'"},
           Case{"--slide inf", "--slide: expected a finite number in [1, "},
           Case{"--quit-after-frames nan", "--quit-after-frames: expected a finite number in [0, "},
       }) {
    const auto r = orientlab(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << "\n" << r.output;
  }
}

TEST_F(HostileCli, APngsSceneReadsOnlyBelowThePngsFolder) {
  for (const std::string mesh : {"/etc/passwd", "../../../../etc/passwd", "/proc/self/environ"}) {
    const fs::path png = forged_png("forged.png", R"({"format": "orientlab-scene", "version": 1, "mesh": ")" + mesh + "\"}");
    const auto r = orientlab("render --from-png " + q(png) + " --out " + q(dir_ / "again.png"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("a scene from a PNG may name only \"airplane\" or an OBJ file in the PNG's own folder"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("root:"), std::string::npos) << r.output;
    fs::remove(png);
  }
  EXPECT_FALSE(fs::exists(dir_ / "again.png"));
}

TEST_F(HostileCli, DeepNestingFromAPngOrAGoldenSceneIsAnErrorNotACrash) {
  const std::string deep = "[" + std::string(100000, '[') + std::string(100001, ']');
  const fs::path png = forged_png("deep.png", R"({"format": "orientlab-scene", "version": 1, "ghosts": )" + deep + "}");
  const auto r = orientlab("render --from-png " + q(png) + " --out " + q(dir_ / "again.png"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("nested deeper than the limit of 32"), std::string::npos) << r.output;

  fs::create_directories(dir_ / "scenes");
  std::ofstream(dir_ / "scenes" / "deep.json") << R"({"format": "orientlab-scene", "version": 1, "camera": )" << deep << "}";
  const auto g = orientlab("golden check --scenes " + q(dir_ / "scenes") + " --golden " + q(dir_) + " --report " +
                           q(dir_ / "report"));
  EXPECT_EQ(g.status, 1) << g.output;  // a failing suite with its report, not a dead one
  EXPECT_NE(g.output.find("FAIL  deep"), std::string::npos) << g.output;
  EXPECT_NE(g.output.find("nested deeper than the limit of 32"), std::string::npos) << g.output;
}

TEST_F(HostileCli, ScreenshotOnQuitNeverOverwrites) {
  std::ofstream(dir_ / "taken.png") << "precious";
  const auto r = orientlab("--screenshot-on-quit " + q(dir_ / "taken.png") + " --quit-after-frames 1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("taken.png: already exists (not overwritten)"), std::string::npos) << r.output;
  std::ifstream in(dir_ / "taken.png");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "precious");
}

}  // namespace
