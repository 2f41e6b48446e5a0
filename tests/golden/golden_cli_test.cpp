// `orientlab golden check | update` on a scratch suite: exit codes, the per-scene lines, the failure report
// (actual / expected / diff PNGs + index.html), and update rewriting only new or failing goldens.
#include <fstream>

#include "golden_test_util.hpp"
#include "image/image.hpp"

namespace {

using namespace golden_test;

class GoldenCli : public TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    fs::create_directories(dir_ / "suite" / "scenes");
    for (const char* name : {"quat_identity", "matrix_yaw90"})
      fs::copy_file(kScenes / (std::string(name) + ".json"), dir_ / "suite" / "scenes" / (std::string(name) + ".json"));
  }
  RunResult golden(const std::string& mode) {
    return orientlab("golden " + mode + " --scenes " + q(dir_ / "suite" / "scenes") + " --report " + q(dir_ / "report"));
  }
  fs::path png(const std::string& name) { return dir_ / "suite" / (name + ".png"); }
};

TEST_F(GoldenCli, UpdateWritesNewGoldensThenCheckPasses) {
  auto r = golden("check");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL  matrix_yaw90"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no golden"), std::string::npos) << r.output;

  r = golden("update");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("matrix_yaw90                 new"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("golden update: 2 of 2 goldens written"), std::string::npos) << r.output;
  // The committed goldens' pixels (same renderer, same scenes).
  EXPECT_EQ(image::read_png(png("quat_identity")).image, image::read_png(kGoldenDir / "quat_identity.png").image);

  r = golden("check");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("[ 1/2] pass  matrix_yaw90"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("golden check: all 2 scenes pass"), std::string::npos) << r.output;

  r = golden("update");
  EXPECT_NE(r.output.find("golden update: 0 of 2 goldens written"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("quat_identity                unchanged"), std::string::npos) << r.output;
}

