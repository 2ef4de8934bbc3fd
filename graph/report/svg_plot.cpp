#include "graph/report/svg_plot.h"

#include "graph/report/html_page.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace regrasp {
namespace {

// The frame: 640 x 400, plot area inset by the margins, legend to the right of it.
constexpr double kWidth = 640, kHeight = 400, kLeft = 64, kRight = 190, kTop = 34, kBottom = 50;
constexpr double kPlotW = kWidth - kLeft - kRight, kPlotH = kHeight - kTop - kBottom;

// Okabe–Ito colours (distinguishable with the common colour-vision deficiencies), then black and grey.
constexpr std::array<const char*, 8> kPalette{"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                              "#E69F00", "#56B4E9", "#000000", "#999999"};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

std::string tick_label(double v) {
  char text[32];
  if (v != 0 && (std::fabs(v) >= 1e5 || std::fabs(v) < 1e-3)) std::snprintf(text, sizeof text, "%.0e", v);
  else std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// One axis: the data range mapped to [0, 1], linear or logarithmic.
struct Scale {
  double lo = 0, hi = 1;
  bool log = false;
  double t(double v) const { return log ? std::log10(v) : v; }
  double unit(double v) const { return (t(v) - t(lo)) / (t(hi) - t(lo)); }
  bool admits(double v) const { return std::isfinite(v) && (!log || v > 0); }
};

Scale make_scale(std::vector<double> values, bool log, std::optional<double> lo, std::optional<double> hi) {
  Scale s;
  s.log = log;
  values.erase(std::remove_if(values.begin(), values.end(), [&](double v) { return !s.admits(v); }), values.end());
  double a = values.empty() ? (log ? 1 : 0) : *std::min_element(values.begin(), values.end());
  double b = values.empty() ? (log ? 10 : 1) : *std::max_element(values.begin(), values.end());
  if (log) {
    if (b <= a) { a /= 2; b *= 2; }
    const double pad = std::pow(b / a, 0.05);
    a /= pad;
    b *= pad;
  } else {
    if (b <= a) { a -= 0.5; b += 0.5; }
    const double pad = 0.05 * (b - a);
    a -= pad;
    b += pad;
  }
  s.lo = lo.value_or(a);
  s.hi = hi.value_or(b);
  if (s.hi <= s.lo) s.hi = s.lo + 1;
  return s;
}

// Ticks at 1, 2 or 5 times a power of ten (linear), or at powers of ten, with 2 and 5 when the range is short.
std::vector<double> ticks(const Scale& s) {
  std::vector<double> out;
  if (s.log) {
    const int first = static_cast<int>(std::floor(std::log10(s.lo))), last = static_cast<int>(std::ceil(std::log10(s.hi)));
    const bool short_range = last - first <= 2;
    for (int e = first; e <= last; ++e)
      for (double f : {1.0, 2.0, 5.0}) {
        if (f != 1 && !short_range) continue;
        const double v = f * std::pow(10.0, e);
        if (v >= s.lo && v <= s.hi) out.push_back(v);
      }
    return out;
  }
  const double raw = (s.hi - s.lo) / 5, power = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / power < 1.5 ? power : raw / power < 3.5 ? 2 * power : raw / power < 7.5 ? 5 * power : 10 * power;
  for (double v = std::ceil(s.lo / step) * step; v <= s.hi + 1e-9 * step; v += step)
    out.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
  return out;
}

const char* colour(const PlotSeries& series, std::size_t index) {
  const std::size_t k = series.color >= 0 ? static_cast<std::size_t>(series.color) : index;
  return kPalette[k % kPalette.size()];
}

}  // namespace

std::string svg_plot(const PlotAxes& axes, const std::vector<PlotSeries>& series) {
  std::vector<double> xs, ys;
  for (const PlotSeries& s : series) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
    ys.insert(ys.end(), s.low.begin(), s.low.end());
    ys.insert(ys.end(), s.high.begin(), s.high.end());
  }
  const bool categories = !axes.x_categories.empty();
  const Scale sx = categories ? Scale{-0.5, static_cast<double>(axes.x_categories.size()) - 0.5, false}
                              : make_scale(xs, axes.log_x, std::nullopt, std::nullopt);
  const Scale sy = make_scale(ys, axes.log_y, axes.y_min, axes.y_max);
  const auto px = [&](double x) { return kLeft + sx.unit(x) * kPlotW; };
  const auto py = [&](double y) { return kTop + (1 - sy.unit(y)) * kPlotH; };
  const auto inside = [&](double x, double y) {
    return sx.admits(x) && sy.admits(y) && x >= sx.lo && x <= sx.hi && y >= sy.lo && y <= sy.hi;
  };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << kWidth << ' ' << kHeight
      << "\" width=\"" << kWidth << "\" height=\"" << kHeight << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << kLeft << "\" y=\"20\" font-size=\"14\" font-weight=\"bold\">" << html_escape(axes.title)
      << "</text>\n";
  // Grid and tick labels.
  for (double y : ticks(sy)) {
    svg << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + kPlotW << "\" y1=\"" << number(py(y)) << "\" y2=\""
        << number(py(y)) << "\" stroke=\"#e4e4e4\"/>"
        << "<text x=\"" << kLeft - 6 << "\" y=\"" << number(py(y) + 4) << "\" text-anchor=\"end\">"
        << tick_label(y) << "</text>\n";
  }
  std::vector<std::pair<double, std::string>> xt;
  if (categories)
    for (std::size_t k = 0; k < axes.x_categories.size(); ++k) xt.emplace_back(static_cast<double>(k), axes.x_categories[k]);
  else
    for (double x : axes.x_ticks.empty() ? ticks(sx) : axes.x_ticks)
      if (x >= sx.lo && x <= sx.hi) xt.emplace_back(x, tick_label(x));
  double last_label = -1e9;  // a label closer than this to the previous one would overlap it: grid line only
  for (const auto& [x, label] : xt) {
    svg << "<line x1=\"" << number(px(x)) << "\" x2=\"" << number(px(x)) << "\" y1=\"" << kTop << "\" y2=\""
        << kTop + kPlotH << "\" stroke=\"#e4e4e4\"/>";
    if (px(x) - last_label >= 7.0 * static_cast<double>(label.size()) + 8) {
      svg << "<text x=\"" << number(px(x)) << "\" y=\"" << kTop + kPlotH + 16 << "\" text-anchor=\"middle\">"
          << html_escape(label) << "</text>";
      last_label = px(x);
    }
    svg << '\n';
  }
  svg << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kPlotW << "\" height=\"" << kPlotH
      << "\" fill=\"none\" stroke=\"#444\"/>\n"
      << "<text x=\"" << kLeft + kPlotW / 2 << "\" y=\"" << kHeight - 10 << "\" text-anchor=\"middle\">"
      << html_escape(axes.x_label) << "</text>\n"
      << "<text transform=\"translate(16 " << kTop + kPlotH / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
      << html_escape(axes.y_label) << "</text>\n";

  // Series: the band first, then the line, then the markers.
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const char* c = colour(s, k);
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.low.size() == n && s.high.size() == n && n > 0) {
      std::ostringstream upper, lower;
      for (std::size_t i = 0; i < n; ++i) {
        if (!inside(s.x[i], s.high[i]) || !inside(s.x[i], s.low[i])) continue;
        upper << number(px(s.x[i])) << ',' << number(py(s.high[i])) << ' ';
      }
      for (std::size_t i = n; i-- > 0;) {
        if (!inside(s.x[i], s.high[i]) || !inside(s.x[i], s.low[i])) continue;
        lower << number(px(s.x[i])) << ',' << number(py(s.low[i])) << ' ';
      }
      svg << "<polygon points=\"" << upper.str() << lower.str() << "\" fill=\"" << c
          << "\" fill-opacity=\"0.15\" stroke=\"none\"/>\n";
    }
    std::ostringstream points;
    for (std::size_t i = 0; i < n; ++i)
      if (inside(s.x[i], s.y[i])) points << number(px(s.x[i])) << ',' << number(py(s.y[i])) << ' ';
    if (s.line)
      svg << "<polyline points=\"" << points.str() << "\" fill=\"none\" stroke=\"" << c << "\" stroke-width=\"2\""
          << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
    for (std::size_t i = 0; i < n; ++i)
      if (inside(s.x[i], s.y[i]))
        svg << "<circle cx=\"" << number(px(s.x[i])) << "\" cy=\"" << number(py(s.y[i])) << "\" r=\"3\" fill=\""
            << c << "\"/>";
    svg << '\n';
    // Legend entry.
    const double ly = kTop + 8 + 18 * static_cast<double>(k), lx = kLeft + kPlotW + 14;
    svg << "<line x1=\"" << lx << "\" x2=\"" << lx + 22 << "\" y1=\"" << ly << "\" y2=\"" << ly << "\" stroke=\"" << c
        << "\" stroke-width=\"2\"" << (s.dashed ? " stroke-dasharray=\"6 4\"" : "")
        << (s.line ? "" : " stroke-opacity=\"0\"") << "/><circle cx=\"" << lx + 11 << "\" cy=\"" << ly
        << "\" r=\"3\" fill=\"" << c << "\"/><text x=\"" << lx + 28 << "\" y=\"" << ly + 4 << "\">"
        << html_escape(s.label) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace regrasp
