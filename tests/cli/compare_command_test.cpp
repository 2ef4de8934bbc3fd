// `regrasp compare` end to end on paper-a-14: graphs of the same object against an outer faceted graph,
// with facts known independently of the comparison code — a sampled or inner graph has nothing spurious
// against an outer one (sampled ⊆ exact ⊆ outer, inner ⊆ outer), a graph against itself finds every
// interior element (counted here from the JSON) — and the refusals of another object or friction.
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <sstream>

namespace regrasp::testing {
namespace {

class CompareCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(scratch_directory("compare"));
    const std::string object = "'" + source_path("data/objects/paper-a-14.off") + "'";
    for (const auto& [name, args] : std::map<std::string, std::string>{
             {"outer", object + " --method faceted --facets 4 --side outer"},
             {"inner", object + " --method faceted --facets 4 --side inner"},
             {"sampled", object + " --method sampling --samples 3000"},
             {"mu10", object + " --mu 1/10 --method sampling --samples 100"},
             {"other", "'" + source_path("data/objects/cuboctahedron.off") + "' --method sampling --samples 100"}}) {
      const CommandResult r = run_regrasp("graph " + args + " --quiet -o '" + path(name) + "'");
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static std::string path(const std::string& name) { return (*dir_ / (name + ".json")).string(); }
  static std::string quoted(const std::string& name) { return "'" + path(name) + "'"; }

  // The CSV rows of a --report run, each as column name -> value.
  static std::vector<std::map<std::string, std::string>> csv_rows(const std::filesystem::path& report) {
    std::istringstream in(read_text_file(report / "comparison.csv"));
    std::vector<std::string> header;
    std::vector<std::map<std::string, std::string>> rows;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::vector<std::string> fields;
      std::istringstream cells(line);
      for (std::string f; std::getline(cells, f, ',');) fields.push_back(f);
      if (header.empty()) {
        header = fields;
        continue;
      }
      std::map<std::string, std::string> row;
      for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
      rows.push_back(row);
    }
    return rows;
  }

  static std::size_t interior_count(const std::string& name, const char* key) {
    const nlohmann::json g = nlohmann::json::parse(read_text_file(path(name)));
    return static_cast<std::size_t>(std::count_if(g[key].begin(), g[key].end(),
                                                   [](const nlohmann::json& e) { return e["status"] == "interior"; }));
  }

  static std::filesystem::path* dir_;
};

std::filesystem::path* CompareCommand::dir_ = nullptr;

TEST_F(CompareCommand, NothingSpuriousAgainstTheOuterGraph) {
  const std::filesystem::path report = *dir_ / "report";
  const CommandResult r = run_regrasp("compare " + quoted("outer") + " " + quoted("inner") + " " + quoted("sampled") +
                                      " " + quoted("outer") + " --report '" + report.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("reference: " + path("outer") + " (faceted m=4 outer"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sampling N=3000 seed 1"), std::string::npos) << r.out;
  const auto rows = csv_rows(report);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) {
    SCOPED_TRACE(row.at("graph"));
    EXPECT_EQ(row.at("cells_spurious"), "0");
    EXPECT_EQ(row.at("links_spurious"), "0");
    // The outer graph lists every combo and every candidate link: nothing is unknown to it.
    EXPECT_EQ(row.at("cells_unconfirmed"), "0");
    EXPECT_EQ(row.at("links_unconfirmed"), "0");
  }
  EXPECT_EQ(rows[1].at("cells_precision"), interior_count("sampled", "cells") ? "1.000000" : "");
  // Against itself: everything found, nothing missing.
  EXPECT_EQ(rows[2].at("cells_found"), std::to_string(interior_count("outer", "cells")));
  EXPECT_EQ(rows[2].at("links_found"), std::to_string(interior_count("outer", "links")));
  EXPECT_EQ(rows[2].at("cells_missing"), "0");
  EXPECT_EQ(rows[2].at("cells_recall"), interior_count("outer", "cells") ? "1.000000" : "");
  const std::string html = read_text_file(report / "index.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST_F(CompareCommand, RefusesAnotherObjectOrFriction) {
  for (const char* other : {"other", "mu10"}) {
    SCOPED_TRACE(other);
    const CommandResult r = run_regrasp("compare " + quoted("outer") + " " + quoted(other));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(path(other) + ": cannot compare with " + path("outer")), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(std::string(other) == "mu10" ? "mu = 1/10 against mu = 1/5" : "another object"),
              std::string::npos)
        << r.err;
  }
}

TEST_F(CompareCommand, NeedsAReferenceAndAGraph) {
  const CommandResult r = run_regrasp("compare " + quoted("outer"));
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace regrasp::testing
