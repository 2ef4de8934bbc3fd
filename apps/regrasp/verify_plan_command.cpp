// `regrasp verify-plan OBJECT plan.json`: the independent plan check (graph/plan/plan_verifier.h). Prints one line
// per state (Proposition 1, pyramid closure, margins, quality; DISAGREE where the two differ) and one per
// error; exit status 1 when Proposition 1 or a move fails anywhere.
#include "apps/regrasp/cli_common.h"
#include "apps/regrasp/commands.h"
#include "core/errors.h"
#include "graph/plan/plan_json.h"
#include "graph/plan/plan_verifier.h"

#include <cstdio>
#include <memory>

namespace regrasp::cli {
namespace {

struct VerifyCommandOptions {
  ObjectOptions object;
  std::string plan;
  std::size_t facets = 8;
  bool quiet = false;
};

void run_verify(const VerifyCommandOptions& o) {
  const Polyhedron polyhedron = load_object(o.object);
  const Plan plan = read_plan_file(o.plan);
  const PlanVerdict verdict = verify_plan(polyhedron, plan, VerifyOptions{o.facets, true});
  std::size_t disagreements = 0;
  for (std::size_t k = 0; k < verdict.states.size(); ++k) {
    const StateVerdict& s = verdict.states[k];
    disagreements += s.disagree();
    if (o.quiet && !s.disagree()) continue;
    std::printf("state %zu: proposition-1 %s (spanning margin %.3g, region margin %.3g rad), %zu-facet pyramids %s "
                "(t %.3g), quality %.3g%s\n",
                k, s.proposition1 ? "ok" : "FAIL", s.spanning_margin, s.region_margin, o.facets,
                s.pyramid_closure ? "closure" : "no closure", s.pyramid_t, s.quality, s.disagree() ? "  DISAGREE" : "");
  }
  for (const std::string& e : verdict.errors) std::printf("error: %s\n", e.c_str());
  std::printf("%s: %s: %zu states, %zu moves, %zu errors, %zu disagreements between Proposition 1 and the pyramids\n",
              o.plan.c_str(), verdict.ok() ? "plan verified" : "plan REJECTED", plan.states.size(), plan.moves.size(),
              verdict.errors.size(), disagreements);
  if (!verdict.ok()) throw InputError(o.plan + ": " + verdict.errors.front());
}

}  // namespace

void add_verify_plan_command(CLI::App& app) {
  auto options = std::make_shared<VerifyCommandOptions>();
  CLI::App* command = app.add_subcommand("verify-plan", "Check a regrasp plan independently (Proposition 1, moves, force closure)");
  add_object_options(*command, options->object);
  command->add_option("plan", options->plan, "Plan file (regrasp-plan/1)")->required();
  command->add_option("--facets", options->facets, "Facets of the inscribed friction pyramids of the physical check")
      ->check(CLI::Range(std::size_t{3}, std::size_t{256}))
      ->capture_default_str();
  command->add_flag("--quiet", options->quiet, "Print only states where the two checks disagree, errors and the summary");
  command->callback([options] { run_verify(*options); });
}

}  // namespace regrasp::cli
