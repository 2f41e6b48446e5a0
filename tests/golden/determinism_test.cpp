// Offscreen rendering is deterministic: the same scene twice in one process, and in two processes, gives
// bit-identical pixels — the premise of exact golden images.
#include "cli/scene_render.hpp"
#include "golden_test_util.hpp"
#include "image/image.hpp"
#include "scene/json.hpp"

namespace {

using namespace golden_test;

TEST(Determinism, SameSceneTwiceInOneProcessIsBitIdentical) {
  const scene::Scene s = scene::load_scene_file(kScenes / "interp_slerp_050.json");
  cli::SceneRenderer renderer(platform::Backend::osmesa);
  const pixels::Rgba8Image first = renderer.render(s);
  const pixels::Rgba8Image other = renderer.render(scene::load_scene_file(kScenes / "euler_ZYX_30_20_10.json"));
  const pixels::Rgba8Image second = renderer.render(s);
  EXPECT_EQ(first, second);
  EXPECT_NE(first, other);
}

class DeterminismCli : public TempDirTest {};

TEST_F(DeterminismCli, TwoProcessesRenderTheSamePixels) {
  const fs::path scene = kScenes / "gimbal_ZYX_lock.json";
  ASSERT_EQ(orientlab("render --scene " + q(scene) + " --out " + q(dir_ / "a.png")).status, 0);
  ASSERT_EQ(orientlab("render --scene " + q(scene) + " --out " + q(dir_ / "b.png")).status, 0);
  const auto a = image::read_png(dir_ / "a.png");
  const auto b = image::read_png(dir_ / "b.png");
  EXPECT_EQ(a.image, b.image);
  EXPECT_EQ(a.scene_json, b.scene_json);
}

}  // namespace
