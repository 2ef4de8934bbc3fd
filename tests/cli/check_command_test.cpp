// `regrasp check OBJECT graph.json` end to end: graphs of the sampling and faceted methods on bundled
// objects pass with the one-line summary; another object, an edited witness or certificate, or a
// malformed file fail with exit status 1 and one line naming what failed.
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace regrasp::testing {
namespace {

std::string object(const std::string& name) { return source_path("data/objects/" + name + ".off"); }

// Runs `regrasp graph OBJECT ARGS -o FILE` and returns FILE.
std::string build(const std::string& name, const std::string& args, const std::filesystem::path& dir) {
  const std::string file = (dir / (name + ".json")).string();
  CommandResult r = run_regrasp("graph '" + object(name) + "' " + args + " --quiet -o '" + file + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return file;
}

void write(const std::string& path, const nlohmann::json& doc) { std::ofstream(path) << doc.dump(); }

void expect_failure(const CommandResult& r, const std::string& fragment) {
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CheckCommand, SamplingAndFacetedGraphsPass) {
  const auto dir = scratch_directory("check");
  struct Case {
    std::string name, args;
  };
  for (const Case& c : {Case{"truncated-octahedron", "--method sampling --samples 20000"},
                        Case{"random-42", "--mu 1/10 --method sampling --samples 20000"},
                        Case{"paper-a-14", "--method faceted --facets 8 --side inner"},
                        Case{"random-20", "--method faceted --facets 8 --side inner"},
                        Case{"random-20", "--method faceted --facets 8 --side outer"}}) {
    SCOPED_TRACE(c.name + " " + c.args);
    const std::string file = build(c.name, c.args, dir);
    const nlohmann::json g = nlohmann::json::parse(read_text_file(file));
    CommandResult r = run_regrasp("check '" + object(c.name) + "' '" + file + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "checked " + std::to_string(g["cells"].size()) + " cells, " + std::to_string(g["links"].size()) +
                         " links, 0 certificates: all valid\n");
    EXPECT_EQ(r.err, "");
  }
  std::filesystem::remove_all(dir);
}

TEST(CheckCommand, FailuresNameWhatFailed) {
  const auto dir = scratch_directory("check");
  const std::string file = build("truncated-octahedron", "--method sampling --samples 20000", dir);
  const nlohmann::json g = nlohmann::json::parse(read_text_file(file));
  ASSERT_FALSE(g["cells"].empty());
  const std::string edited = (dir / "edited.json").string();

  expect_failure(run_regrasp("check '" + object("cube") + "' '" + file + "'"),
                 "object.faces: the graph is for 14 faces, the object has 6");
  expect_failure(run_regrasp("check '" + object("cuboctahedron") + "' '" + file + "'"), "object.hash");
  nlohmann::json other_hash = g;
  other_hash["object"]["hash"] = "0123456789abcdef";
  write(edited, other_hash);
  expect_failure(run_regrasp("check '" + object("truncated-octahedron") + "' '" + edited + "'"),
                 "edited.json: object.hash: 0123456789abcdef is not the object's geometry hash");

  // A witness coordinate moved far away: the first cell fails, named by index and faces.
  nlohmann::json moved = g;
  moved["cells"][0]["witness"][0] = "1000";
  write(edited, moved);
  const nlohmann::json& faces = g["cells"][0]["faces"];
  expect_failure(run_regrasp("check '" + object("truncated-octahedron") + "' '" + edited + "'"),
                 "cells[0] " + faces.dump() + ": the witness is not strictly inside the union volume of face");

  // An empty claim with a hand-made (wrong) certificate: w sums to zero, but sigma > 0 is no proof.
  nlohmann::json empty = g;
  empty["cells"][0]["status"] = "empty";
  empty["cells"][0]["witness"] = nullptr;
  empty["stats"].erase("cells_interior");
  empty["stats"].erase("cells_empty");
  empty["cells"][0]["pieces"] = nlohmann::json::array();
  for (int bits = 0; bits < 16; ++bits) {
    std::string sides;
    for (int k = 0; k < 4; ++k) sides += (bits >> k) & 1 ? '-' : '+';
    empty["cells"][0]["pieces"].push_back(
        {{"sides", sides},
         {"status", "empty"},
         {"dual", {{"1", "0", "0"}, {"-1", "0", "0"}, {"0", "0", "0"}, {"0", "0", "0"}}}});
  }
  write(edited, empty);
  expect_failure(run_regrasp("check '" + object("truncated-octahedron") + "' '" + edited + "'"),
                 "cells[0] " + faces.dump() + ": piece ++++: dual certificate: w[");

  expect_failure(run_regrasp("check '" + object("truncated-octahedron") + "' '" + (dir / "none.json").string() + "'"),
                 "cannot open switching graph file");
  std::ofstream(edited) << "{";
  expect_failure(run_regrasp("check '" + object("truncated-octahedron") + "' '" + edited + "'"), "not valid JSON");
  std::filesystem::remove_all(dir);
}

TEST(CheckCommand, RequireCertificates) {
  const auto dir = scratch_directory("check");
  // The outer faceted graph of paper-a-14 has empty cells, without certificates.
  const std::string file = build("paper-a-14", "--method faceted --facets 8 --side outer", dir);
  EXPECT_EQ(run_regrasp("check '" + object("paper-a-14") + "' '" + file + "'").exit_code, 0);
  expect_failure(run_regrasp("check '" + object("paper-a-14") + "' '" + file + "' --require-certificates"),
                 "an empty cell without certificates");
  CommandResult help = run_regrasp("check --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--require-certificates"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regrasp::testing