TEST_F(GoldenCli, AFailureWritesTheReportAndUpdateRewritesOnlyIt) {
  ASSERT_EQ(golden("update").status, 0);
  // Swap one golden for another scene's picture: that scene must fail, the other pass.
  fs::copy_file(kGoldenDir / "quat_tilted.png", png("matrix_yaw90"), fs::copy_options::overwrite_existing);
  const auto before_identity = fs::last_write_time(png("quat_identity"));

  auto r = golden("check");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL  matrix_yaw90"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pass  quat_identity"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("golden check: 1 of 2 scenes FAIL"), std::string::npos) << r.output;
  for (const char* f : {"matrix_yaw90.actual.png", "matrix_yaw90.expected.png", "matrix_yaw90.diff.png", "index.html"})
    EXPECT_TRUE(fs::exists(dir_ / "report" / f)) << f;
  EXPECT_FALSE(fs::exists(dir_ / "report" / "quat_identity.actual.png"));
  std::ifstream html(dir_ / "report" / "index.html");
  const std::string text((std::istreambuf_iterator<char>(html)), {});
  EXPECT_NE(text.find("<img src=\"matrix_yaw90.diff.png\""), std::string::npos);
  EXPECT_NE(text.find("pixels over the fail threshold"), std::string::npos);

  r = golden("update");
  EXPECT_NE(r.output.find("matrix_yaw90                 updated (was: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("quat_identity                unchanged"), std::string::npos) << r.output;
  EXPECT_EQ(fs::last_write_time(png("quat_identity")), before_identity);
  EXPECT_EQ(golden("check").status, 0);
}

// A golden that still passes but uses more than half of its allowance is named in `check`, and only
// an update that names it refreshes it (a plain update leaves passing goldens alone).
TEST_F(GoldenCli, NearTheLimitIsReportedAndANamedUpdateRefreshesIt) {
  ASSERT_EQ(golden("update").status, 0);
  pixels::Rgba8Image picture = image::read_png(png("quat_identity")).image;
  const pixels::Rgba8Image original = picture;
  const std::size_t allowed = static_cast<std::size_t>(480 * 360 * 0.0005);  // 86 px
  for (std::size_t k = 0; k < allowed * 3 / 4; ++k) picture.rgba[k * 4 * 37] ^= 0x80;  // 64 px far off
  image::write_png(png("quat_identity"), picture, "", image::Overwrite::yes);

  auto r = golden("check");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("pass  quat_identity                64 px over 0.1 (allowed 86)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("near the limit"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("orientlab golden update quat_identity\n"), std::string::npos) << r.output;

  r = golden("update");  // the pixels pass: kept; the scene the write above left out is put back
  EXPECT_NE(r.output.find("quat_identity                scene refreshed (pixels unchanged)"), std::string::npos)
      << r.output;
  EXPECT_EQ(image::read_png(png("quat_identity")).image, picture);
  r = golden("update");
  EXPECT_NE(r.output.find("quat_identity                unchanged"), std::string::npos) << r.output;
  r = orientlab("golden update quat_identity --scenes " + q(dir_ / "suite" / "scenes"));
  EXPECT_NE(r.output.find("quat_identity                refreshed (was: 64 px over"), std::string::npos) << r.output;
  EXPECT_EQ(image::read_png(png("quat_identity")).image, original);
  r = golden("check");
  EXPECT_EQ(r.output.find("near the limit"), std::string::npos) << r.output;
}

// A scene whose JSON changes but whose picture does not (here a rotation of 1e-12 rad): `update`
// keeps the golden's pixels and refreshes the scene embedded in it — it said "unchanged" and left
// the old scene there, so `render --from-png GOLDEN` rendered yesterday's scene.
TEST_F(GoldenCli, UpdateRefreshesTheEmbeddedSceneWhenOnlyTheJsonChanged) {
  ASSERT_EQ(golden("update").status, 0);
  const image::Png before = image::read_png(png("quat_identity"));
  ASSERT_TRUE(before.scene_json.has_value());
  const fs::path scene = dir_ / "suite" / "scenes" / "quat_identity.json";
  std::ofstream(scene) << R"({"format": "orientlab-scene", "version": 1, "width": 480, "height": 360,
    "orientation": {"rep": "quat", "value": [1, 5e-13, 0, 0]}})";
  auto r = golden("update");
  EXPECT_NE(r.output.find("quat_identity                scene refreshed (pixels unchanged)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("matrix_yaw90                 unchanged"), std::string::npos) << r.output;
  const image::Png after = image::read_png(png("quat_identity"));
  EXPECT_EQ(after.image, before.image);
  ASSERT_TRUE(after.scene_json.has_value());
  EXPECT_NE(*after.scene_json, *before.scene_json);
  EXPECT_NE(after.scene_json->find("5e-13"), std::string::npos) << *after.scene_json;
  r = golden("update");
  EXPECT_NE(r.output.find("quat_identity                unchanged"), std::string::npos) << r.output;
  EXPECT_EQ(golden("check").status, 0);
}

TEST_F(GoldenCli, ASizeMismatchFailsWithoutComparingPixels) {
  ASSERT_EQ(golden("update").status, 0);
  image::write_png(png("quat_identity"), pixels::Rgba8Image{20, 10, std::vector<std::uint8_t>(800, 255)}, "", image::Overwrite::yes);
  const auto r = golden("check");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("size differs: expected 20x10, got 480x360"), std::string::npos) << r.output;
}

TEST_F(GoldenCli, BadArgumentsAndBadScenes) {
  EXPECT_EQ(orientlab("golden").status, 2);
  EXPECT_EQ(orientlab("golden verify").status, 2);
  auto r = orientlab("golden check --scenes " + q(dir_ / "nowhere"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("cannot list the scene folder"), std::string::npos) << r.output;
  std::ofstream(dir_ / "suite" / "scenes" / "broken.json") << "{\"format\": \"orientlab-scene\", \"version\": 1, \"width\": -3}";
  ASSERT_EQ(golden("update").status, 2);  // a scene that does not parse stops update
  r = golden("check");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("FAIL  broken"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("broken.json: /width: expected an integer in [16, 8192], got -3"), std::string::npos) << r.output;
}

}  // namespace
