// A small, self-contained SVG line/scatter plot for the reports: series of (x, y) points with an optional
// shaded spread (low..high), linear or logarithmic axes, ticks, labels and a legend. No scripts, no fonts
// beyond the generic sans-serif family, so the page renders the same offline.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace regrasp {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::vector<double> low, high;  // empty, or the spread of y at each x (drawn as a shaded band)
  int color = -1;                 // index into the palette; -1: the series' position
  bool dashed = false;
  bool line = true;               // false: markers only
};

struct PlotAxes {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::optional<double> y_min, y_max;     // default: the data's range, padded
  std::vector<double> x_ticks;            // default: chosen from the range
  std::vector<std::string> x_categories;  // non-empty: x = 0, 1, ... are these labels
};

// Inputs: axes, series (points with x > 0 and y > 0 on a log axis; others are skipped there).
// Output: an <svg> element, 640 x 400 user units, scaled by its container.
std::string svg_plot(const PlotAxes& axes, const std::vector<PlotSeries>& series);

}  // namespace regrasp
