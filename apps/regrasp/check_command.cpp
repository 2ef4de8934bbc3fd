// `regrasp check OBJECT graph.json`: re-verifies every witness and certificate of a switching graph with
// the independent checker (graph/check/graph_check.h); exit 0 with a summary, or 1 at the first failure.
#include "apps/regrasp/cli_common.h"
#include "apps/regrasp/commands.h"
#include "core/errors.h"
#include "graph/check/graph_check.h"
#include "graph/graph_json.h"

#include <iostream>
#include <memory>

namespace regrasp::cli {
namespace {

struct CheckOptions {
  ObjectOptions object;
  std::string graph;
  bool require_certificates = false;
};

void run_check(const CheckOptions& options) {
  const Polyhedron p = load_object(options.object);
  const SwitchingGraph g = read_switching_graph_file(options.graph);
  const GraphCheckResult r = check_switching_graph(p, g, GraphCheckOptions{options.require_certificates});
  if (r.failure) throw InputError(options.graph + ": " + *r.failure);
  std::cout << "checked " << r.cells << " cells, " << r.links << " links, " << r.certificates
            << " certificates: all valid\n";
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command = app.add_subcommand(
      "check", "Re-verify a switching graph's witnesses and certificates exactly (independent of the builders)");
  add_object_options(*command, options->object);
  command->add_option("graph", options->graph, "The switching-graph JSON file (regrasp graph -o)")->required();
  command->add_flag("--require-certificates", options->require_certificates,
                    "Fail on an empty or touching cell or link that carries no certificates");
  command->callback([options] { run_check(*options); });
}

}  // namespace regrasp::cli
