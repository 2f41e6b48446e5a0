// Figures for slide decks: `orientlab render --animation F.gif` (one animated GIF through OpenImageIO) and
// `orientlab render --lecture-figures DIR`, driven as a user would; the GIF read back through OpenImageIO.
#include <algorithm>
#include <fstream>
#include <sstream>

#include "cli/figures.hpp"
#include "golden_test_util.hpp"
#include "image/image.hpp"
#include "scene/json.hpp"
#include "scene/resolve.hpp"

namespace {

using namespace golden_test;

class Animation : public TempDirTest {
 protected:
  std::string slerp() const { return q(kScenes / "interp_slerp_050.json") + " --width 96 --height 64"; }
};

double rms(const pixels::Rgba8Image& a, const pixels::Rgba8Image& b) { return image::compare(a, b, 0.1f, 0.01f).rms_error; }

TEST_F(Animation, GifHasTheFramesSizeAndRateAskedForAndLoops) {
  const auto r = orientlab("render --scene " + slerp() + " --frames 5 --animation " + q(dir_ / "a.gif") + " --fps 20");
  ASSERT_EQ(r.status, 0) << r.output;
  const image::Animation gif = image::read_gif(dir_ / "a.gif");
  ASSERT_EQ(gif.frames.size(), 5u);
  EXPECT_EQ(gif.frames[0].width, 96);
  EXPECT_EQ(gif.frames[0].height, 64);
  EXPECT_DOUBLE_EQ(gif.fps, 20.0);  // a delay of 5/100 s
  EXPECT_EQ(gif.loops, 0);  // forever
  EXPECT_NE(gif.frames[0], gif.frames[4]);  // it moves
}

TEST_F(Animation, TenFramesASecondByDefault) {
  ASSERT_EQ(orientlab("render --scene " + slerp() + " --frames 2 --animation " + q(dir_ / "a.gif")).status, 0);
  const image::Animation gif = image::read_gif(dir_ / "a.gif");
  EXPECT_DOUBLE_EQ(gif.fps, 10.0);
}

TEST_F(Animation, FrameKIsTheRenderOfThatMoment) {
  // The same N frames as PNGs (exact pixels) and as a GIF (a palette per frame, dithered): each GIF frame is
  // close to its own moment's PNG and farther from every other moment's.
  const int n = 5;
  const std::string common = "render --scene " + slerp() + " --frames " + std::to_string(n);
  ASSERT_EQ(orientlab(common + " --out " + q(dir_ / "f.png") + " --animation " + q(dir_ / "f.gif")).status, 0);
  const image::Animation gif = image::read_gif(dir_ / "f.gif");
  ASSERT_EQ(int(gif.frames.size()), n);
  for (int k = 0; k < n; ++k) {
    const double own = rms(gif.frames[size_t(k)], image::read_png(dir_ / ("f_00" + std::to_string(k) + ".png")).image);
    EXPECT_LT(own, 0.03) << "frame " << k;
    for (int j = 0; j < n; ++j) {
      if (j == k) continue;
      EXPECT_LT(own, rms(gif.frames[size_t(k)], image::read_png(dir_ / ("f_00" + std::to_string(j) + ".png")).image))
          << "GIF frame " << k << " is no closer to its moment than to moment " << j;
    }
  }
}

TEST_F(Animation, TheFirstFramesSceneIsWrittenBesideTheGif) {
  ASSERT_EQ(orientlab("render --scene " + slerp() + " --frames 3 --animation " + q(dir_ / "a.gif")).status, 0);
  std::ifstream in(dir_ / "a.scene.json");
  std::stringstream text;
  text << in.rdbuf();
  scene::Scene expected = scene::load_scene_file(kScenes / "interp_slerp_050.json");
  expected.width = 96;
  expected.height = 64;
  EXPECT_EQ(scene::parse_scene(text.str(), "a.scene.json"), scene::frame_of(expected, 0, 3));
}

TEST_F(Animation, ALectureStepIsAnimatedInRealTime) {
  // Slide 18 (the interpolation race): frame i is the step i/fps seconds after it opens.
  std::ofstream(dir_ / "l.json") << R"({"format": "orientlab-scene", "version": 1, "width": 320, "height": 180,
                                        "lecture": {"slide": 18}})";
  ASSERT_EQ(orientlab("render --scene " + q(dir_ / "l.json") + " --frames 3 --fps 5 --animation " +
                      q(dir_ / "l.gif")).status, 0);
  std::ofstream(dir_ / "at.json") << R"({"format": "orientlab-scene", "version": 1, "width": 320, "height": 180,
                                         "lecture": {"slide": 18, "time": 0.4}})";
  ASSERT_EQ(orientlab("render --scene " + q(dir_ / "at.json") + " --out " + q(dir_ / "at.png")).status, 0);
  const image::Animation gif = image::read_gif(dir_ / "l.gif");
  ASSERT_EQ(gif.frames.size(), 3u);
  const pixels::Rgba8Image at = image::read_png(dir_ / "at.png").image;
  EXPECT_LT(rms(gif.frames[2], at), 0.03);
  EXPECT_LT(rms(gif.frames[2], at), rms(gif.frames[0], at));
}

