// `regrasp study OBJECT... --mu 1/5 -o DIR`: the correctness study (papers/comparison.md) — faceted inner and outer
// graphs for several m and sampling graphs for several sizes × seeds on every object, compared with each
// object's reference — written as DIR/index.html (tables, SVG plots), DIR/runs.csv and DIR/*.svg.
#include "apps/regrasp/cli_common.h"
#include "apps/regrasp/commands.h"
#include "core/stopwatch.h"
#include "graph/graph_json.h"
#include "graph/report/graph_comparison.h"
#include "graph/report/study.h"
#include "graph/report/study_report.h"

#include <filesystem>
#include <iostream>
#include <memory>

namespace regrasp::cli {
namespace {

struct StudyCommandOptions {
  std::vector<std::string> objects;
  std::string mu = "1/5";
  std::string output;
  std::vector<std::size_t> facets = {4, 8, 16, 32, 64};
  std::vector<std::uint64_t> samples = {1000, 2000, 5000, 10000, 15000, 20000};
  std::uint64_t seeds = 20;
  unsigned threads = 0;
  bool quiet = false;
  bool keep_graphs = false;
};

// A file name for a kept graph: object stem and method, e.g. paper-c-40.faceted-m64-outer.json.
std::string graph_file_name(const SwitchingGraph& g) {
  std::string method = describe_method(g.method);
  for (char& c : method)
    if (c == ' ' || c == '=') c = '-';
  return std::filesystem::path(g.object.path).stem().string() + "." + method + ".json";
}

void run_study_command(const StudyCommandOptions& o) {
  Stopwatch start;
  const ThreadLimit threads(o.threads);
  StudyOptions options;
  options.mu = parse_mu(o.mu);
  options.facets = o.facets;
  options.samples = o.samples;
  options.seeds = o.seeds;
  options.quiet = o.quiet;
  if (!o.quiet) options.log = [](const std::string& line) { std::cerr << line << '\n'; };
  const std::filesystem::path graphs = std::filesystem::path(o.output) / "graphs";
  if (o.keep_graphs) {
    std::filesystem::create_directories(graphs);
    options.keep = [&graphs](const SwitchingGraph& g) {
      write_output_file((graphs / graph_file_name(g)).string(), [&g](std::ostream& out) { write_switching_graph(out, g); });
    };
  }
  const std::vector<StudyObject> results = run_study(o.objects, options);
  const double seconds = start.seconds();
  write_study_report(o.output, results, options, seconds);
  std::cout << "study of " << results.size() << " objects in " << seconds << " s -> "
            << (std::filesystem::path(o.output) / "index.html").string() << '\n';
}

}  // namespace

void add_study_command(CLI::App& app) {
  auto options = std::make_shared<StudyCommandOptions>();
  CLI::App* command =
      app.add_subcommand("study", "Faceted and sampling graphs of objects compared with a reference, as an HTML report");
  command->add_option("objects", options->objects, "Polyhedron files (.off, .obj, .stl)")->required();
  add_mu_option(*command, options->mu);
  command->add_option("-o,--output", options->output, "Report directory (index.html, runs.csv, *.svg)")->required();
  command->add_option("--facets", options->facets, "Facet counts of the faceted graphs (comma-separated)")
      ->delimiter(',')
      ->check(CLI::Range(std::size_t{3}, std::size_t{1024}))
      ->capture_default_str();
  command->add_option("--samples", options->samples, "Sample counts of the sampling graphs (comma-separated)")
      ->delimiter(',')
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{4294967294}))
      ->capture_default_str();
  command->add_option("--seeds", options->seeds, "Seeds 1..N for every sample count")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1000000}))
      ->capture_default_str();
  add_threads_option(*command, options->threads, "Worker threads (0: all cores)");
  command->add_flag("--keep-graphs", options->keep_graphs,
                    "Also write the faceted graphs and the seed-1 sampling graphs to DIR/graphs/");
  command->add_flag("--quiet", options->quiet, "No progress on stderr");
  command->callback([options] { run_study_command(*options); });
}

}  // namespace regrasp::cli
