// The real binary against hostile input and failing output: a full disk, a full or closed stdout, NaN and
// out-of-range numeric options, a shared PNG whose embedded scene reaches for files or nests without end, a
// sequence whose later frame cannot be drawn, a signal while a GIF is encoded, memory running out.
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <thread>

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
    image::write_png(dir_ / name, pixels::Rgba8Image{2, 2, std::vector<std::uint8_t>(16, 200)}, json, image::Overwrite::no);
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

// nlerp from q to −q (shortest: false) is undefined at t = 1/2 only: frame 0 of 3 could be drawn, frame 1 cannot.
// Every moment is resolved before anything is written, so no f_000.png (nor a GIF) is left behind.
TEST_F(HostileCli, ALaterFrameThatCannotBeDrawnLeavesNoEarlierFrame) {
  const fs::path s = scene("antipodal.json", R"(, "interpolation": {"from": {"rep": "quat", "value": [1, 0, 0, 0]},
      "to": {"rep": "quat", "value": [-1, 0, 0, 0]}, "method": "nlerp", "shortest": false, "t": 0})");
  for (const std::string& out : {"--out " + q(dir_ / "f.png"), "--animation " + q(dir_ / "f.gif"),
                                "--out " + q(dir_ / "f.png") + " --animation " + q(dir_ / "f.gif")}) {
    const auto r = orientlab("render --scene " + q(s) + " --frames 3 " + out);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("nlerp of antipodal quaternions at t = 1/2 is undefined"), std::string::npos) << r.output;
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"antipodal.json"}) << out;
  }
}

// SIGTERM while the GIF is being encoded into its scratch file in TMPDIR: the scratch file goes with the
// process, and nothing is at the target. The test waits for the scratch file to exist (a private TMPDIR,
// looked at every millisecond: encoding 30 frames takes far longer), never for a time.
TEST_F(HostileCli, ASignalDuringAGifLeavesNoScratchFile) {
  const fs::path tmp = dir_ / "tmp";
  fs::create_directories(tmp);
  fs::create_directories(dir_ / "out");
  const std::string tmpdir = "TMPDIR=" + tmp.string();
  const std::string scene_file = (kScenes / "interp_slerp_050.json").string();
  const std::string gif = (dir_ / "out" / "slerp.gif").string();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::putenv(const_cast<char*>(tmpdir.c_str()));
    ::execl(kExe.c_str(), kExe.c_str(), "render", "--scene", scene_file.c_str(), "--frames", "30", "--width", "640",
            "--height", "480", "--animation", gif.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  bool seen = false;
  for (auto until = std::chrono::steady_clock::now() + std::chrono::seconds(300);
       !seen && std::chrono::steady_clock::now() < until;) {
    seen = !fs::is_empty(tmp);
    if (!seen && ::waitpid(child, &status, WNOHANG) == child) FAIL() << "orientlab ended before the scratch file was seen";
    if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(1));  // (polling, not waiting for a time)
  }
  ASSERT_TRUE(seen) << "no scratch file within 300 s";
  EXPECT_EQ(entries(tmp)[0].rfind("orientlab-gif-", 0), 0u) << entries(tmp)[0];
  ASSERT_EQ(::kill(child, SIGTERM), 0);
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_TRUE(fs::is_empty(tmp)) << entries(tmp)[0];
  EXPECT_TRUE(fs::is_empty(dir_ / "out")) << entries(dir_ / "out")[0];
}

// Memory that runs out (a 200 MB line under a 100 MB address-space limit) is "out of memory", exit 1 — not a
// bare "std::bad_alloc". ASan reserves terabytes of address space, so under it the limit cannot be set.
TEST_F(HostileCli, RunningOutOfMemoryIsSaidAsSuch) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ulimit -v and AddressSanitizer do not mix";
#else
  const std::string cmd = "head -c 200000000 /dev/zero | tr '\\0' 1 | (ulimit -v 100000; '" + kExe +
                          "' convert --from quat --to matrix) 2>&1";
  RunResult run;
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) run.output += buf;
  const int rc = ::pclose(p);
  run.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_EQ(run.output, "orientlab: out of memory\n");
#endif
}

}  // namespace
