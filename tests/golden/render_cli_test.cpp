// `orientlab render` driven as a user would: PNG with the scene inside, --from-png reproducing the pixels,
// --frames, never overwriting without --force, and clear errors for bad input.
#include <cstdlib>
#include <fstream>

#include "golden_test_util.hpp"
#include "image/image.hpp"
#include "scene/json.hpp"

namespace {

using namespace golden_test;

class RenderCli : public TempDirTest {
 protected:
  fs::path write_scene(const std::string& name, const std::string& body) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << R"({"format": "orientlab-scene", "version": 1, "width": 96, "height": 64)" << body << "}";
    return p;
  }
  std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
};

TEST_F(RenderCli, PngCarriesTheSceneAndFromPngReproducesThePixels) {
  const fs::path scene = kScenes / "interp_matrix_lerp_050.json";
  const auto first = orientlab("render --scene " + q(scene) + " --out " + q(dir_ / "shot.png"));
  ASSERT_EQ(first.status, 0) << first.output;
  const auto shot = image::read_png(dir_ / "shot.png");
  ASSERT_TRUE(shot.scene_json.has_value());
  EXPECT_EQ(scene::parse_scene(*shot.scene_json, "embedded"), scene::load_scene_file(scene));

  const auto again = orientlab("render --from-png " + q(dir_ / "shot.png") + " --out " + q(dir_ / "again.png"));
  ASSERT_EQ(again.status, 0) << again.output;
  const auto second = image::read_png(dir_ / "again.png");
  EXPECT_EQ(second.image, shot.image);
  EXPECT_EQ(second.scene_json, shot.scene_json);
}

