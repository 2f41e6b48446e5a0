// The scene parser against hostile input: each class refused with the parser's own error (file and key path),
// never a crash, a raw library exception, a quadratic wait, a control character on the terminal or an
// allocation the input's size does not justify.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scene/json.hpp"
#include "scene/limits.hpp"

namespace fs = std::filesystem;

namespace {

std::string with(const std::string& body) {
  return R"({"format": "orientlab-scene", "version": 1)" + std::string(body.empty() ? "" : ", ") + body + "}";
}

std::string error_of(const std::string& text) {
  try {
    scene::parse_scene(text, "scene.json");
  } catch (const scene::ParseError& e) {
    return e.what();
  }
  return "";
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

const char* kInterpolation = R"("interpolation": {"from": {"rep": "quat", "value": [1, 0, 0, 0]},
                                                  "to": {"rep": "quat", "value": [0, 0, 0, 1]}})";

TEST(HostileJson, ANumberBeyondADoubleNamesItsKeyPath) {
  EXPECT_EQ(error_of(with(R"("orientation": {"rep": "quat", "value": [1, 1e309, 0, 0]})")),
            "scene.json: /orientation/value/1: a number out of the range of a double (at most about 1.8e308)");
  EXPECT_EQ(error_of(with(R"("camera": {"yaw": -1e400})")),
            "scene.json: /camera/yaw: a number out of the range of a double (at most about 1.8e308)");
}

TEST(HostileJson, DeepNestingIsRefusedUnderAnyKey) {
  // 100,000 levels (200 KB): refused at the depth limit, before the parser builds (or anything walks) more.
  const int n = 100000;
  for (const std::string key : {"ghosts", "camera", "nothing_known"}) {
    const std::string arrays = with("\"" + key + "\": " + repeat("[", n) + repeat("]", n));
    EXPECT_NE(error_of(arrays).find("nested deeper than the limit of 32 arrays and objects"), std::string::npos)
        << key << ": " << error_of(arrays);
    const std::string objects = with("\"" + key + "\": " + repeat("{\"a\": ", n) + "1" + repeat("}", n));
    EXPECT_NE(error_of(objects).find("nested deeper than the limit of 32"), std::string::npos) << key;
  }
  // Nesting within the limit is not refused for its depth (only for what it is).
  EXPECT_EQ(error_of(with("\"ghosts\": " + repeat("[", 20) + repeat("]", 20))).find("nested"), std::string::npos);
}

TEST(HostileJson, ManyKeysAreCheckedInLinearTime) {
  // 70,000 keys (under the 1 MiB limit): the duplicate check is a hash set per object; a list searched per
  // key takes tens of seconds here (ctest's timeout).
  std::string keys;
  for (int i = 0; i < 70000; ++i) keys += (i ? ", \"k" : "\"k") + std::to_string(i) + "\": 1";
  EXPECT_EQ(error_of(with(R"("camera": {)" + keys + "}")),
            "scene.json: /camera/k0: unknown key (known here: yaw, pitch, distance, fov)");
  EXPECT_EQ(error_of(with(R"("camera": {)" + keys + ", \"k69999\": 2}")), "scene.json: /camera/k69999: duplicate key");
}

TEST(HostileJson, NothingMayFollowTheDocument) {
  EXPECT_EQ(error_of(with("") + std::string("\0garbage", 8)),
            "scene.json: /: a NUL byte at byte 43 (a scene is JSON text, nothing after it)");
  EXPECT_NE(error_of(with("") + std::string("\0", 1)).find("a NUL byte"), std::string::npos);
  EXPECT_NE(error_of(with("") + " x").find("JSON syntax error"), std::string::npos);
  EXPECT_NE(error_of(with("") + "{}").find("JSON syntax error"), std::string::npos);
  EXPECT_EQ(error_of(with("") + " \n\t"), "");  // white space is not data
}