TEST_F(Animation, BadRequestsWriteNothing) {
  const auto still = orientlab("render --scene " + q(kScenes / "lecture_z90_quat.json") +
                               " --frames 3 --animation " + q(dir_ / "s.gif"));
  EXPECT_EQ(still.status, 2) << still.output;
  EXPECT_NE(still.output.find("--animation needs a scene"), std::string::npos) << still.output;
  const auto no_frames = orientlab("render --scene " + slerp() + " --animation " + q(dir_ / "s.gif"));
  EXPECT_EQ(no_frames.status, 2) << no_frames.output;
  const auto huge = orientlab("render --scene " + q(kScenes / "interp_slerp_050.json") +
                              " --width 4096 --height 4096 --frames 20 --animation " + q(dir_ / "s.gif"));
  EXPECT_EQ(huge.status, 2) << huge.output;
  EXPECT_NE(huge.output.find("exceed the 1 GiB"), std::string::npos) << huge.output;
  std::ofstream(dir_ / "taken.gif") << "precious";
  const auto taken = orientlab("render --scene " + slerp() + " --frames 2 --animation " + q(dir_ / "taken.gif"));
  EXPECT_EQ(taken.status, 2) << taken.output;
  std::ifstream in(dir_ / "taken.gif");
  std::string kept;
  in >> kept;
  EXPECT_EQ(kept, "precious");
  EXPECT_FALSE(fs::exists(dir_ / "s.gif"));
  EXPECT_FALSE(fs::exists(dir_ / "taken.scene.json"));
}

TEST(Slug, LettersAndDigitsJoinedByDashes) {
  EXPECT_EQ(cli::slug("Quaternion Interpolations: LERP"), "quaternion-interpolations-lerp");
  EXPECT_EQ(cli::slug("Example: 90° about z"), "example-90-about-z");
  EXPECT_EQ(cli::slug("Axis-angle: the rotation taking v to w"), "axis-angle-the-rotation-taking-v-to-w");
}

TEST_F(Animation, LectureFiguresWritesEveryStepWithAProgressLine) {
  const auto r = orientlab("render --lecture-figures " + q(dir_ / "figs") +
                           " --width 320 --height 180 --animated --frames 2");
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<std::string> pngs, gifs;
  for (const auto& e : fs::directory_iterator(dir_ / "figs")) {
    if (e.path().extension() == ".png") pngs.push_back(e.path().filename().string());
    if (e.path().extension() == ".gif") gifs.push_back(e.path().filename().string());
  }
  std::sort(pngs.begin(), pngs.end());
  ASSERT_EQ(pngs.size(), 24u);
  EXPECT_EQ(pngs.front(), "01-objectives.png");
  EXPECT_EQ(pngs[17], "18-quaternion-interpolations-lerp.png");
  // One progress line per step (counted by their "[k/24] " start: a sanitizer build may add its own report).
  std::istringstream lines(r.output);
  int progress = 0;
  for (std::string line; std::getline(lines, line);)
    progress += line.rfind('[', 0) == 0 && line.find("/24] ") != std::string::npos;
  EXPECT_EQ(progress, 24) << r.output;
  EXPECT_NE(r.output.find("[24/24]"), std::string::npos) << r.output;
  // The interpolation and integration steps move; the still ones get no GIF.
  EXPECT_NE(std::find(gifs.begin(), gifs.end(), "18-quaternion-interpolations-lerp.gif"), gifs.end());
  EXPECT_EQ(std::find(gifs.begin(), gifs.end(), "01-objectives.gif"), gifs.end());
  const auto png = image::read_png(dir_ / "figs" / "18-quaternion-interpolations-lerp.png");
  EXPECT_EQ(png.image.width, 320);
  ASSERT_TRUE(png.scene_json.has_value());
  EXPECT_EQ(scene::parse_scene(*png.scene_json, "e").lecture->slide, 18);
  // A second run refuses before drawing anything.
  const auto again = orientlab("render --lecture-figures " + q(dir_ / "figs") + " --width 320 --height 180");
  EXPECT_EQ(again.status, 2) << again.output;
}

}  // namespace
