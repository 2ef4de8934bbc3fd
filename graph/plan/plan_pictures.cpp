#include "graph/plan/plan_pictures.h"

#include "core/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>

namespace regrasp {
namespace {

struct P2 {
  double x, y;
};
struct V3 {
  double x, y, z;
};
V3 v3(const Vec3q& p) { return {p.x.get_d(), p.y.get_d(), p.z.get_d()}; }
double dot3(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross3(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 unit(V3 a) {
  const double n = std::sqrt(dot3(a, a));
  return {a.x / n, a.y / n, a.z / n};
}

const char* kFingerColour[kHandFingers] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
constexpr double kSize = 640, kMargin = 50, kPanel = 150;

// A fixed oblique view (from +x, -y, +z) with the picture fitted to every point of the plan.
class View {
 public:
  View(const Polyhedron& polyhedron, const Plan& plan) {
    eye_ = unit({2, -3, 2.2});
    right_ = unit(cross3({0, 0, 1}, eye_));
    up_ = cross3(eye_, right_);
    std::vector<V3> points;
    for (const Vec3q& v : polyhedron.vertices) points.push_back(v3(v));
    for (const HandState& s : plan.states) points.push_back(v3(s.x0));
    lo_ = hi_ = raw(points.front());
    for (const V3& p : points) {
      const P2 q = raw(p);
      lo_ = {std::min(lo_.x, q.x), std::min(lo_.y, q.y)};
      hi_ = {std::max(hi_.x, q.x), std::max(hi_.y, q.y)};
    }
    scale_ = (kSize - 2 * kMargin) / std::max({hi_.x - lo_.x, hi_.y - lo_.y, 1e-12});
  }
  P2 operator()(const Vec3q& p) const {
    const P2 q = raw(v3(p));
    return {kMargin + (q.x - lo_.x) * scale_, kSize - kMargin - (q.y - lo_.y) * scale_};
  }
  // A face is seen iff its outward normal (-N) points towards the eye.
  bool visible(const Face& f) const { return dot3(v3(f.normal), eye_) < 0; }
  double depth(const Vec3q& p) const { return dot3(v3(p), eye_); }  // larger is nearer the eye

 private:
  P2 raw(V3 p) const { return {dot3(p, right_), dot3(p, up_)}; }
  V3 eye_, right_, up_;
  P2 lo_, hi_;
  double scale_ = 1;
};

std::string caption(const Plan& plan, std::size_t k) {
  if (k == 0) return "start grasp";
  const Move& m = plan.moves[k - 1];
  std::string text = std::string(to_string(m.kind)) + " finger " + std::to_string(m.finger + 1) + " on F" + std::to_string(m.face);
  if (m.kind == MoveKind::slide) return text;
  if (const auto other = other_finger_on(plan.states[k], m.face, m.finger))
    text += " (in-region switching with finger " + std::to_string(*other + 1) + ")";
  return text;
}

}  // namespace

void write_state_svg(std::ostream& out, const Polyhedron& polyhedron, const Plan& plan, std::size_t k) {
  const View view(polyhedron, plan);
  const HandState& s = plan.states[k];
  char buffer[256];
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kSize + kPanel << "\" height=\"" << kSize
      << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // Back faces culled; the front faces painted far to near, so a non-convex object looks right too.
  std::vector<std::pair<double, std::size_t>> front;
  for (std::size_t f = 0; f < polyhedron.faces.size(); ++f) {
    if (!view.visible(polyhedron.faces[f])) continue;
    double depth = 0;
    for (std::size_t v : polyhedron.faces[f].vertices) depth += view.depth(polyhedron.vertices[v]);
    front.emplace_back(depth / polyhedron.faces[f].vertices.size(), f);
  }
  std::sort(front.begin(), front.end());
  for (const auto& [depth, f] : front) {
    const Face& face = polyhedron.faces[f];
    out << "<polygon points=\"";
    for (std::size_t v : face.vertices) {
      const P2 p = view(polyhedron.vertices[v]);
      std::snprintf(buffer, sizeof buffer, "%.2f,%.2f ", p.x, p.y);
      out << buffer;
    }
    out << "\" fill=\"#dfe7ef\" stroke=\"#3a4a5a\" stroke-width=\"1.2\" stroke-linejoin=\"round\"/>\n";
  }
  const P2 x0 = view(s.x0);
  // Force lines: from each contact of the grasp through the concurrency point.
  for (std::size_t f : s.in_use) {
    const P2 c = view(s.fingers[f]->point);
    std::snprintf(buffer, sizeof buffer,
                  "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" stroke-width=\"1.6\" "
                  "stroke-dasharray=\"6,3\"/>\n",
                  c.x, c.y, x0.x, x0.y, kFingerColour[f]);
    out << buffer;
  }
  for (std::size_t f = 0; f < kHandFingers; ++f) {
    if (!s.fingers[f]) continue;
    const bool seen = view.visible(polyhedron.faces[s.fingers[f]->face]);
    const P2 c = view(s.fingers[f]->point);
    std::snprintf(buffer, sizeof buffer,
                  "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"8\" fill=\"%s\" stroke=\"%s\" stroke-width=\"2\"%s/>\n"
                  "<text x=\"%.2f\" y=\"%.2f\" font-size=\"15\" font-weight=\"bold\" fill=\"%s\">%zu</text>\n",
                  c.x, c.y, seen ? kFingerColour[f] : "white", kFingerColour[f],
                  seen ? "" : " stroke-dasharray=\"3,2\"", c.x + 10, c.y - 9, kFingerColour[f], f + 1);
    out << buffer;
  }
  std::snprintf(buffer, sizeof buffer,
                "<path d=\"M%.2f %.2fl8 8m-8 0l8 -8\" transform=\"translate(-4 -4)\" stroke=\"black\" "
                "stroke-width=\"2.5\"/>\n<text x=\"%.2f\" y=\"%.2f\" font-size=\"13\">x0</text>\n",
                x0.x, x0.y, x0.x + 8, x0.y + 16);
  out << buffer;
  // The panel: the free finger apart, and the legend.
  const double px = kSize + 10;
  out << "<line x1=\"" << kSize << "\" y1=\"10\" x2=\"" << kSize << "\" y2=\"" << kSize - 10
      << "\" stroke=\"#999\"/>\n<text x=\"" << px << "\" y=\"30\" font-size=\"14\">free finger</text>\n";
  double y = 60;
  for (std::size_t f = 0; f < kHandFingers; ++f) {
    if (s.fingers[f]) continue;
    std::snprintf(buffer, sizeof buffer,
                  "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"8\" fill=\"none\" stroke=\"%s\" stroke-width=\"2\"/>\n"
                  "<text x=\"%.1f\" y=\"%.1f\" font-size=\"15\" font-weight=\"bold\" fill=\"%s\">%zu</text>\n",
                  px + 15, y, kFingerColour[f], px + 30, y + 5, kFingerColour[f], f + 1);
    out << buffer;
    y += 30;
  }
  y = std::max(y, 100.0);
  for (std::size_t f = 0; f < kHandFingers; ++f) {
    out << "<text x=\"" << px << "\" y=\"" << y << "\" font-size=\"12\" fill=\"" << kFingerColour[f] << "\">" << f + 1
        << ": " << (s.fingers[f] ? "F" + std::to_string(s.fingers[f]->face) : std::string("free"))
        << (s.fingers[f] && std::find(s.in_use.begin(), s.in_use.end(), f) == s.in_use.end() ? ", not in grasp" : "")
        << "</text>\n";
    y += 18;
  }
  out << "<text x=\"" << px << "\" y=\"" << y + 20 << "\" font-size=\"11\" fill=\"#555\">hollow: contact on a</text>\n"
      << "<text x=\"" << px << "\" y=\"" << y + 34 << "\" font-size=\"11\" fill=\"#555\">hidden face</text>\n";
  out << "<text x=\"12\" y=\"24\" font-size=\"16\">state " << k << " of " << plan.states.size() - 1 << ": "
      << caption(plan, k) << "</text>\n</svg>\n";
}

bool write_plan_pictures(const std::string& directory, const Polyhedron& polyhedron, const Plan& plan) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) throw OutputError(directory + ": cannot create the pictures directory (" + ec.message() + ")");
  const bool converter = std::system("command -v rsvg-convert >/dev/null 2>&1") == 0;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < plan.states.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "state-%03zu", k);
    names.push_back(name);
    const fs::path svg = fs::path(directory) / (names.back() + ".svg");
    {
      std::ofstream out(svg);
      if (!out) throw OutputError(svg.string() + ": cannot write");
      write_state_svg(out, polyhedron, plan, k);
    }
    if (converter) {
      const fs::path png = fs::path(directory) / (names.back() + ".png");
      const std::string command = "rsvg-convert -o '" + png.string() + "' '" + svg.string() + "'";
      if (std::system(command.c_str()) != 0) throw OutputError(png.string() + ": rsvg-convert failed");
    }
  }
  std::ofstream html(fs::path(directory) / "index.html");
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>regrasp plan: " << plan.object.path
       << "</title></head>\n<body style=\"font-family:sans-serif\">\n<h1>Regrasp plan for " << plan.object.path
       << "</h1>\n<p>mu = " << to_string(plan.mu) << ", " << plan.moves.size() << " moves, " << plan.cells.size() - 1
       << " switchings. Keys: left/right arrows.</p>\n<p><button onclick=\"go(-1)\">previous</button> "
          "<button onclick=\"go(1)\">next</button> <span id=\"label\"></span></p>\n<img id=\"picture\">\n<script>\n"
          "const states = [";
  for (std::size_t k = 0; k < names.size(); ++k) html << (k ? "," : "") << "\"" << names[k] << ".svg\"";
  html << "];\nlet at = 0;\nfunction go(d) { at = Math.min(states.length - 1, Math.max(0, at + d)); "
          "document.getElementById('picture').src = states[at]; "
          "document.getElementById('label').textContent = 'state ' + at + ' of ' + (states.length - 1); }\n"
          "document.addEventListener('keydown', e => { if (e.key === 'ArrowLeft') go(-1); if (e.key === 'ArrowRight') go(1); });\n"
          "go(0);\n</script>\n</body></html>\n";
  return converter;
}

}  // namespace regrasp
