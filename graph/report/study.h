// The correctness study (SPEC §4, papers/comparison.md) on a set of objects: faceted inner and outer graphs for
// several m and sampling graphs for several sizes × seeds, each compared with the object's reference graph
// (graph_comparison.h) — the exact graph (graph/exact_builder.h), the ground truth the paper did not have.
//
// Inputs: object files, StudyOptions. Outputs: per object its counts and one StudyRun per graph built
// (interior cells and links, the comparison with the reference, wall seconds of the builder).
#pragma once

#include "core/rational.h"
#include "graph/report/graph_comparison.h"
#include "graph/switching_graph.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace regrasp {

struct StudyOptions {
  Rational mu = Rational(1, 5);
  std::vector<std::size_t> facets = {4, 8, 16, 32, 64};
  std::vector<std::uint64_t> samples = {1000, 2000, 5000, 10000, 15000, 20000};
  std::uint64_t seeds = 20;  // seeds 1 .. seeds for every sample count
  bool quiet = false;        // no progress line on stderr
  // Called once per finished stage with a line for the user (e.g. "paper-c-40: faceted m=64 outer: ...").
  std::function<void(const std::string&)> log;
  // Called with each faceted graph and the sampling graphs of seed 1 (object info filled in), e.g. to save them.
  std::function<void(const SwitchingGraph&)> keep;
};

struct StudyRun {
  MethodInfo method;          // as the builder recorded it
  std::size_t cells = 0;      // interior cells
  std::size_t links = 0;      // interior links
  GraphComparison comparison; // against the object's reference
  double seconds = 0;         // wall seconds of the builder (combo enumeration excluded)
};

struct StudyObject {
  std::string path, name;     // the file as given; its stem
  std::size_t faces = 0, combos = 0;
  double combo_seconds = 0;
  std::string reference;      // describe_method of the reference graph
  std::vector<StudyRun> runs;
};

// Throws InputError for an unreadable or invalid object, or options without facets, samples or seeds.
std::vector<StudyObject> run_study(const std::vector<std::string>& paths, const StudyOptions& options);

// The runs of one method, e.g. runs_of(object, "sampling").
std::vector<const StudyRun*> runs_of(const StudyObject& object, const std::string& method);
// A method parameter of a run as an integer (0 if absent), or as text ("" if absent).
std::uint64_t integer_parameter(const StudyRun& run, const std::string& name);
std::string text_parameter(const StudyRun& run, const std::string& name);

// Mean, smallest and largest of some values (all zero for none).
struct Spread {
  double mean = 0, min = 0, max = 0;
};
Spread spread(const std::vector<double>& values);

// The sampling runs of one object at one sample count, over its seeds: counts of interior cells and links,
// their recall against the reference, the spurious ones (must be 0: a sampled cell is real) and seconds.
struct SamplingSummary {
  std::uint64_t samples = 0;
  std::size_t seeds = 0;
  Spread cells, links, cell_recall, link_recall, seconds;
  std::size_t spurious = 0;  // cells and links, summed over the seeds
};
std::vector<SamplingSummary> sampling_summary(const StudyObject& object);

}  // namespace regrasp
