// Prints the Markdown table of papers/sampling-region.md: for each bundled object, the paper's 4x cube,
// the guaranteed region (Theorem 2 boxes) and the hull of Theorem 1's cubes, with their volumes and costs.
#include "core/combos.h"
#include "core/errors.h"
#include "core/read_polyhedron.h"
#include "core/sampling_region.h"
#include "core/stopwatch.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace regrasp;

std::string half_sides(const Box& b) {
  const Vec3q d = Rational(1, 2) * (b.hi - b.lo);
  char text[96];
  std::snprintf(text, sizeof text, "%.3g × %.3g × %.3g", d.x.get_d(), d.y.get_d(), d.z.get_d());
  return text;
}

double volume(const Box& b) {
  const Vec3q d = b.hi - b.lo;
  return Rational(d.x * d.y * d.z).get_d();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compares the paper's sampling cube with the guaranteed region on bundled objects."};
  std::string directory = "data/objects";
  std::string mu_text = "1/5";
  std::vector<std::string> names{"paper-a-14.off", "paper-b-24.off",    "paper-c-40.off",
                                 "paper-d-42.off", "tetrahedron.off",   "octahedron.off",
                                 "cuboctahedron.off", "truncated-octahedron.off", "random-20.off",
                                 "random-42.off"};
  app.add_option("--objects", directory, "directory of the bundled objects");
  app.add_option("--mu", mu_text, "friction coefficient (exact rational)");
  app.add_option("names", names, "object files in that directory");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto mu = parse_rational(mu_text);
    if (!mu) throw InputError("--mu: not a rational: " + mu_text);
    std::cout << "| object | faces | combos | bounding box | paper cube | guaranteed | margin (Thm 1) | "
                 "guaranteed / paper volume | seconds |\n"
              << "| --- | ---: | ---: | --- | --- | --- | --- | ---: | ---: |\n";
    for (const std::string& name : names) {
      const Polyhedron p = read_polyhedron(directory + "/" + name);
      const std::vector<Vec3q> normals = face_normals(p);
      const std::vector<Combo> combos = enumerate_combos(normals, *mu);
      Stopwatch start;
      const Box guaranteed = guaranteed_sampling_region(p, combos, *mu);
      const double seconds = start.seconds();
      std::optional<Box> margin;
      for (const Combo& c : combos) {
        const Box m = focus_cell_margin_box(p, c, *mu);
        margin = margin ? Box{{std::min(margin->lo.x, m.lo.x), std::min(margin->lo.y, m.lo.y),
                               std::min(margin->lo.z, m.lo.z)},
                              {std::max(margin->hi.x, m.hi.x), std::max(margin->hi.y, m.hi.y),
                               std::max(margin->hi.z, m.hi.z)}}
                        : m;
      }
      const Box paper = paper_sampling_region(p);
      char ratio[32], time[32];
      std::snprintf(ratio, sizeof ratio, "%.3g", volume(guaranteed) / volume(paper));
      std::snprintf(time, sizeof time, "%.2f", seconds);
      std::cout << "| `" << name << "` | " << p.faces.size() << " | " << combos.size() << " | "
                << half_sides(bounding_box(p)) << " | " << half_sides(paper) << " | " << half_sides(guaranteed)
                << " | " << (margin ? half_sides(*margin) : std::string("–")) << " | " << ratio << " | " << time
                << " |\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "sampling_region_table: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
