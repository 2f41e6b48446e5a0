// animate.cpp without a display: the panel's cond E plot is a record of time, not of frames — it
// spans the same seconds at any frame rate, and a resting window (a frame every 0.5 s) holds the value.
#include <gtest/gtest.h>

#include "app/app.hpp"
#include "app/app_state.hpp"

namespace app {
namespace {

// Runs update_animation at `hz` for `seconds` of the app's time, from its time now.
void run(AppState& st, double hz, double seconds) {
  const long frames = static_cast<long>(seconds * hz + 0.5);
  for (long k = 0; k < frames; ++k) {
    st.dt = 1.0 / hz;
    st.time += st.dt;
    update_animation(st);
  }
}

TEST(Animate, TheCondPlotSpansTimeNotFrames) {
  AppState at60, at144;
  run(at60, 60.0, 2.0);
  run(at144, 144.0, 2.0);
  // 2 s at 1/30 s a sample: ~60 either way (per frame it was 120 and 288).
  EXPECT_NEAR(static_cast<double>(at60.condition_history.size()), 2.0 / kConditionSampleS, 2.0);
  EXPECT_NEAR(static_cast<double>(at144.condition_history.size()), 2.0 / kConditionSampleS, 2.0);
  // Resting: one frame 0.5 s later adds the 0.5 s it held the value for.
  const std::size_t before = at60.condition_history.size();
  at60.time += 0.5;
  update_animation(at60);
  EXPECT_NEAR(static_cast<double>(at60.condition_history.size() - before), 0.5 / kConditionSampleS, 1.0);
  // A long rest: the plot is full, its last 8 s, not more.
  at60.time += 100.0;
  update_animation(at60);
  EXPECT_EQ(at60.condition_history.size(), kConditionSamples);
}

}  // namespace
}  // namespace app
