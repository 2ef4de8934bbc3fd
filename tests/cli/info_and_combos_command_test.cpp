// The command-line contract of `regrasp info` and `regrasp combos`: known answers on regular solids,
// one-line errors naming what is wrong, a non-zero exit, and no output file after a failure.
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace regrasp::testing {
namespace {

namespace fs = std::filesystem;

const std::string octahedron = source_path("data/objects/octahedron.off");
const std::string cube = source_path("data/objects/cube.off");

std::size_t line_count(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

// An error is one line on stderr, exit status 1, nothing on stdout.
void expect_one_line_error(const CommandResult& r, const std::string& must_mention) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find(must_mention), std::string::npos) << r.err;
}

TEST(CliInfo, DescribesTheOctahedron) {
  CommandResult r = run_regrasp("info '" + octahedron + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("faces: 8 (8 with 3 sides)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("vertices: 6"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("edges: 12"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("convex: yes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bounding box: [-1, 1] x [-1, 1] x [-1, 1]"), std::string::npos) << r.out;
  // tan(asin(1/3)) = 1/(2 sqrt 2): the regular tetrahedra of normals have facet distance 1/3.
  EXPECT_NE(r.out.find("largest mu with a combo: mu* ~ 0.353553390593"), std::string::npos) << r.out;
}

// The octahedron's normals are the eight directions (±1,±1,±1); exactly two quadruples of them
// positively span R^3 (the two regular tetrahedra), each with facet distance 1/3, so both are combos
// iff sin(theta) < 1/3, i.e. mu < 1/(2 sqrt 2) = 0.35355...; 35/99 is below it, 99/280 above.
// The first line of `regrasp combos OBJECT --mu MU`, which starts with the count.
std::string combos_summary(const std::string& object, const std::string& mu) {
  CommandResult r = run_regrasp("combos '" + object + "' --mu " + mu);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

TEST(CliCombos, OctahedronHasTwoCombosBelowTheTetrahedralLimit) {
  for (const char* mu : {"1/5", "0.05", "35/99"}) {
    SCOPED_TRACE(mu);
    EXPECT_EQ(combos_summary(octahedron, mu).rfind("2 combos", 0), 0u);
  }
}

TEST(CliCombos, NoCombosAboveTheLimitAndTheUserIsTold) {
  for (const char* mu : {"99/280", "0.36", "1"}) {
    SCOPED_TRACE(mu);
    std::string out = combos_summary(octahedron, mu);
    EXPECT_EQ(out.rfind("0 combos", 0), 0u) << out;
    EXPECT_NE(out.find("is at least this object's largest mu* ~ 0.353553390593"), std::string::npos) << out;
  }
}

// Any four of the cube's six axis normals miss one axis direction entirely: never a combo.
TEST(CliCombos, CubeHasNoCombo) {
  CommandResult r = run_regrasp("combos '" + cube + "' --mu 1/20 --method brute-force");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("0 combos", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("no four face normals positively span"), std::string::npos) << r.out;
}

TEST(CliCombos, BothEnumeratorsWriteTheSameCombos) {
  fs::path dir = scratch_directory("combos");
  std::string object = source_path("data/objects/paper-d-42.off");
  std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  ASSERT_EQ(run_regrasp("combos '" + object + "' --mu 1/10 --method range-tree -o '" + a + "'").exit_code, 0);
  ASSERT_EQ(run_regrasp("combos '" + object + "' --mu 1/10 --method brute-force -o '" + b + "'").exit_code, 0);
  nlohmann::json ja = nlohmann::json::parse(read_text_file(a)), jb = nlohmann::json::parse(read_text_file(b));
  EXPECT_EQ(ja["combos"], jb["combos"]);
  EXPECT_FALSE(ja["combos"].empty());
  EXPECT_EQ(ja["mu"], "1/10");
  EXPECT_EQ(ja["stats"]["combos"], ja["combos"].size());
  fs::remove_all(dir);
}

TEST(CliCombos, JsonOnStdoutIsCleanAndTheSummaryGoesToStderr) {
  CommandResult r = run_regrasp("combos '" + octahedron + "' --mu 1/5 -o -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["combos"].size(), 2u);
  // The two inscribed tetrahedra of normals split the eight faces between them.
  std::vector<int> faces;
  for (const auto& combo : doc["combos"])
    for (int f : combo) faces.push_back(f);
  std::sort(faces.begin(), faces.end());
  EXPECT_EQ(faces, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(r.err.rfind("2 combos", 0), 0u) << r.err;
}

TEST(CliHelp, EveryCommandHasHelp) {
  for (const char* args : {"--help", "info --help", "combos --help", "graph --help", "compare --help", "study --help"}) {
    SCOPED_TRACE(args);
    CommandResult r = run_regrasp(args);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
}

TEST(CliErrors, BadMuIsRefused) {
  for (const char* mu : {"abc", "0", "-1/5", "1/0", "0.2.1", "''"}) {
    SCOPED_TRACE(mu);
    expect_one_line_error(run_regrasp("combos '" + octahedron + "' --mu " + mu), "--mu");
  }
}

TEST(CliErrors, MissingFileIsNamed) {
  expect_one_line_error(run_regrasp("info /nonexistent/object.off"), "/nonexistent/object.off");
  expect_one_line_error(run_regrasp("combos /nonexistent/object.off --mu 1/5"), "/nonexistent/object.off");
}

TEST(CliErrors, NonsenseOptionsExitNonZero) {
  for (const char* args : {"", "frobnicate", "info", "combos --mu 1/5", "info x.off --bogus",
                           "combos x.off --method simplex"}) {
    SCOPED_TRACE(args);
    CommandResult r = run_regrasp(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(line_count(r.err), 1u) << r.err;
  }
}

TEST(CliErrors, AFailedRunLeavesNoOutputFile) {
  fs::path dir = scratch_directory("nooutput");
  fs::path bad = dir / "open.off";
  std::ofstream(bad) << "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n";  // a lone triangle: open
  fs::path out = dir / "combos.json";
  CommandResult r = run_regrasp("combos '" + bad.string() + "' --mu 1/5 -o '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("open.off"), std::string::npos) << r.err;
  r = run_regrasp("combos '" + octahedron + "' --mu abc -o '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  // Nothing but the input is left: no output file and no temporary one.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regrasp::testing
