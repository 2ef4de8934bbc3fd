// Every certificate `regrasp graph --method exact --certificates` writes passes `regrasp check
// --require-certificates` on bundled objects; a certificate corrupted in the file fails, naming it.
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace regrasp::testing {
namespace {

using nlohmann::json;

std::string object(const std::string& name) { return source_path("data/objects/" + name + ".off"); }

std::string check(const std::string& name, const std::string& file, CommandResult* result = nullptr) {
  CommandResult r = run_regrasp("check '" + object(name) + "' '" + file + "' --require-certificates");
  if (result) *result = r;
  return r.err;
}

std::size_t pieces(const json& items) {
  std::size_t n = 0;
  for (const json& item : items)
    if (item.contains("pieces")) n += item["pieces"].size();
  return n;
}

TEST(CheckExactGraph, EveryWrittenCertificatePasses) {
  const auto dir = scratch_directory("check-exact");
  for (const char* name : {"paper-a-14", "paper-b-24", "random-20", "paper-d-42", "truncated-octahedron"}) {
    SCOPED_TRACE(name);
    const std::string file = (dir / (std::string(name) + ".json")).string();
    CommandResult built = run_regrasp("graph '" + object(name) +
                                      "' --mu 1/5 --method exact --certificates --include-touching --quiet -o '" +
                                      file + "'");
    ASSERT_EQ(built.exit_code, 0) << built.err;
    const json g = json::parse(read_text_file(file));
    CommandResult r;
    check(name, file, &r);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "checked " + std::to_string(g["cells"].size()) + " cells, " + std::to_string(g["links"].size()) +
                         " links, " + std::to_string(pieces(g["cells"]) + pieces(g["links"])) +
                         " certificates: all valid\n");
  }
  std::filesystem::remove_all(dir);
}

TEST(CheckExactGraph, ACorruptedCertificateFails) {
  const auto dir = scratch_directory("check-exact");
  const std::string file = (dir / "g.json").string(), edited = (dir / "edited.json").string();
  CommandResult built = run_regrasp("graph '" + object("paper-b-24") + "' --mu 1/5 --method exact --certificates --quiet -o '" +
                                    file + "'");
  ASSERT_EQ(built.exit_code, 0) << built.err;
  const json g = json::parse(read_text_file(file));
  // The first empty cell, its first piece with a non-zero w, and the first empty link with pieces.
  std::optional<std::size_t> cell, link;
  for (std::size_t i = 0; i < g["cells"].size() && !cell; ++i)
    if (g["cells"][i]["status"] == "empty") cell = i;
  for (std::size_t i = 0; i < g["links"].size() && !link; ++i)
    if (g["links"][i]["status"] == "empty" && g["links"][i].contains("pieces")) link = i;
  ASSERT_TRUE(cell);
  ASSERT_TRUE(g["cells"][*cell].contains("pieces"));
  const json& c = g["cells"][*cell];
  const std::string at = "cells[" + std::to_string(*cell) + "] " + c["faces"].dump() + ": ";
  const std::string sides = c["pieces"][0]["sides"];
  const auto write_and_check = [&](const json& doc) {
    std::ofstream(edited) << doc.dump();
    CommandResult r;
    const std::string err = check("paper-b-24", edited, &r);
    EXPECT_EQ(r.exit_code, 1) << err;
    return err;
  };
  auto contains = [](const std::string& text, const std::string& fragment) {
    return text.find(fragment) != std::string::npos;
  };

  json moved = g;  // one coordinate of one w moved: the w no longer sum to 0
  json& w = moved["cells"][*cell]["pieces"][0]["dual"][0][0];
  w = std::string(w) == "0" ? "1" : "0";
  std::string err = write_and_check(moved);
  EXPECT_TRUE(contains(err, at + "piece " + sides + ": dual certificate: sum of w is not 0")) << err;

  json dropped = g;
  dropped["cells"][*cell]["pieces"].erase(0);
  err = write_and_check(dropped);
  EXPECT_TRUE(contains(err, at + "piece " + sides + " is missing (an empty cell lists all 16)")) << err;

  json relabelled = g;
  relabelled["cells"][*cell]["pieces"][0]["status"] = "interior";
  err = write_and_check(relabelled);
  EXPECT_TRUE(contains(err, at + "piece " + sides + ": an interior piece needs a point")) << err;

  json claimed = g;  // an empty cell claimed interior
  claimed["cells"][*cell]["status"] = "interior";
  claimed["stats"].erase("cells_interior");
  claimed["stats"].erase("cells_empty");
  err = write_and_check(claimed);
  EXPECT_TRUE(contains(err, at + "an interior cell needs a witness")) << err;

  ASSERT_TRUE(link);  // paper-b-24 has empty links at mu = 1/5
  {
    json scaled = g;  // every w of a link piece doubled but one: the sum is no longer 0
    json& dual = scaled["links"][*link]["pieces"][0]["dual"];
    for (std::size_t k = 0; k < dual.size(); ++k) {
      if (dual[k] == json::array({"0", "0", "0"})) continue;
      dual[k][0] = std::string(dual[k][0]) + "1";
      break;
    }
    err = write_and_check(scaled);
    EXPECT_TRUE(contains(err, "links[" + std::to_string(*link) + "] ")) << err;
    EXPECT_TRUE(contains(err, ": dual certificate: sum of w is not 0")) << err;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regrasp::testing