TEST_F(RenderCli, FromPngOfAGoldenWithAnObjMesh) {
  // Goldens store their OBJ path relative to their folder; --from-png resolves it there.
  const auto r = orientlab("render --from-png " + q(kGoldenDir / "mesh_user_obj.png") + " --out " + q(dir_ / "obj.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(image::read_png(dir_ / "obj.png").image, image::read_png(kGoldenDir / "mesh_user_obj.png").image);
}

TEST_F(RenderCli, SizeOptionsOverrideTheScene) {
  const auto scene = write_scene("s.json", "");
  ASSERT_EQ(orientlab("render --scene " + q(scene) + " --out " + q(dir_ / "s.png") + " --width 50 --height 40").status, 0);
  const auto png = image::read_png(dir_ / "s.png");
  EXPECT_EQ(png.image.width, 50);
  EXPECT_EQ(png.image.height, 40);
  EXPECT_EQ(scene::parse_scene(*png.scene_json, "e").width, 50);  // the embedded scene says what was rendered
}

TEST_F(RenderCli, NeverOverwritesWithoutForce) {
  const auto scene = write_scene("s.json", "");
  std::ofstream(dir_ / "taken.png") << "precious";
  const auto r = orientlab("render --scene " + q(scene) + " --out " + q(dir_ / "taken.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("taken.png: already exists (use --force to overwrite)"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(dir_ / "taken.png"), "precious");
  const auto forced = orientlab("render --scene " + q(scene) + " --out " + q(dir_ / "taken.png") + " --force");
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_EQ(image::read_png(dir_ / "taken.png").image.width, 96);
}

TEST_F(RenderCli, FramesRenderTheMotionAsNumberedPngs) {
  const auto scene = write_scene("m.json", R"(, "interpolation": {"from": {"rep": "quat", "value": [1, 0, 0, 0]},
      "to": {"rep": "axis-angle", "value": [0, 0, 1, 120]}, "method": "nlerp"})");
  const auto r = orientlab("render --scene " + q(scene) + " --out " + q(dir_ / "f.png") + " --frames 3");
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<image::Png> frames;
  for (const char* n : {"f_000.png", "f_001.png", "f_002.png"}) frames.push_back(image::read_png(dir_ / n));
  EXPECT_FALSE(fs::exists(dir_ / "f.png"));
  EXPECT_FALSE(fs::exists(dir_ / "f_003.png"));
  EXPECT_NE(frames[0].image, frames[1].image);
  EXPECT_NE(frames[1].image, frames[2].image);
  EXPECT_EQ(std::get<scene::Interpolation>(scene::parse_scene(*frames[1].scene_json, "e").body).t, 0.5);

  // One existing frame blocks the whole sequence, before anything is written.
  fs::remove(dir_ / "f_000.png");
  const auto blocked = orientlab("render --scene " + q(scene) + " --out " + q(dir_ / "f.png") + " --frames 3");
  EXPECT_EQ(blocked.status, 2);
  EXPECT_NE(blocked.output.find("f_001.png: already exists"), std::string::npos) << blocked.output;
  EXPECT_FALSE(fs::exists(dir_ / "f_000.png"));

  const auto still = orientlab("render --scene " + q(write_scene("still.json", "")) + " --out " + q(dir_ / "x.png") + " --frames 4");
  EXPECT_EQ(still.status, 2);
  EXPECT_NE(still.output.find("--frames needs a scene with an \"interpolation\", an \"integration\" or a \"lecture\" step"), std::string::npos)
      << still.output;
}

TEST_F(RenderCli, BadInputIsAClearErrorAndWritesNothing) {
  const auto bad = write_scene("bad.json", R"(, "orientation": {"rep": "euler-ZYX", "value": [30, 90, 10, 4]})");
  auto r = orientlab("render --scene " + q(bad) + " --out " + q(dir_ / "o.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("bad.json: /orientation/value: expected 3 numbers for euler-ZYX, got 4"), std::string::npos) << r.output;

  std::ofstream(dir_ / "plain.png") << "not a png";
  r = orientlab("render --from-png " + q(dir_ / "plain.png") + " --out " + q(dir_ / "o.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find((dir_ / "plain.png").string() + ": "), std::string::npos) << r.output;

  image::write_png(dir_ / "foreign.png", pixels::Rgba8Image{2, 2, std::vector<std::uint8_t>(16, 9)}, "", image::Overwrite::no);
  r = orientlab("render --from-png " + q(dir_ / "foreign.png") + " --out " + q(dir_ / "o.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("foreign.png: has no embedded scene"), std::string::npos) << r.output;

  r = orientlab("render --from-png " + q(dir_ / "absent.png") + " --out " + q(dir_ / "o.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("absent.png"), std::string::npos) << r.output;

  const auto obj = write_scene("obj.json", R"(, "mesh": "broken.obj")");
  std::ofstream(dir_ / "broken.obj") << "v 1 2\nf 1 2 3\n";
  r = orientlab("render --scene " + q(obj) + " --out " + q(dir_ / "o.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("broken.obj"), std::string::npos) << r.output;

  r = orientlab("render --out " + q(dir_ / "o.png"));
  EXPECT_EQ(r.status, 2);
  r = orientlab("render --scene " + q(bad) + " --from-png x.png --out " + q(dir_ / "o.png"));
  EXPECT_EQ(r.status, 2);
  r = orientlab("render --scene " + q(write_scene("ok.json", "")) + " --out " + q(dir_ / "o.png") + " --backend vulkan");
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "o.png"));
}

TEST_F(RenderCli, MissingImagePluginIsAClearError) {
  // A copy of the binary and its GL module in a folder without orientlab-image.so beside them.
  fs::copy_file(kExe, dir_ / "orientlab");
  fs::permissions(dir_ / "orientlab", fs::perms::owner_all);
  fs::copy_file(fs::path(kExe).parent_path() / "orientlab-gl.so", dir_ / "orientlab-gl.so");
  const std::string cmd = "env -u ORIENTLAB_IMAGE_PLUGIN " + q(dir_ / "orientlab") + " render --scene " +
                          q(write_scene("s.json", "")) + " --out " + q(dir_ / "o.png") + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  const int rc = ::pclose(p);
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(out.find("cannot load the image plugin orientlab-image.so"), std::string::npos) << out;
  EXPECT_NE(out.find("ORIENTLAB_IMAGE_PLUGIN"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir_ / "o.png"));
}

TEST_F(RenderCli, MissingOsmesaIsAClearErrorThatPointsToEgl) {
  // As on a system without libosmesa6 (or a Mesa ≥ 25.1, which dropped it): the library is not found.
  const std::string cmd = "ORIENTLAB_OSMESA_LIBRARY=" + q(dir_ / "no" / "libOSMesa.so.8") + " " + q(kExe) +
                          " render --backend osmesa --scene " + q(write_scene("s.json", "")) + " --out " +
                          q(dir_ / "o.png") + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  const int rc = ::pclose(p);
  EXPECT_NE(WEXITSTATUS(rc), 0);
  EXPECT_NE(out.find("OSMesa: cannot use " + (dir_ / "no" / "libOSMesa.so.8").string()), std::string::npos) << out;
  EXPECT_NE(out.find("install libosmesa6 or use --backend egl"), std::string::npos) << out;
  EXPECT_EQ(out.find('\n'), out.size() - 1) << "one line: " << out;
  EXPECT_FALSE(fs::exists(dir_ / "o.png"));
  // The way out it names works.
  EXPECT_EQ(std::system(("ORIENTLAB_OSMESA_LIBRARY=/no/such.so " + q(kExe) + " render --backend egl --scene " +
                         q(dir_ / "s.json") + " --out " + q(dir_ / "o.png") + " >/dev/null 2>&1").c_str()),
            0);
  EXPECT_TRUE(fs::exists(dir_ / "o.png"));
}

TEST_F(RenderCli, LectureStepRendersWithTheSceneInsideAndRejectsABadSlide) {
  // The window's frame at slide 13 (quaternion algebra: four tiles, caption band, panel), small.
  const auto scene = write_scene("step.json", R"(, "overlays": {"ui_panel": true}, "lecture": {"slide": 13, "time": 0.5})");
  const auto r = orientlab("render --scene " + q(scene) + " --width 640 --height 360 --out " + q(dir_ / "step.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto shot = image::read_png(dir_ / "step.png");
  EXPECT_EQ(shot.image.width, 640);
  ASSERT_TRUE(shot.scene_json.has_value());
  EXPECT_EQ(scene::parse_scene(*shot.scene_json, "embedded").lecture, (scene::LectureStep{13, 0.5, false, std::nullopt}));
  const auto again = orientlab("render --from-png " + q(dir_ / "step.png") + " --out " + q(dir_ / "again.png"));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(image::read_png(dir_ / "again.png").image, shot.image) << "a lecture step is reproducible";
  // Another moment of the same step's animation is another picture.
  const auto later = write_scene("later.json", R"(, "overlays": {"ui_panel": true}, "lecture": {"slide": 13, "time": 1.5})");
  ASSERT_EQ(orientlab("render --scene " + q(later) + " --width 640 --height 360 --out " + q(dir_ / "later.png")).status, 0);
  EXPECT_NE(image::read_png(dir_ / "later.png").image, shot.image);

  const auto bad = write_scene("bad.json", R"(, "lecture": {"slide": 99})");
  const auto e = orientlab("render --scene " + q(bad) + " --out " + q(dir_ / "bad.png"));
  EXPECT_EQ(e.status, 2);
  EXPECT_NE(e.output.find("/lecture/slide: the lecture has "), std::string::npos) << e.output;
  EXPECT_NE(e.output.find(" slides, got 99"), std::string::npos) << e.output;
  EXPECT_FALSE(fs::exists(dir_ / "bad.png"));
}

}  // namespace