TEST(HostileJson, ControlCharactersNeverReachTheTerminal) {
  const std::string e = error_of(with(R"("\u001b[31mred\u0007": 1)"));
  EXPECT_EQ(e.find('\x1b'), std::string::npos) << e;
  EXPECT_EQ(e.find('\x07'), std::string::npos) << e;
  EXPECT_NE(e.find(R"(/\x1b[31mred\x07: unknown key)"), std::string::npos) << e;
  const std::string v = error_of(with(R"("mesh": "airplane", "overlays": {"gimbal_rings": {"sequence": "\u009b2J"}})"));
  EXPECT_EQ(v.find("\xc2\x9b"), std::string::npos) << v;
  // A long value is quoted short.
  const std::string long_rep = error_of(with(R"("orientation": {"rep": ")" + std::string(5000, 'q') + R"(", "value": [1]})"));
  EXPECT_LT(long_rep.size(), 300u) << long_rep;
}

TEST(HostileJson, QuaternionsOfAnyNonZeroNormAsTheCalculator) {
  for (const char* value : {"[1e-300, 0, 0, 0]", "[1e300, 1e300, 0, 0]", "[0, 0, 1e-310, 0]"})
    EXPECT_EQ(error_of(with(std::string(R"("orientation": {"rep": "quat", "value": )") + value + "}")), "") << value;
  EXPECT_NE(error_of(with(R"("orientation": {"rep": "quat", "value": [0, 0, 0, 0]})")).find("zero-length"),
            std::string::npos);
}

TEST(HostileJson, SizesAreBoundedBeforeAllocating) {
  // Trails: 2,000 points × 100,000 samples grew to 23.7 GB.
  const std::string points = "[" + repeat("[1, 0, 0], ", 1999) + "[1, 0, 0]]";
  EXPECT_EQ(error_of(with(std::string(kInterpolation) + R"(, "trails": {"points": )" + points + R"(, "samples": 100000})")),
            "scene.json: /trails/points: 2000 trail points, over the limit of 64");
  const std::string forty = "[" + repeat("[1, 0, 0], ", 39) + "[1, 0, 0]]";
  EXPECT_EQ(error_of(with(std::string(kInterpolation) + R"(, "trails": {"points": )" + forty + R"(, "samples": 100000})")),
            "scene.json: /trails/samples: 40 points x 100000 samples, over the limit of 1000000 trail samples in all");
  const std::string ghosts = "[" + repeat("0.5, ", 300) + "0.5]";
  EXPECT_EQ(error_of(with(std::string(kInterpolation) + R"(, "ghosts": {"t": )" + ghosts + "}")),
            "scene.json: /ghosts/t: 301 ghosts (orientations and t together), over the limit of 256");
  EXPECT_EQ(error_of(with(R"("width": 8192, "height": 8192)")),
            "scene.json: /width: 8192 x 8192 pixels, over the limit of 16777216 pixels (width x height)");
  EXPECT_EQ(error_of(with(R"("width": 4096, "height": 4096, "msaa": 16)")),
            "scene.json: /width: 4096 x 4096 pixels x 16 msaa samples, over the limit of 67108864 samples "
            "(width x height x msaa)");
  EXPECT_EQ(error_of(with(R"("width": 1280, "height": 720, "msaa": 16)")), "");
  const std::string big = with(R"("mesh": ")" + std::string(scene::kMaxSceneBytes, 'a') + "\"");
  EXPECT_NE(error_of(big).find("over the limit of 1048576 bytes for a scene"), std::string::npos);
}

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("orientlab_hostile_scene_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "pngs" / "sub");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string load_error(const fs::path& p) {
    try {
      scene::load_scene_file(p);
    } catch (const scene::ParseError& e) {
      return e.what();
    }
    return "";
  }
  std::string embedded_error(const std::string& mesh) {
    try {
      scene::parse_embedded_scene(with(R"("mesh": ")" + mesh + "\""), dir_ / "pngs" / "shot.png");
    } catch (const scene::ParseError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(SceneFiles, OnlyRegularFilesAreReadAsScenes) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo.json").c_str(), 0600), 0);
  EXPECT_NE(load_error(dir_ / "fifo.json").find("is a FIFO, not a regular file (the scene file)"), std::string::npos);
  EXPECT_NE(load_error("/dev/zero").find("is a character device"), std::string::npos);
  EXPECT_NE(load_error(dir_).find("is a directory"), std::string::npos);
  std::ofstream(dir_ / "dev.json") << with(R"("mesh": "/dev/zero")");
  EXPECT_NE(load_error(dir_ / "dev.json").find("/mesh: /dev/zero is not a regular file"), std::string::npos);
}

TEST_F(SceneFiles, AScenFromAPngReadsOnlyBelowThePngsFolder) {
  std::ofstream(dir_ / "pngs" / "sub" / "m.obj") << "v 0 0 0\n";
  std::ofstream(dir_ / "outside.obj") << "v 0 0 0\n";
  fs::create_symlink(dir_ / "outside.obj", dir_ / "pngs" / "link.obj");
  EXPECT_EQ(embedded_error("sub/m.obj"), "");
  EXPECT_EQ(embedded_error("airplane"), "");
  for (const std::string bad : {"/etc/passwd", "../outside.obj", "sub/../../outside.obj", "/proc/self/environ"})
    EXPECT_NE(embedded_error(bad).find("a scene from a PNG may name only \"airplane\" or an OBJ file in the PNG's "
                                       "own folder or below"),
              std::string::npos)
        << bad << ": " << embedded_error(bad);
  EXPECT_NE(embedded_error("link.obj").find("no such OBJ file in the PNG's folder or below"), std::string::npos);
  ASSERT_EQ(::mkfifo((dir_ / "pngs" / "fifo.obj").c_str(), 0600), 0);
  EXPECT_NE(embedded_error("fifo.obj").find("not a regular file"), std::string::npos);
  // A scene file named by the user may name any regular file of theirs.
  std::ofstream(dir_ / "mine.json") << with("\"mesh\": \"" + (dir_ / "outside.obj").string() + "\"");
  EXPECT_EQ(load_error(dir_ / "mine.json"), "");
}

}  // namespace

namespace {

TEST(HostileJson, AnIntegrationThatOverflowsIsRefused) {
  EXPECT_EQ(error_of(with(R"("integration": {"rep": "matrix", "omega": [1e300, 1e300, 0], "dt": 1e6, "steps": 50})")),
            "scene.json: /integration: the run overflows: after 50 steps the body's map is not finite (take a "
            "smaller omega or dt)");
  EXPECT_EQ(error_of(with(R"("integration": {"rep": "quat", "omega": [0, 0, 90], "dt": 0.05, "steps": 20})")), "");
}

}  // namespace
