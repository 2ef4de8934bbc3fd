// `regrasp plan OBJECT --mu 1/5 (--graph graph.json | --method exact|sampling) --start GRASP --goal GOAL`: a regrasp
// plan (SPEC §6) written as regrasp-plan/1 (-o), as text (--text) and as pictures (--pictures DIR).
#include "apps/regrasp/cli_common.h"
#include "apps/regrasp/commands.h"
#include "core/combos.h"
#include "core/errors.h"
#include "core/sampling_region.h"
#include "graph/exact_builder.h"
#include "graph/graph_json.h"
#include "graph/plan/grasp_spec.h"
#include "graph/plan/plan_json.h"
#include "graph/plan/plan_pictures.h"
#include "graph/plan/plan_search.h"
#include "graph/sampling_builder.h"

#include <iostream>
#include <memory>
#include <string>

namespace regrasp::cli {
namespace {

struct PlanCommandOptions {
  ObjectOptions object;
  std::string mu = "1/5";
  std::string graph;
  std::string method;
  std::uint64_t samples = 20000;
  std::string start, goal;
  std::string output;
  std::string pictures;
  bool text = false;
  bool fewest_switchings = false;
  AlignBy align_by = AlignBy::slide;
};

const std::map<std::string, AlignBy> kAlignByNames{{"slide", AlignBy::slide}, {"switch", AlignBy::switch_in_region}};

SwitchingGraph graph_for(const PlanCommandOptions& o, const Polyhedron& polyhedron, const Rational& mu) {
  const ObjectInfo object = describe_object(o.object.path, polyhedron);
  if (!o.graph.empty()) {
    SwitchingGraph g = read_switching_graph_file(o.graph, &object);
    if (g.mu != mu) throw InputError(o.graph + ": the graph is for mu = " + to_string(g.mu) + ", not " + to_string(mu));
    return g;
  }
  std::vector<Combo> combos = enumerate_combos(face_normals(polyhedron), mu);
  SwitchingGraph g;
  if (o.method == "exact") {
    g = build_exact(polyhedron, mu, std::move(combos), ExactOptions{});
  } else {
    SamplingOptions sampling{o.samples, 1, paper_sampling_region(polyhedron, 4), nullptr};
    g = build_by_sampling(polyhedron, mu, std::move(combos), sampling);
  }
  g.object = object;
  return g;
}

void run_plan(const PlanCommandOptions& o) {
  if (o.graph.empty() == o.method.empty()) throw InputError("plan: give exactly one of --graph FILE and --method NAME");
  const Rational mu = parse_mu(o.mu);
  const Polyhedron polyhedron = load_object(o.object);
  const SwitchingGraph graph = graph_for(o, polyhedron, mu);
  PlanRoadmap roadmap(polyhedron, graph);
  const Plan plan = roadmap.plan(parse_grasp_spec(o.start, "--start"), parse_grasp_spec(o.goal, "--goal"),
                                 PlanOptions{o.fewest_switchings, o.align_by});
  if (!o.output.empty()) write_output_file(o.output, [&plan](std::ostream& out) { write_plan(out, plan); });
  if (o.text) write_plan_text(std::cout, plan);
  if (!o.pictures.empty()) write_plan_pictures(o.pictures, polyhedron, plan);
  std::FILE* summary = o.output == "-" || o.text ? stderr : stdout;
  std::fprintf(summary, "%s: plan with %zu moves (%zu switchings, %zu switchings within a region, %zu slides), %zu states\n",
               o.object.path.c_str(), plan.moves.size(), plan.cells.size() - 1, count_in_region_switchings(plan),
               count_moves(plan, MoveKind::slide), plan.states.size());
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto options = std::make_shared<PlanCommandOptions>();
  CLI::App* command = app.add_subcommand("plan", "Plan a regrasp from a start grasp to a goal (SPEC §6)");
  add_object_options(*command, options->object);
  add_mu_option(*command, options->mu);
  command->add_option("--graph", options->graph, "A switching graph of the object (regrasp-switching-graph/1)");
  command->add_option("--method", options->method, "Build the graph in-process instead")
      ->check(CLI::IsMember({"exact", "sampling"}));
  command->add_option("--samples", options->samples, "Samples of --method sampling")->capture_default_str();
  command->add_option("--start", options->start,
                      "Start grasp: four contacts 'F:x,y,z F:x,y,z F:x,y,z F:x,y,z' or a combo 'a,b,c,d'")
      ->required();
  command->add_option("--goal", options->goal, "Goal: a combo 'a,b,c,d' or four contacts")->required();
  command->add_flag("--fewest-switchings", options->fewest_switchings,
                    "Fewest switchings first, then fewest moves (default: fewest moves)");
  add_choice_option(*command, "--align-by", options->align_by, kAlignByNames,
                    "How a finger moves within its independent contact region while x0 is held: slide, or switch "
                    "(place the free finger at the new point, then lift the finger: two moves)",
                    "slide");
  command->add_option("-o,--output", options->output, "Plan file (regrasp-plan/1 JSON; - for stdout)");
  command->add_flag("--text", options->text, "Print the plan as text on stdout");
  command->add_option("--pictures", options->pictures, "Directory for one SVG and PNG per state and index.html");
  command->callback([options] { run_plan(*options); });
}

}  // namespace regrasp::cli
