// The study's core on objects with known answers. Truncated octahedron at mu = 1/5: its centre is strictly
// inside every union volume, so every combo is an interior cell and every pair sharing three faces an
// interior link, for every method that finds them (counted here from the combos). paper-a-14: a sampled
// graph has nothing spurious and an inner graph nothing spurious against the outer reference (sampled ⊆
// exact ⊆ outer, inner ⊆ outer); the summary over seeds agrees with the runs; the report files exist.
#include "core/combos.h"
#include "core/read_polyhedron.h"
#include "graph/report/study.h"
#include "graph/report/study_report.h"
#include "tests/support/run_command.h"

#include "core/errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace {

using namespace regrasp;

std::string object(const char* name) { return std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name; }

StudyOptions small_study() {
  StudyOptions o;
  o.facets = {4, 8};
  o.samples = {500, 3000};
  o.seeds = 3;
  o.quiet = true;
  return o;
}

TEST(Study, TruncatedOctahedronEverythingIsFound) {
  const std::string path = object("truncated-octahedron.off");
  const std::vector<Combo> combos = enumerate_combos(face_normals(read_polyhedron(path)), Rational(1, 5));
  std::size_t pairs = 0;
  for (std::size_t a = 0; a < combos.size(); ++a)
    for (std::size_t b = a + 1; b < combos.size(); ++b) pairs += shares_three_faces(combos[a], combos[b]);
  const std::vector<StudyObject> study = run_study({path}, small_study());
  ASSERT_EQ(study.size(), 1u);
  const StudyObject& o = study[0];
  EXPECT_EQ(o.faces, 14u);
  EXPECT_EQ(o.combos, combos.size());
  EXPECT_EQ(o.reference, "exact");
  // exact; faceted: 2 m x 2 sides; sampling: 2 sizes x 3 seeds
  ASSERT_EQ(o.runs.size(), 1u + 2u * 2u + 2u * 3u);
  // The centre projects into every face, so every cell and link is interior (tests/graph/exact_builder_test.cpp),
  // for the exact graph and for the faceted ones at these m.
  std::vector<const StudyRun*> decided = runs_of(o, "faceted");
  decided.push_back(&o.runs.front());
  for (const StudyRun* r : decided) {
    SCOPED_TRACE(describe_method(r->method));
    EXPECT_EQ(r->cells, combos.size());
    EXPECT_EQ(r->links, pairs);
    EXPECT_EQ(r->comparison.cells, (ElementCounts{combos.size(), combos.size(), combos.size(), 0, 0, 0}));
    EXPECT_EQ(r->comparison.links, (ElementCounts{pairs, pairs, pairs, 0, 0, 0}));
  }
  for (const StudyRun* r : runs_of(o, "sampling")) {
    EXPECT_EQ(r->comparison.cells.found, r->cells);
    EXPECT_EQ(r->comparison.cells.missing, combos.size() - r->cells);
  }
}

TEST(Study, SamplingAndInnerHaveNothingSpuriousAndTheSummaryAgrees) {
  const std::vector<StudyObject> study = run_study({object("paper-a-14.off")}, small_study());
  const StudyObject& o = study[0];
  for (const StudyRun& r : o.runs) {
    SCOPED_TRACE(describe_method(r.method));
    if (text_parameter(r, "side") == "outer") continue;
    EXPECT_EQ(r.comparison.cells.spurious, 0u);
    EXPECT_EQ(r.comparison.links.spurious, 0u);
    EXPECT_EQ(r.comparison.cells.unconfirmed, 0u);  // the exact reference lists every combo
  }
  const std::vector<SamplingSummary> summary = sampling_summary(o);
  ASSERT_EQ(summary.size(), 2u);
  for (const SamplingSummary& s : summary) {
    SCOPED_TRACE(s.samples);
    double sum = 0, low = 1e9, high = -1;
    for (const StudyRun* r : runs_of(o, "sampling"))
      if (integer_parameter(*r, "samples") == s.samples) {
        sum += static_cast<double>(r->cells);
        low = std::min(low, static_cast<double>(r->cells));
        high = std::max(high, static_cast<double>(r->cells));
      }
    EXPECT_EQ(s.seeds, 3u);
    EXPECT_DOUBLE_EQ(s.cells.mean, sum / 3);  // a mean of three small integers: rounding only
    EXPECT_EQ(s.cells.min, low);
    EXPECT_EQ(s.cells.max, high);
    EXPECT_EQ(s.spurious, 0u);
  }
}

TEST(Study, WritesTheReport) {
  const StudyOptions options = small_study();
  const std::vector<StudyObject> study = run_study({object("paper-a-14.off")}, options);
  const auto dir = regrasp::testing::scratch_directory("study");
  write_study_report(dir.string(), study, options, 1.0);
  const std::string html = regrasp::testing::read_text_file(dir / "index.html");
  EXPECT_EQ(std::count(html.begin(), html.end(), '\n') > 10, true);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  std::size_t figures = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) ++figures;
  EXPECT_EQ(figures, 5u);
  for (const char* file : {"runs.csv", "sampling-recall-cells.svg", "faceted-error-links.svg", "time-vs-faces.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  // One CSV line per run plus the header.
  const std::string csv = regrasp::testing::read_text_file(dir / "runs.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), study[0].runs.size() + 1);
  std::filesystem::remove_all(dir);
}

TEST(Study, RefusesAnEmptyPlan) {
  StudyOptions o = small_study();
  o.samples.clear();
  EXPECT_THROW(run_study({object("paper-a-14.off")}, o), InputError);
}

}  // namespace
