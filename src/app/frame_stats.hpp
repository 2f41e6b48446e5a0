#pragma once
// --frame-stats: frame-time percentiles and the start-up time, measured in the real
// loop. A benchmark figure printed at exit, never a timed assertion in a test.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace app {

// Milliseconds since this process started (/proc/self/stat), or -1 if unknown.
double ms_since_process_start();

class FrameStats {
 public:
  using Clock = std::chrono::steady_clock;
  FrameStats();
  // Call once per presented frame (after the buffer swap); `drew`: whether it drew anything (a
  // window drawn in parts, window_damage.hpp, may have nothing to draw in a frame).
  void frame_presented(bool drew = true);
  long drawn_frames() const { return drawn_frames_; }
  long frames() const { return frames_; }
  // "p" in [0, 100] of the frame times in ms (nearest-rank) of the frames that drew anything, or
  // of all frames; 0 with fewer than 2 frames.
  double percentile_ms(double p) const { return percentile_of(drawn_times_ms_, p); }
  double percentile_all_ms(double p) const { return percentile_of(times_ms_, p); }
  // From process start (the kernel's start time, 10 ms resolution) to the first presented frame.
  double start_to_first_frame_ms() const { return first_frame_ms_; }
  // Start-up milestones ("window", "renderer", ...), in ms since process start, for the summary.
  void milestone(const char* name) { milestones_.emplace_back(name, ms_since_process_start()); }
  // The summary printed at exit.
  std::string summary(const std::string& gl_description, int width, int height) const;

 private:
  Clock::time_point last_;
  static double percentile_of(const std::vector<double>& times_ms, double p);

  std::vector<double> times_ms_, drawn_times_ms_;
  long frames_ = 0, drawn_frames_ = 0;
  double first_frame_ms_ = -1.0;
  std::vector<std::pair<std::string, double>> milestones_;
};

}  // namespace app
