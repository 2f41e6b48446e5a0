#include "app/frame_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace app {

double ms_since_process_start() {
  // Field 22 of /proc/self/stat: start time in clock ticks after boot; CLOCK_BOOTTIME is the same
  // clock, so the difference is the process' age including dynamic loading before main().
  std::ifstream in("/proc/self/stat");
  std::string line;
  if (!std::getline(in, line)) return -1.0;
  const auto close = line.rfind(')');  // the command name may contain spaces
  if (close == std::string::npos) return -1.0;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  unsigned long long start_ticks = 0;
  for (int i = 3; i <= 22 && rest >> field; ++i)
    if (i == 22) start_ticks = std::stoull(field);
  timespec now{};
  clock_gettime(CLOCK_BOOTTIME, &now);
  const double ticks = static_cast<double>(sysconf(_SC_CLK_TCK));
  const double now_ms = static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
  return now_ms - static_cast<double>(start_ticks) / ticks * 1e3;
}

FrameStats::FrameStats() : last_(Clock::now()) {}

void FrameStats::frame_presented(bool drew) {
  const Clock::time_point now = Clock::now();
  if (frames_ == 0) {
    first_frame_ms_ = ms_since_process_start();
  } else {
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    times_ms_.push_back(ms);
    if (drew) drawn_times_ms_.push_back(ms);
  }
  last_ = now;
  ++frames_;
  if (drew) ++drawn_frames_;
}

double FrameStats::percentile_of(const std::vector<double>& times_ms, double p) {
  if (times_ms.size() < 2) return 0.0;
  std::vector<double> sorted = times_ms;
  std::sort(sorted.begin(), sorted.end());
  const double rank = std::ceil(p / 100.0 * static_cast<double>(sorted.size()));
  const std::size_t i = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(sorted.size()))) - 1;
  return sorted[i];
}

std::string FrameStats::summary(const std::string& gl_description, int width, int height) const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "frame-stats: %ld frames at %dx%d on %s\n"
                "frame-stats: frame time p50 %.2f ms, p95 %.2f ms, p99 %.2f ms (the %ld frames that drew anything)\n"
                "frame-stats: all frames: p50 %.2f ms, p95 %.2f ms\n"
                "frame-stats: start to first frame %.0f ms\n",
                frames_, width, height, gl_description.c_str(), percentile_ms(50), percentile_ms(95),
                percentile_ms(99), drawn_frames_, percentile_all_ms(50), percentile_all_ms(95), first_frame_ms_);
  std::string out = buf;
  if (!milestones_.empty()) {
    out += "frame-stats: start-up (ms since process start):";
    for (const auto& [name, ms] : milestones_) {
      std::snprintf(buf, sizeof buf, " %s %.0f,", name.c_str(), ms);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, " first frame %.0f\n", first_frame_ms_);
    out += buf;
  }
  return out;
}

}  // namespace app
