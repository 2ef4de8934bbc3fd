// `regrasp graph --method exact --exact-only` and `regrasp check` end to end on the strip/cone object of
// tests/support/strip_cone.h, whose pieces meet an exact strip/cone tangency: the file passes the checker
// and has the cell statuses of the in-process fast-path graph, which passes the checker too.
#include "core/combos.h"
#include "core/geometry_hash.h"
#include "core/write_off.h"
#include "graph/check/graph_check.h"
#include "graph/exact_builder.h"
#include "tests/support/run_command.h"
#include "tests/support/strip_cone.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

namespace regrasp {
namespace {

// The exact graph of the strip/cone object, where the pieces with F_i and F_j meet the tangent pair (the
// old decider refused them): `regrasp graph --exact-only --certificates` (the algebraic path on every
// piece) writes a graph that `regrasp check` accepts, with the statuses of the fast path's graph, which
// passes the checker too.
TEST(TangentLinePieces, TheExactGraphOfTheStripConeObjectChecks) {
  const Rational mu(1, 5);
  const Polyhedron p = testing::strip_cone(0);
  const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
  ASSERT_FALSE(combos.empty());
  ExactOptions fast;
  fast.include_touching = fast.certificates = true;
  SwitchingGraph a = build_exact(p, mu, combos, fast);
  a.object = {"strip-cone.off", p.faces.size(), geometry_hash(p)};
  EXPECT_EQ(check_switching_graph(p, a, {true}).failure, std::nullopt);

  const auto dir = testing::scratch_directory("tangent-line");
  const std::string off = (dir / "strip-cone.off").string(), file = (dir / "graph.json").string();
  {
    std::ofstream out(off);
    write_off(out, p);
  }
  const testing::CommandResult g = testing::run_regrasp("graph '" + off + "' --mu 1/5 --method exact --exact-only " +
                                                        "--include-touching --certificates --quiet -o '" + file + "'");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const testing::CommandResult c = testing::run_regrasp("check '" + off + "' '" + file + "'");
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.out.find("all valid"), std::string::npos) << c.out;
  const nlohmann::json doc = nlohmann::json::parse(testing::read_text_file(file));
  ASSERT_EQ(doc["cells"].size(), a.cells.size());
  for (const nlohmann::json& cell : doc["cells"]) {
    Combo combo;
    for (std::size_t k = 0; k < 4; ++k) combo[k] = cell["faces"][k].get<std::size_t>();
    EXPECT_EQ(cell["status"].get<std::string>(), std::string(to_string(a.cells.at(combo).status)));
  }
  EXPECT_EQ(doc["links"].size(), a.links.size());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regrasp
