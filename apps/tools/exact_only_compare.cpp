// The full exact graph of one object in both decision modes (fast path with algebraic fallback, and the
// algebraic path alone, --exact-only), compared by mode_disagreements: prints one Markdown table row
// (object, mu, combos, candidate links, pieces decided, CPU and wall seconds of each mode, agree) and
// every difference. Exit status 1 when the graphs disagree. Figures: papers/exact-graph.md §7.
#include "core/combos.h"
#include "core/errors.h"
#include "core/read_polyhedron.h"
#include "core/stopwatch.h"
#include "graph/exact_builder.h"
#include "graph/report/mode_agreement.h"

#include <CLI/CLI.hpp>
#include <tbb/task_arena.h>

#include <cstdio>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace regrasp;

struct Timed {
  SwitchingGraph graph;
  double cpu = 0, wall = 0;
};

Timed build(const Polyhedron& p, const Rational& mu, const std::vector<Combo>& combos, DecisionMode mode,
            bool progress, int threads) {
  ExactOptions o;
  o.mode = mode;
  o.include_touching = true;
  Progress line("exact", 0, !progress);
  o.progress = &line;
  Timed t;
  const std::clock_t c0 = std::clock();
  Stopwatch w0;
  tbb::task_arena arena(threads);
  arena.execute([&] { t.graph = build_exact(p, mu, combos, o); });
  t.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  t.wall = w0.seconds();
  return t;
}

std::uint64_t pieces(const SwitchingGraph& g) { return g.stats.at("pieces_fast") + g.stats.at("pieces_algebraic"); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Builds the exact graph of an object in fast and in exact-only mode and compares them."};
  std::string path, mu_text = "1/5";
  int threads = 1;
  bool progress = false, header = false;
  app.add_option("object", path, "object file (OFF, OBJ, STL)")->required();
  app.add_option("--mu", mu_text, "friction coefficient (exact rational)");
  app.add_option("--threads", threads, "TBB threads for each build")->check(CLI::PositiveNumber);
  app.add_flag("--progress", progress, "progress lines on stderr");
  app.add_flag("--header", header, "print the table header first");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto mu = parse_rational(mu_text);
    if (!mu || sgn(*mu) <= 0) throw InputError("--mu: not a positive rational: " + mu_text);
    const Polyhedron p = read_polyhedron(path);
    const std::vector<Combo> combos = enumerate_combos(face_normals(p), *mu);
    const Timed fast = build(p, *mu, combos, DecisionMode::fast_then_algebraic, progress, threads);
    const Timed exact = build(p, *mu, combos, DecisionMode::algebraic_only, progress, threads);
    const std::vector<std::string> differences = mode_disagreements(p, *mu, fast.graph, exact.graph);
    if (header)
      std::cout << "| object | mu | combos | candidate links | pieces (fast mode) | pieces (exact-only) | "
                   "fast CPU / wall s | exact-only CPU / wall s | agree |\n"
                << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
    char times[2][64];
    std::snprintf(times[0], sizeof times[0], "%.2f / %.2f", fast.cpu, fast.wall);
    std::snprintf(times[1], sizeof times[1], "%.1f / %.1f", exact.cpu, exact.wall);
    std::cout << "| " << path.substr(path.find_last_of('/') + 1) << " | " << to_string(*mu) << " | " << combos.size()
              << " | " << fast.graph.links.size() << " | " << pieces(fast.graph) << " | " << pieces(exact.graph)
              << " | " << times[0] << " | " << times[1] << " | " << (differences.empty() ? "yes" : "**no**")
              << " |\n";
    for (const std::string& d : differences) std::cout << "  " << d << "\n";
    return differences.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "exact_only_compare: " << e.what() << "\n";
    return 2;
  }
}
