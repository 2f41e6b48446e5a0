#pragma once
// A plot of several series against one x axis, drawn with ImGui's draw list (ImGui 1.86's
// PlotLines draws one series only): shared y range, a legend, an optional cursor (the current t).
#include <string>
#include <vector>

#include <imgui.h>

namespace app::lecture {

struct PlotSeries {
  std::vector<float> values;  // evenly spaced over the x range
  ImU32 color;
  std::string label;
};

struct PlotOptions {
  float y_min = 0, y_max = 1;
  float height_em = 6.0f;      // in font heights
  float cursor = -1;           // x in [0, 1] of a vertical cursor; < 0 none
  const char* x_label = "";    // under the plot, left
  const char* y_label = "";    // above the plot
  bool log10 = false;          // values are plotted as log10 (y range in log10 units)
  int x_span = 0;              // samples the x axis holds (a series fills part of it); 0: each its own
  const char* x_range = "";    // the x axis's extent, drawn small inside the plot's bottom right
};

// A range that grows in steps, not with every new sample: the x axis for n samples (a power of two,
// 32 at least, at most `cap`) and a y top above v (1, 2 or 5 × 10^k). A plot whose axes stay put
// changes only where its new sample is drawn — the window is redrawn only where it changed
// (window_damage.hpp), and a plot rescaled every step was redrawn whole: the integration race's
// two plots, every step.
int growing_span(int n, int cap);
float nice_top(float v);

void multi_plot(const char* id, const std::vector<PlotSeries>& series, const PlotOptions& o);
// The plot's box alone (background, frame, the y range's ends in `font` at `tick_size`, the curves
// as wide as text of `line_size` suits, the cursor) into a draw list from p0 to p1: multi_plot's
// picture, and a figure drawn in the 3D view.
void plot_box(ImDrawList* dl, ImFont* font, float tick_size, float line_size, ImVec2 p0, ImVec2 p1,
              const std::vector<PlotSeries>& series, const PlotOptions& o);

}  // namespace app::lecture
