#include "graph/report/study.h"

#include "core/combos.h"
#include "core/errors.h"
#include "core/geometry_hash.h"
#include "core/progress.h"
#include "core/read_polyhedron.h"
#include "core/sampling_region.h"
#include "core/stopwatch.h"
#include "graph/exact_builder.h"
#include "graph/faceted_builder.h"
#include "graph/sampling_builder.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>

namespace regrasp {
namespace {

std::size_t interior(const auto& elements) {
  return static_cast<std::size_t>(std::count_if(elements.begin(), elements.end(), [](const auto& e) {
    return e.second.status == CellStatus::interior;
  }));
}

// What every stage of one object needs.
struct ObjectContext {
  const Polyhedron& polyhedron;
  const std::vector<Combo>& combos;
  const StudyOptions& options;
  StudyObject& result;
};

// Builds one graph with `build` (timed), records the object info and the total time, keeps it if asked.
template <class Build>
SwitchingGraph timed_build(const ObjectContext& c, Build build) {
  Stopwatch start;
  SwitchingGraph g = build();
  const double seconds = start.seconds();
  g.object = {c.result.path, c.result.faces, geometry_hash(c.polyhedron)};
  g.timing["total"] = c.result.combo_seconds + seconds;
  g.timing["builder"] = seconds;
  return g;
}

StudyRun record(const SwitchingGraph& reference, const SwitchingGraph& g) {
  return {g.method, interior(g.cells), interior(g.links), compare_graphs(reference, g), g.timing.at("builder")};
}

// `containing` and `points` spare LPs without changing a status (FacetedOptions); the times recorded are
// therefore those of the study's order, below the times of a lone `regrasp graph` run.
SwitchingGraph faceted(const ObjectContext& c, std::size_t m, PyramidKind side, const SwitchingGraph* containing,
                       const SwitchingGraph* points) {
  Progress progress(c.result.name + ": faceted m=" + std::to_string(m) + " " + to_string(side), 0, c.options.quiet);
  const FacetedOptions options{m, side, &progress, containing, points};
  SwitchingGraph g = timed_build(c, [&] { return build_faceted(c.polyhedron, c.options.mu, c.combos, options); });
  if (c.options.keep) c.options.keep(g);
  return g;
}

void log_run(const ObjectContext& c, const StudyRun& run) {
  if (!c.options.log) return;
  char line[256];
  std::snprintf(line, sizeof line, "%s: %s: %zu cells, %zu links, %.2f s", c.result.name.c_str(),
                describe_method(run.method).c_str(), run.cells, run.links, run.seconds);
  c.options.log(line);
}

void study_object(const ObjectContext& c) {
  const StudyOptions& o = c.options;
  // The exact graph first, the reference every other graph is compared with as soon as it is built.
  // Inner graphs inherit its empty cells and links (inner ⊆ exact ⊆ outer); outer graphs try its
  // witnesses first (strictly inside the true volumes, checked exactly against the faceted ones).
  const SwitchingGraph reference = timed_build(c, [&] { return build_exact(c.polyhedron, o.mu, c.combos, {}); });
  if (o.keep) o.keep(reference);
  c.result.reference = describe_method(reference.method);
  c.result.runs.push_back(record(reference, reference));
  log_run(c, c.result.runs.back());
  for (std::size_t m : o.facets) {
    c.result.runs.push_back(record(reference, faceted(c, m, PyramidKind::inner, &reference, nullptr)));
    log_run(c, c.result.runs.back());
    c.result.runs.push_back(record(reference, faceted(c, m, PyramidKind::outer, nullptr, &reference)));
    log_run(c, c.result.runs.back());
  }

  const Box region = paper_sampling_region(c.polyhedron);
  std::uint64_t total = 0;
  for (std::uint64_t n : o.samples) total += n * o.seeds;
  Progress progress(c.result.name + ": sampling", total, o.quiet);
  for (std::uint64_t n : o.samples) {
    for (std::uint64_t seed = 1; seed <= o.seeds; ++seed) {
      const SamplingOptions sampling{n, seed, region, &progress};
      SwitchingGraph g = timed_build(c, [&] { return build_by_sampling(c.polyhedron, o.mu, c.combos, sampling); });
      g.method.parameters["region"] = std::string("paper");
      g.method.parameters["region_factor"] = std::string("4");
      if (seed == 1 && o.keep) o.keep(g);
      c.result.runs.push_back(record(reference, g));
    }
  }
  if (o.log) {
    const StudyRun& last = c.result.runs.back();
    o.log(c.result.name + ": sampling " + std::to_string(o.samples.size()) + " sizes x " + std::to_string(o.seeds) +
          " seeds done (last: " + describe_method(last.method) + ", " + std::to_string(last.cells) + " cells)");
  }
}

}  // namespace

std::vector<StudyObject> run_study(const std::vector<std::string>& paths, const StudyOptions& options) {
  if (options.facets.empty() || options.samples.empty() || options.seeds == 0)
    throw InputError("study: needs at least one facet count, one sample count and one seed");
  for (std::size_t m : options.facets)
    if (m < 3) throw InputError("study: --facets " + std::to_string(m) + ": a pyramid needs at least 3 facets");
  for (std::uint64_t n : options.samples)
    if (n == 0 || n >= (std::uint64_t{1} << 32)) throw InputError("study: --samples " + std::to_string(n) + ": out of range");
  std::vector<StudyObject> results;
  for (const std::string& path : paths) {
    const Polyhedron p = read_polyhedron(path);
    StudyObject r;
    r.path = path;
    r.name = std::filesystem::path(path).stem().string();
    r.faces = p.faces.size();
    Stopwatch start;
    const std::vector<Combo> combos = enumerate_combos(face_normals(p), options.mu);
    r.combo_seconds = start.seconds();
    r.combos = combos.size();
    study_object({p, combos, options, r});
    results.push_back(std::move(r));
  }
  return results;
}

std::vector<const StudyRun*> runs_of(const StudyObject& object, const std::string& method) {
  std::vector<const StudyRun*> out;
  for (const StudyRun& r : object.runs)
    if (r.method.name == method) out.push_back(&r);
  return out;
}

std::uint64_t integer_parameter(const StudyRun& run, const std::string& name) {
  auto it = run.method.parameters.find(name);
  if (it == run.method.parameters.end()) return 0;
  const auto* v = std::get_if<std::uint64_t>(&it->second);
  return v ? *v : 0;
}

std::string text_parameter(const StudyRun& run, const std::string& name) {
  auto it = run.method.parameters.find(name);
  if (it == run.method.parameters.end()) return "";
  const auto* v = std::get_if<std::string>(&it->second);
  return v ? *v : "";
}

Spread spread(const std::vector<double>& values) {
  if (values.empty()) return {};
  return {std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size()),
          *std::min_element(values.begin(), values.end()), *std::max_element(values.begin(), values.end())};
}

std::vector<SamplingSummary> sampling_summary(const StudyObject& object) {
  std::map<std::uint64_t, std::vector<const StudyRun*>> by_size;
  for (const StudyRun* r : runs_of(object, "sampling")) by_size[integer_parameter(*r, "samples")].push_back(r);
  std::vector<SamplingSummary> out;
  for (const auto& [n, runs] : by_size) {
    std::vector<double> cells, links, cell_recall, link_recall, seconds;
    SamplingSummary s;
    s.samples = n;
    s.seeds = runs.size();
    for (const StudyRun* r : runs) {
      cells.push_back(static_cast<double>(r->cells));
      links.push_back(static_cast<double>(r->links));
      cell_recall.push_back(recall(r->comparison.cells).value_or(1));
      link_recall.push_back(recall(r->comparison.links).value_or(1));
      seconds.push_back(r->seconds);
      s.spurious += r->comparison.cells.spurious + r->comparison.links.spurious;
    }
    s.cells = spread(cells);
    s.links = spread(links);
    s.cell_recall = spread(cell_recall);
    s.link_recall = spread(link_recall);
    s.seconds = spread(seconds);
    out.push_back(s);
  }
  return out;
}

}  // namespace regrasp
