// Benchmark (not a test): PNG write / read through the OIIO plugin and the golden comparison, at golden-image
// and lecture-figure sizes. Run: build/image_bench  (docs/performance.md has the figures).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>

#include "image/image.hpp"

namespace {

// A render-like frame: smooth background, a few hard-edged shapes (what PNG's filters see in a real frame).
pixels::Rgba8Image frame(int w, int h) {
  pixels::Rgba8Image img{w, h, std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h) * 4)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &img.rgba[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
      const bool body = (x - w / 2) * (x - w / 2) + 4 * (y - h / 2) * (y - h / 2) < w * w / 10;
      p[0] = body ? 200 : std::uint8_t(240 - y / 16);
      p[1] = body ? std::uint8_t(60 + x % 7) : 242;
      p[2] = body ? 60 : 238;
      p[3] = 255;
    }
  return img;
}

const std::filesystem::path kDir = std::filesystem::temp_directory_path();

void BM_WritePng(benchmark::State& state) {
  const auto img = frame(int(state.range(0)), int(state.range(1)));
  const auto path = kDir / ("orientlab-bench-" + std::to_string(::getpid()) + ".png");
  for (auto _ : state) image::write_png(path, img, "{\"format\": \"orientlab-scene\"}", image::Overwrite::yes);
  std::filesystem::remove(path);
}
BENCHMARK(BM_WritePng)->Args({480, 360})->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond);

void BM_ReadPng(benchmark::State& state) {
  const auto img = frame(int(state.range(0)), int(state.range(1)));
  const auto path = kDir / ("orientlab-bench-read-" + std::to_string(::getpid()) + ".png");
  image::write_png(path, img, "{}", image::Overwrite::yes);
  for (auto _ : state) benchmark::DoNotOptimize(image::read_png(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadPng)->Args({480, 360})->Args({1280, 720})->Unit(benchmark::kMillisecond);

void BM_Compare(benchmark::State& state) {
  const auto a = frame(int(state.range(0)), int(state.range(1)));
  auto b = a;
  b.rgba[100] ^= 0xff;
  for (auto _ : state) benchmark::DoNotOptimize(image::compare(a, b, 0.1f, 0.01f));
}
BENCHMARK(BM_Compare)->Args({480, 360})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
