// Render frame time (Google Benchmark; not a test). A typical lecture frame at 512×512 with 4×
// MSAA, rendered offscreen and read back as RGBA8 (PNG writing is measured elsewhere).
// Run: build/orientlab_render_bench [--benchmark_repetitions=9] — report the median.
#include <benchmark/benchmark.h>
#include <glad/gl.h>

#include <cmath>
#include <memory>
#include <string>

#include "platform/offscreen_render.hpp"
#include "render/overlays.hpp"

namespace {

// Destroyed at the end of main, not by a static destructor (Mesa's threads are gone by then).
std::unique_ptr<platform::OffscreenRenderer> g_renderers[2];

platform::OffscreenRenderer& offscreen(platform::Backend backend) {
  auto& r = g_renderers[backend == platform::Backend::osmesa ? 0 : 1];
  if (!r) r = std::make_unique<platform::OffscreenRenderer>(backend);
  return *r;
}

render::FrameDesc typical_frame(int detail) {
  render::FrameDesc f;
  f.width = f.height = 512;
  f.body = render::overlay::axis_rotation(2, 0.6) * render::overlay::axis_rotation(1, -0.3) *
           render::overlay::axis_rotation(0, 0.4);
  if (detail >= 1) f.gimbal = render::GimbalRings{{2, 1, 0}, true, {0.6, -0.3, 0.4}, false};
  if (detail >= 2) {
    render::Trail trail;
    for (int k = 0; k <= 200; ++k) {
      const double t = 0.03 * k;
      trail.points.push_back({std::cos(t) * std::cos(0.3 * t), std::sin(t) * std::cos(0.3 * t), std::sin(0.3 * t)});
    }
    f.trails.push_back(trail);
    for (int k = 0; k < 3; ++k) f.ghosts.push_back({render::overlay::axis_rotation(2, 0.5 * k), {0.3f, 0.5f, 0.9f}, 0.3f});
  }
  return f;
}

// Every benchmarked frame differs from the one before: the body turns by a small angle back and
// forth, as while it is dragged. An identical frame would let the renderer's "draw only what
// changed" path skip the drawing and measure nothing.
class MovingBody {
 public:
  explicit MovingBody(const render::FrameDesc& f) : base_(f.body) {}
  void next(render::FrameDesc& f) { f.body = render::overlay::axis_rotation(2, (odd_ = !odd_) ? 0.01 : -0.01) * base_; }

 private:
  glm::dmat3 base_;
  bool odd_ = false;
};

// detail 0: airplane + grid + axes; 1: + gimbal rings; 2: + trail + 3 ghosts.
void BM_RenderFrame(benchmark::State& state) {
  const auto backend = state.range(0) == 0 ? platform::Backend::osmesa : platform::Backend::egl;
  platform::OffscreenRenderer& o = offscreen(backend);
  render::FrameDesc f = typical_frame(static_cast<int>(state.range(1)));
  MovingBody moving(f);
  pixels::Rgba8Image image;  // reused, as a frame sequence or the golden check reuses it
  for (auto _ : state) {
    moving.next(f);
    o.render(f, image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.SetLabel(std::string(platform::backend_name(backend)) + ", detail " + std::to_string(state.range(1)));
}
BENCHMARK(BM_RenderFrame)
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The window's size (1280×720, 4× MSAA, rings on; no readback: a window presents instead).
void BM_WindowSizedFrame(benchmark::State& state) {
  platform::OffscreenRenderer& o = offscreen(platform::Backend::osmesa);
  render::FrameDesc f = typical_frame(1);
  f.width = 1280;
  f.height = 720;
  f.msaa_samples = static_cast<int>(state.range(0));
  MovingBody moving(f);
  for (auto _ : state) {
    moving.next(f);
    o.renderer().render(f);
    glFinish();
  }
  state.SetLabel("osmesa, 1280x720, msaa " + std::to_string(state.range(0)));
}
// Cost of the line overlays alone (grid + labels, widened in the vertex shader).
void BM_NoLines(benchmark::State& state) {
  platform::OffscreenRenderer& o = offscreen(platform::Backend::osmesa);
  render::FrameDesc f = typical_frame(0);
  f.grid = state.range(0) != 0;
  f.world_axes = f.body_axes = false;
  MovingBody moving(f);
  pixels::Rgba8Image image;
  for (auto _ : state) {
    moving.next(f);
    o.render(f, image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.SetLabel(f.grid ? "airplane + grid" : "airplane only");
}

// The readback alone (glReadPixels of the resolved frame + the row flip), into a reused buffer.
void BM_Readback(benchmark::State& state) {
  platform::OffscreenRenderer& o = offscreen(platform::Backend::osmesa);
  pixels::Rgba8Image image = o.render(typical_frame(0));
  for (auto _ : state) {
    o.renderer().read_rgba(image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_NoLines)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Readback)->Unit(benchmark::kMillisecond)->UseRealTime();

// What each part of the window's 3D view costs (810×720-ish, 4× MSAA; CPU time of the whole process,
// llvmpipe's threads included, so it is less sensitive to other load than the wall time): part 0 is
// the full frame with rings; each next part drops one more thing — rings, grid, world axes, body
// axes, the body (5 = clear + resolve only). Differences between consecutive rows are the costs.
void BM_Parts(benchmark::State& state) {
  platform::OffscreenRenderer& o = offscreen(platform::Backend::osmesa);
  render::FrameDesc f = typical_frame(1);
  f.width = 880;
  f.height = 720;
  f.msaa_samples = 4;
  const int part = static_cast<int>(state.range(0));
  if (part >= 1) f.gimbal.reset();
  if (part >= 2) f.grid = false;
  if (part >= 3) f.world_axes = false;
  if (part >= 4) f.body_axes = false;
  if (part >= 5) f.body = glm::dmat3(0.0);
  MovingBody moving(f);  // part 5 has no body: its frames stay identical (clear + resolve)
  for (auto _ : state) {
    if (part < 5) moving.next(f);
    o.renderer().render(f);
    glFinish();
  }
}
BENCHMARK(BM_Parts)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_WindowSizedFrame)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (auto& r : g_renderers) r.reset();
  return 0;
}
