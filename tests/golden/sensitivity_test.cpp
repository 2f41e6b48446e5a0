// The golden comparison is sensitive: turning the body by 0.5° — about any axis, in several scenes — fails it,
// while the unchanged scene passes. (Thresholds: src/cli/golden_compare.hpp.)
#include <iostream>

#include "cli/golden_compare.hpp"
#include "cli/scene_render.hpp"
#include "golden_test_util.hpp"
#include "orient/orient.hpp"
#include "scene/json.hpp"
#include "scene/orientation.hpp"

namespace {

using namespace golden_test;

constexpr double kHalfDegree = 0.5 * 3.14159265358979323846 / 180.0;

// The scene's orientation turned by `angle` about the world `axis`, written as a row-major matrix.
scene::Scene turned(scene::Scene s, const orient::Vec3<double>& axis, double angle) {
  const auto& o = std::get<scene::Orientation>(s.body);
  const auto m = orient::matrix_from_axis_angle(orient::AxisAngle<double>{axis, angle}) * scene::to_matrix(o);
  scene::Orientation out{"matrix", {}, true};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.value.push_back(m[c][r]);
  s.body = out;
  return s;
}

class Sensitivity : public ::testing::TestWithParam<const char*> {};

TEST_P(Sensitivity, HalfADegreeFailsTheComparison) {
  const std::string name = GetParam();
  const scene::Scene s = scene::load_scene_file(kScenes / (name + ".json"));
  const pixels::Rgba8Image golden = image::read_png(kGoldenDir / (name + ".png")).image;
  cli::SceneRenderer renderer(platform::Backend::osmesa);

  const auto same = cli::judge(golden, renderer.render(s));
  EXPECT_TRUE(same.pass) << name << ": " << same.summary;
  for (const auto& axis : {orient::Vec3<double>(1, 0, 0), orient::Vec3<double>(0, 1, 0), orient::Vec3<double>(0, 0, 1)}) {
    const auto v = cli::judge(golden, renderer.render(turned(s, axis, kHalfDegree)));
    EXPECT_FALSE(v.pass) << name << " turned 0.5° about (" << axis.x << ", " << axis.y << ", " << axis.z
                         << ") still passes: " << v.summary;
    EXPECT_GT(v.figures.n_fail, 2 * v.allowed_fail_pixels) << v.summary;  // not a borderline call
    std::cout << "  " << name << ", 0.5° about (" << axis.x << ", " << axis.y << ", " << axis.z << "): " << v.summary
              << "\n";
  }
}

INSTANTIATE_TEST_SUITE_P(GoldenScenes, Sensitivity,
                         ::testing::Values("euler_ZYX_30_20_10", "lecture_z90_quat", "rotvec_small"));

}  // namespace
