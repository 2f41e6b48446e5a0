// The window's frame for the lecture's busiest views, offscreen (OSMesa, llvmpipe: the window's
// renderer without a display, an X server or a swap), split into its two halves so a change to
// either can be measured apart: the 3D view (the view's tiles into one 4× multisampled canvas,
// resolved into a window-sized framebuffer) and the UI drawn over it (caption band, tile labels,
// panel). Each iteration advances the view by a frame of 1/60 s, as the window does while playing.
// Not a test: the frame budget is measured in the window (scripts/window-bench.sh); this is where
// its parts are compared. Real time and the process's CPU time (llvmpipe's threads included: less
// sensitive to other load) are both reported.
//   cmake --build build --target orientlab_lecture_bench && ./build/orientlab_lecture_bench
#include <benchmark/benchmark.h>
#include <glad/gl.h>

#include <memory>
#include <string>
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>  // (Debian's valgrind: requests that do nothing outside callgrind)
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#define CALLGRIND_ZERO_STATS
#define CALLGRIND_DUMP_STATS_AT(name) (void)(name)
#endif

#include "app/lecture/lecture.hpp"
#include "app/offscreen_panel.hpp"
#include "platform/offscreen_render.hpp"
#include "render/gl_types.hpp"
#include "scene/scene.hpp"

namespace {

constexpr int kWidth = 1280, kHeight = 720;

// Destroyed at the end of main, not by a static destructor (Mesa's threads are gone by then).
std::unique_ptr<platform::OffscreenRenderer> g_offscreen;

platform::OffscreenRenderer& offscreen() {
  if (!g_offscreen) g_offscreen = std::make_unique<platform::OffscreenRenderer>(platform::Backend::osmesa);
  return *g_offscreen;
}

// A window-sized colour target, as the window's default framebuffer.
struct WindowTarget {
  render::Renderbuffer colour;
  render::Framebuffer fbo;
  WindowTarget() {
    glBindRenderbuffer(GL_RENDERBUFFER, colour.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kWidth, kHeight);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.id());
  }
};

scene::Scene lecture_step(int slide) {
  scene::Scene s;
  s.width = kWidth;
  s.height = kHeight;
  s.overlays.ui_panel = true;
  s.lecture = scene::LectureStep{slide, std::nullopt, false, std::nullopt};
  return s;
}

enum class Part { whole, view_3d, ui };

void run(benchmark::State& state, Part part) {
  platform::OffscreenRenderer& o = offscreen();
  const int slide = static_cast<int>(state.range(0));
  WindowTarget target;
  app::OffscreenWindowFrame frame(lecture_step(slide), nullptr);
  double resolved = 0.0;
  for (auto _ : state) {
    frame.advance();
    if (part != Part::ui) frame.draw_3d(o.renderer(), target.fbo.id());
    if (part != Part::view_3d) frame.draw_ui(target.fbo.id());
    glFinish();
    resolved += static_cast<double>(o.renderer().resolved_pixels());
  }
  // The share of the window's pixels the multisample resolve went over (renderer.hpp: only what changed).
  if (part != Part::ui) state.counters["resolved"] = resolved / static_cast<double>(state.iterations()) / (kWidth * kHeight);
  state.SetLabel("slide " + std::to_string(slide));
}

void BM_LectureFrame(benchmark::State& state) { run(state, Part::whole); }
void BM_LectureFrame3d(benchmark::State& state) { run(state, Part::view_3d); }
void BM_LectureFrameUi(benchmark::State& state) { run(state, Part::ui); }

// 18: NLERP race (four tiles with key ghosts, trails, the speed plot); 19: SLERP; 13: the
// quaternion operations; 22: the integration race.
#define LECTURE_SLIDES ->Arg(18)->Arg(19)->Arg(13)->Arg(22)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()
BENCHMARK(BM_LectureFrame) LECTURE_SLIDES;
BENCHMARK(BM_LectureFrame3d) LECTURE_SLIDES;
BENCHMARK(BM_LectureFrameUi) LECTURE_SLIDES;

// Work per frame for every lecture step, in instructions (deterministic, unlike time on a shared
// machine): under `valgrind --tool=callgrind --instr-atstart=no` only each step's measured frames —
// after two that warm its caches — are instrumented, one dump named by the step
// (scripts/lecture-instructions.sh divides by the frames).
// Outside valgrind the requests do nothing and this is one more timing.
void BM_StepFrames(benchmark::State& state) {
  platform::OffscreenRenderer& o = offscreen();
  const int slide = static_cast<int>(state.range(0));
  WindowTarget target;
  app::OffscreenWindowFrame frame(lecture_step(slide), nullptr);
  const auto one_frame = [&] {
    frame.advance();
    frame.draw_3d(o.renderer(), target.fbo.id());
    frame.draw_ui(target.fbo.id());
    glFinish();  // (llvmpipe's raster threads done: their work is the frame's)
  };
  one_frame();
  one_frame();
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_ZERO_STATS;
  for (auto _ : state) one_frame();
  const std::string name = "slide " + std::to_string(slide) + " frames " + std::to_string(state.iterations()) + " " +
                           app::lecture::slides()[static_cast<std::size_t>(slide - 1)].title;
  CALLGRIND_DUMP_STATS_AT(name.c_str());
  CALLGRIND_STOP_INSTRUMENTATION;
  state.SetLabel(name);
}
BENCHMARK(BM_StepFrames)
    ->Apply([](benchmark::internal::Benchmark* b) {
      for (int i = 1; i <= static_cast<int>(app::lecture::slides().size()); ++i) b->Arg(i);
    })
    ->Iterations(6)
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  g_offscreen.reset();
  return 0;
}
