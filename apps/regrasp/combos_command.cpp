// `regrasp combos OBJECT --mu 1/5`: every set of four faces whose normals theta-positively span R^3.
#include "apps/regrasp/cli_common.h"
#include "apps/regrasp/commands.h"
#include "core/combos.h"
#include "core/spanning_margin.h"
#include "core/stopwatch.h"
#include "graph/graph_json.h"

#include <iomanip>
#include <iostream>
#include <map>
#include <memory>

namespace regrasp::cli {
namespace {

struct CombosOptions {
  ObjectOptions object;
  std::string mu = "1/5";
  ComboMethod method = ComboMethod::range_tree;
  std::string output;
};

const std::map<std::string, ComboMethod> kComboMethods{{"range-tree", ComboMethod::range_tree},
                                                       {"brute-force", ComboMethod::brute_force}};

// Says why nothing was found: the normals never span, or mu is too large for this object.
void explain_no_combo(std::ostream& out, const std::vector<Vec3q>& normals, const Rational& mu) {
  std::optional<RationalBounds> largest = largest_mu_bounds(normals);
  if (!largest) {
    out << "no four face normals positively span R^3: this object has no combo for any mu\n";
    return;
  }
  out << "no combo: mu = " << to_string(mu) << " is at least this object's largest mu* ~ "
            << std::setprecision(12) << largest->lo.get_d()
            << " (no object has a combo once mu >= 1/(2 sqrt 2) ~ 0.354; useful values are about 0.05 to 0.33)\n";
}

void run_combos(const CombosOptions& options) {
  Rational mu = parse_mu(options.mu);
  Polyhedron p = load_object(options.object);
  const std::vector<Vec3q> normals = face_normals(p);
  Stopwatch start;
  std::vector<Combo> combos = enumerate_combos(normals, mu, options.method);
  double seconds = start.seconds();

  // With the JSON on stdout, the summary goes to stderr.
  std::ostream& summary = options.output == "-" ? std::cerr : std::cout;
  summary << combos.size() << " combos (" << p.faces.size() << " faces, mu = " << to_string(mu) << ", "
            << seconds << " s)\n";
  if (combos.empty()) explain_no_combo(summary, normals, mu);
  if (options.output.empty()) return;
  SwitchingGraph g;
  g.object = describe_object(options.object.path, p);
  g.mu = mu;
  g.method.name = "combos";
  for (const auto& [name, m] : kComboMethods)
    if (m == options.method) g.method.parameters["enumerator"] = name;
  g.combos = std::move(combos);
  g.timing["combos"] = seconds;
  update_counts(g);
  write_output_file(options.output, [&](std::ostream& out) { write_switching_graph(out, g); });
}

}  // namespace

void add_combos_command(CLI::App& app) {
  auto options = std::make_shared<CombosOptions>();
  CLI::App* command = app.add_subcommand("combos", "Enumerate the combos: four faces whose normals theta-span R^3");
  add_object_options(*command, options->object);
  add_mu_option(*command, options->mu);
  add_choice_option(*command, "--method", options->method, kComboMethods, "Enumerator", "range-tree");
  command->add_option("-o,--output", options->output, "Write the combos as JSON to this file ('-' for stdout)");
  command->callback([options] { run_combos(*options); });
}

}  // namespace regrasp::cli
