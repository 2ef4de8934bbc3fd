// `regrasp graph OBJECT --method M -o graph.json`: builds the switching graph of an object with one of
// the methods of SPEC §4 and writes it as regrasp-switching-graph/1, with a one-line summary.
#include "apps/regrasp/cli_common.h"
#include "apps/regrasp/commands.h"
#include "core/combos.h"
#include "core/errors.h"
#include "core/progress.h"
#include "core/sampling_region.h"
#include "core/stopwatch.h"
#include "graph/exact_builder.h"
#include "graph/faceted_builder.h"
#include "graph/graph_json.h"
#include "graph/sampling_builder.h"

#include <charconv>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

namespace regrasp::cli {
namespace {

struct SamplingCommandOptions {
  std::uint64_t samples = 20000;
  std::string seed = "1";  // text: CLI11 would wrap "-1" and saturate overflows of an unsigned option
  std::string region = "paper";
  std::string region_factor;  // empty: not given (the paper's factor, 4)
};

struct GraphOptions {
  ObjectOptions object;
  std::string mu = "1/5";
  std::string method = "sampling";
  std::string output;
  unsigned threads = 0;
  bool quiet = false;
  SamplingCommandOptions sampling;
  std::size_t facets = 16;        // --method faceted
  std::string side = "inner";
  bool include_touching = false;  // --method exact
  bool certificates = false;
  bool geometry = false;
  bool exact_only = false;
};

// What every method gets: the validated object, mu and its combos.
struct GraphInput {
  const Polyhedron& polyhedron;
  const Rational& mu;
  std::vector<Combo> combos;
  const GraphOptions& options;
};

std::uint64_t parse_seed(const std::string& text) {
  std::uint64_t seed = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw InputError("--seed: '" + text + "' is not an integer from 0 to 18446744073709551615");
  return seed;
}

SwitchingGraph run_sampling(GraphInput input) {
  const SamplingCommandOptions& o = input.options.sampling;
  const std::uint64_t seed = parse_seed(o.seed);
  if (o.region == "guaranteed" && !o.region_factor.empty())
    throw InputError("--region-factor: applies to --region paper only (the guaranteed region has no factor)");
  std::optional<Rational> factor = parse_rational(o.region_factor.empty() ? "4" : o.region_factor);
  if (!factor || *factor <= 0)
    throw InputError("--region-factor: '" + o.region_factor + "' must be a positive rational (such as 4 or 5/2)");
  Box region = o.region == "guaranteed" ? guaranteed_sampling_region(input.polyhedron, input.combos, input.mu)
                                        : paper_sampling_region(input.polyhedron, *factor);
  Progress progress("sampling", o.samples, input.options.quiet);
  SamplingOptions sampling{o.samples, seed, region, &progress};
  SwitchingGraph g = build_by_sampling(input.polyhedron, input.mu, std::move(input.combos), sampling);
  g.method.parameters["region"] = o.region;
  if (o.region == "paper") g.method.parameters["region_factor"] = to_string(*factor);
  return g;
}

SwitchingGraph run_faceted(GraphInput input) {
  const GraphOptions& o = input.options;
  Progress progress("faceted", 0, o.quiet);
  const FacetedOptions faceted{o.facets, o.side == "outer" ? PyramidKind::outer : PyramidKind::inner, &progress};
  return build_faceted(input.polyhedron, input.mu, std::move(input.combos), faceted);
}

SwitchingGraph run_exact(GraphInput input) {
  const GraphOptions& o = input.options;
  Progress progress("exact", 0, o.quiet);
  const ExactOptions exact{o.exact_only ? DecisionMode::algebraic_only : DecisionMode::fast_then_algebraic,
                           o.include_touching, o.certificates, o.geometry, &progress};
  return build_exact(input.polyhedron, input.mu, std::move(input.combos), exact);
}

// The methods by name; a new method adds its entry here and its options in add_graph_command.
using MethodRunner = SwitchingGraph (*)(GraphInput);
const std::map<std::string, MethodRunner>& methods() {
  static const std::map<std::string, MethodRunner> kMethods = {
      {"exact", run_exact}, {"faceted", run_faceted}, {"sampling", run_sampling}};
  return kMethods;
}

void run_graph(const GraphOptions& options) {
  Stopwatch start;
  const ThreadLimit threads(options.threads);
  Rational mu = parse_mu(options.mu);
  MethodRunner method = methods().at(options.method);  // CLI11 has checked the name

  Stopwatch stage;
  Polyhedron polyhedron = load_object(options.object);
  double read_seconds = stage.seconds();
  stage.restart();
  const std::vector<Vec3q> normals = face_normals(polyhedron);
  std::vector<Combo> combos = enumerate_combos(normals, mu);
  double combo_seconds = stage.seconds();
  if (combos.empty() && 8 * mu * mu >= 1)
    std::cerr << "regrasp: note: no combo exists for mu >= 1/(2 sqrt 2) ~ 0.354 (SPEC §2); try --mu 1/5\n";

  SwitchingGraph g = method(GraphInput{polyhedron, mu, std::move(combos), options});
  g.object = describe_object(options.object.path, polyhedron);
  g.timing["read"] = read_seconds;
  g.timing["combos"] = combo_seconds;
  g.timing["total"] = start.seconds();
  write_output_file(options.output, [&g](std::ostream& out) { write_switching_graph(out, g); });

  std::FILE* summary = options.output == "-" ? stderr : stdout;
  std::fprintf(summary, "%s: %zu combos, %zu cells, %zu links (%s) in %.3f s -> %s\n", options.object.path.c_str(),
               g.combos.size(), g.cells.size(), g.links.size(), options.method.c_str(), g.timing["total"],
               options.output.c_str());
}

}  // namespace

void add_graph_command(CLI::App& app) {
  auto options = std::make_shared<GraphOptions>();
  CLI::App* command = app.add_subcommand("graph", "Build the switching graph of an object (SPEC §4)");
  add_object_options(*command, options->object);
  add_mu_option(*command, options->mu);
  std::vector<std::string> names;
  for (const auto& entry : methods()) names.push_back(entry.first);
  command->add_option("--method", options->method, "How to build the graph")
      ->check(CLI::IsMember(names))
      ->capture_default_str();
  command->add_option("-o,--output", options->output, "Output file (regrasp-switching-graph/1 JSON; - for stdout)")
      ->required();
  add_threads_option(*command, options->threads, "Worker threads (0: all cores); results do not depend on it");
  command->add_flag("--quiet", options->quiet, "No progress line");

  CLI::Option_group* sampling = command->add_option_group("sampling", "Options of --method sampling");
  sampling->add_option("--samples", options->sampling.samples, "Number of sample points")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{4294967294}))
      ->capture_default_str();
  sampling->add_option("--seed", options->sampling.seed, "Seed of the sample sequence (0 to 2^64 - 1)")
      ->capture_default_str();
  sampling->add_option("--region", options->sampling.region,
                       "paper: the bounding cube scaled by --region-factor about its centre; guaranteed: a box "
                       "proved to hold every focus cell")
      ->check(CLI::IsMember({"paper", "guaranteed"}))
      ->capture_default_str();
  sampling->add_option("--region-factor", options->sampling.region_factor,
                       "Scale of the paper's region about the bounding box centre (rational)")
      ->default_str("4");

  CLI::Option_group* faceted = command->add_option_group("faceted", "Options of --method faceted");
  faceted->add_option("--facets", options->facets, "Facets of each friction-cone pyramid")
      ->check(CLI::Range(std::size_t{3}, std::size_t{1024}))
      ->capture_default_str();
  faceted->add_option("--side", options->side, "inner: inscribed pyramids; outer: circumscribed")
      ->check(CLI::IsMember({"inner", "outer"}))
      ->capture_default_str();

  CLI::Option_group* exact = command->add_option_group("exact", "Options of --method exact");
  exact->add_flag("--include-touching", options->include_touching,
                  "Touching cells make link candidates too (touching cells and links are always listed)");
  exact->add_flag("--certificates", options->certificates,
                  "Write what proves every empty or touching cell and link, piece by piece");
  exact->add_flag("--geometry", options->geometry, "Write the exact vertices and bounding box of every non-empty cell");
  exact->add_flag("--exact-only", options->exact_only,
                  "Decide every piece by the algebraic path alone (a test mode: no fast path)");

  // Each option group belongs to the method it is named after: giving its options with another method is an error.
  const CLI::App* groups = command;
  command->callback([options, groups] {
    for (const CLI::App* group : groups->get_subcommands([](const CLI::App* a) { return a->get_name().empty(); }))
      if (group->get_group() != options->method && methods().count(group->get_group()))
        for (const CLI::Option* option : group->get_options())
          if (option->count() > 0)
            throw InputError(option->get_name() + ": applies to --method " + group->get_group() + " only");
    run_graph(*options);
  });
}

}  // namespace regrasp::cli
