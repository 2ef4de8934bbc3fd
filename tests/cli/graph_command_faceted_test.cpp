// `regrasp graph --method faceted` end to end on the truncated octahedron, whose answer is known:
// its centre projects into the interior of every face, so it lies strictly inside every union volume
// and every combo is an interior cell, every pair of combos sharing three faces an interior link.
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>

namespace regrasp::testing {
namespace {

std::size_t common_faces(const nlohmann::json& a, const nlohmann::json& b) {
  std::set<int> fa(a.begin(), a.end());
  std::size_t n = 0;
  for (int f : b) n += fa.count(f);
  return n;
}

TEST(FacetedCommand, TruncatedOctahedronIsAllInteriorOnBothSides) {
  const std::string object = source_path("data/objects/truncated-octahedron.off");
  for (const char* side : {"inner", "outer"}) {
    SCOPED_TRACE(side);
    CommandResult r = run_regrasp("graph '" + object + "' --mu 1/5 --method faceted --facets 8 --side " +
                                  side + " --quiet -o -");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json g = nlohmann::json::parse(r.out);
    const nlohmann::json& combos = g["combos"];
    ASSERT_FALSE(combos.empty());
    ASSERT_EQ(g["cells"].size(), combos.size());
    for (const auto& cell : g["cells"]) EXPECT_EQ(cell["status"], "interior") << cell.dump();
    std::size_t pairs = 0;  // counted here from the combos alone
    for (std::size_t i = 0; i < combos.size(); ++i)
      for (std::size_t j = i + 1; j < combos.size(); ++j) pairs += common_faces(combos[i], combos[j]) == 3;
    ASSERT_EQ(g["links"].size(), pairs);
    for (const auto& link : g["links"]) EXPECT_EQ(link["status"], "interior") << link.dump();
    EXPECT_EQ(g["method"]["name"], "faceted");
  }
}

}  // namespace
}  // namespace regrasp::testing
