// `regrasp graph --method exact` end to end: on the truncated octahedron (its centre projects into the
// interior of every face, so it lies strictly inside every union volume) every combo is an interior cell and
// every pair of combos sharing three faces an interior link; the file is the same for one and two threads;
// the options of the exact method are refused with another method, on one line and without a file.
#include "graph/graph_json.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <sstream>

namespace regrasp::testing {
namespace {

std::size_t common_faces(const nlohmann::json& a, const nlohmann::json& b) {
  std::set<int> fa(a.begin(), a.end());
  std::size_t n = 0;
  for (int f : b) n += fa.count(f);
  return n;
}

nlohmann::json without_timing(nlohmann::json g) {
  g.erase("timing");
  return g;
}

SwitchingGraph parse(const std::string& text) {
  std::istringstream in(text);
  return read_switching_graph(in, "stdout");
}

const std::string truncated_octahedron = source_path("data/objects/truncated-octahedron.off");

TEST(ExactCommand, TruncatedOctahedronIsAllInterior) {
  CommandResult r = run_regrasp("graph '" + truncated_octahedron + "' --mu 1/5 --method exact --quiet -o -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const SwitchingGraph parsed = parse(r.out);
  EXPECT_EQ(parsed.method.name, "exact");
  EXPECT_EQ(std::get<std::string>(parsed.method.parameters.at("mode")), "fast");
  EXPECT_EQ(std::get<std::string>(parsed.method.parameters.at("include_touching")), "false");
  nlohmann::json g = nlohmann::json::parse(r.out);
  const nlohmann::json& combos = g["combos"];
  ASSERT_FALSE(combos.empty());
  ASSERT_EQ(g["cells"].size(), combos.size());
  for (const auto& cell : g["cells"]) {
    EXPECT_EQ(cell["status"], "interior") << cell.dump();
    EXPECT_GE(cell["components"].get<int>(), 1) << cell.dump();
  }
  std::size_t pairs = 0;  // counted here from the combos alone
  for (std::size_t i = 0; i < combos.size(); ++i)
    for (std::size_t j = i + 1; j < combos.size(); ++j) pairs += common_faces(combos[i], combos[j]) == 3;
  ASSERT_EQ(g["links"].size(), pairs);
  for (const auto& link : g["links"]) EXPECT_EQ(link["status"], "interior") << link.dump();
  for (const char* key : {"pieces_fast", "pieces_algebraic", "links_by_reuse", "pieces_pruned", "link_candidates"})
    EXPECT_TRUE(g["stats"].contains(key)) << key;
  for (const char* key : {"read", "combos", "cells", "links", "total"}) EXPECT_TRUE(g["timing"].contains(key)) << key;
}

TEST(ExactCommand, SameFileForOneAndTwoThreads) {
  const std::string object = source_path("data/objects/paper-a-14.off");
  const std::string common = "graph '" + object + "' --mu 1/10 --method exact --include-touching --quiet -o - --threads ";
  CommandResult one = run_regrasp(common + "1"), two = run_regrasp(common + "2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  nlohmann::json a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  EXPECT_FALSE(a["links"].empty());
  EXPECT_EQ(std::get<std::string>(parse(one.out).method.parameters.at("include_touching")), "true");
  EXPECT_EQ(without_timing(a), without_timing(b));
}

// Every certificate the builder writes (empty and touching cells and links, pruned and separated pieces
// included) passes the independent `regrasp check`.
TEST(ExactCommand, CertificatesPassTheChecker) {
  const auto dir = scratch_directory("exact-certificates");
  for (const char* name : {"paper-a-14.off", "random-20.off"}) {
    SCOPED_TRACE(name);
    const std::string object = source_path(std::string("data/objects/") + name), out = (dir / "g.json").string();
    CommandResult r = run_regrasp("graph '" + object + "' --method exact --certificates --include-touching --quiet -o '" +
                                  out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json g = nlohmann::json::parse(read_text_file(out));
    std::size_t listed = 0;
    for (const auto& cell : g["cells"]) listed += cell.contains("pieces");
    for (const auto& link : g["links"]) listed += link.contains("pieces");
    EXPECT_GT(listed, 0u);
    CommandResult check = run_regrasp("check '" + object + "' '" + out + "'");
    EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  }
  std::filesystem::remove_all(dir);
}

// With --geometry every non-empty cell carries vertices and a box, which the independent checker verifies
// (every vertex exactly in the closed cell, vertices and witness inside the box); the regular
// tetrahedron's cell has its four corners among its vertices and a box symmetric about the origin.
namespace {

void expect_geometry_passes_the_checker(const std::string& name) {
  const auto dir = scratch_directory("exact-geometry-" + name);
  {
    const std::string object = source_path("data/objects/" + name), out = (dir / "g.json").string();
    CommandResult r = run_regrasp("graph '" + object + "' --method exact --geometry --quiet -o '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json g = nlohmann::json::parse(read_text_file(out));
    ASSERT_FALSE(g["cells"].empty());
    std::size_t with_geometry = 0;
    for (const auto& cell : g["cells"]) {
      // An empty cell has no points, so no geometry; every other one is a bounded region with vertices.
      ASSERT_EQ(cell.contains("geometry"), cell["status"] != "empty") << cell.dump();
      if (!cell.contains("geometry")) continue;
      ++with_geometry;
      EXPECT_GE(cell["geometry"]["vertices"].size(), 4u);
      // Its cones share conics in planes normal to the axes (papers/exact-method.md §6.5): still exact.
      if (name == "octahedron.off") EXPECT_EQ(cell["geometry"]["box_tight"], nlohmann::json({true, true, true}));
    }
    EXPECT_GT(with_geometry, 0u);
    if (name == "tetrahedron.off") {
      const auto& geometry = g["cells"][0]["geometry"];
      std::size_t corners = 0;
      for (const auto& v : geometry["vertices"]) {
        const auto& d = v["decimals"];
        bool corner = true;
        for (int k = 0; k < 3; ++k)
          corner = corner && (d[k] == "1.000000000000000000000000000000" || d[k] == "-1.000000000000000000000000000000");
        corners += corner;
      }
      EXPECT_EQ(corners, 4u);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(geometry["box_min"][k], "-" + geometry["box_max"][k].get<std::string>());
    }
    CommandResult check = run_regrasp("check '" + object + "' '" + out + "'");
    EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST(ExactCommand, GeometryPassesTheCheckerOnTheTetrahedron) { expect_geometry_passes_the_checker("tetrahedron.off"); }
// 4 interior cells, 44 vertices (8 and 14 each); the checker's Sturm tests take most of the time.
TEST(ExactCommand, GeometryPassesTheCheckerOnPaperA14) { expect_geometry_passes_the_checker("paper-a-14.off"); }
// 2 cells, 56 vertices each; about 13 s CPU.
TEST(ExactCommand, GeometryPassesTheCheckerOnTheOctahedron) { expect_geometry_passes_the_checker("octahedron.off"); }

TEST(ExactCommand, ExactOptionsNeedTheExactMethod) {
  const auto dir = scratch_directory("exact-command");
  const std::string out = (dir / "g.json").string();
  for (const std::string options : {"--method sampling --exact-only", "--method faceted --certificates",
                                    "--include-touching", "--method sampling --geometry",
                                    "--method exact --samples 100", "--method exact --facets 8"}) {
    SCOPED_TRACE(options);
    CommandResult r = run_regrasp("graph '" + truncated_octahedron + "' " + options + " --quiet -o '" + out + "'");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("applies to --method"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regrasp::testing
