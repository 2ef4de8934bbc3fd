// Comparison counts on hand-made graphs whose answers are worked out by hand below, and the refusals of
// graphs about another object, friction or combo list.
#include "core/errors.h"
#include "graph/report/graph_comparison.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace regrasp;

const Combo A{0, 1, 2, 3}, B{0, 1, 2, 4}, C{0, 1, 3, 4}, D{1, 2, 3, 4}, E{0, 2, 3, 4}, F{0, 1, 2, 5};

SwitchingGraph base() {
  SwitchingGraph g;
  g.object = {"object.off", 6, "0123456789abcdef"};
  g.mu = Rational(1, 5);
  g.combos = {A, B, C, F, E, D};
  std::sort(g.combos.begin(), g.combos.end());
  return g;
}

void cell(SwitchingGraph& g, const Combo& c, CellStatus s) { g.cells[c].status = s; }
void link(SwitchingGraph& g, const Combo& a, const Combo& b, CellStatus s) { g.links[make_link_key(a, b)].status = s; }

// Reference: A, B, C interior, D empty, E touching, F not listed; links AB, AC interior, BC empty.
SwitchingGraph reference() {
  SwitchingGraph g = base();
  g.method.name = "exact";
  cell(g, A, CellStatus::interior);
  cell(g, B, CellStatus::interior);
  cell(g, C, CellStatus::interior);
  cell(g, D, CellStatus::empty);
  cell(g, E, CellStatus::touching);
  link(g, A, B, CellStatus::interior);
  link(g, A, C, CellStatus::interior);
  link(g, B, C, CellStatus::empty);
  return g;
}

// Other: A, D, E, F interior, B touching, C not listed; links AB, AD, AE, AF, BC interior.
SwitchingGraph other() {
  SwitchingGraph g = base();
  g.method.name = "faceted";
  g.method.parameters = {{"facets", std::uint64_t{16}}, {"side", std::string("outer")}};
  cell(g, A, CellStatus::interior);
  cell(g, B, CellStatus::touching);
  cell(g, D, CellStatus::interior);
  cell(g, E, CellStatus::interior);
  cell(g, F, CellStatus::interior);
  for (const Combo& end : {B, D, E, F}) link(g, A, end, CellStatus::interior);
  link(g, B, C, CellStatus::interior);
  return g;
}

TEST(GraphComparison, HandMadeCounts) {
  const GraphComparison c = compare_graphs(reference(), other());
  // Cells: reference interior {A, B, C}; other interior {A, D, E, F}. Found A; missing B (touching in the
  // other) and C (not listed); spurious D (empty in the reference) and E (touching there); F unconfirmed.
  EXPECT_EQ(c.cells, (ElementCounts{3, 4, 1, 2, 2, 1}));
  EXPECT_EQ(precision(c.cells), 1.0 / 3.0);
  EXPECT_EQ(recall(c.cells), 1.0 / 3.0);
  // Links: reference interior {AB, AC}; other interior {AB, AD, AE, AF, BC}. Found AB; missing AC; spurious
  // BC (listed empty), AD and AE (not listed, but D is empty and E touching in the reference, so neither
  // link can have interior); AF unconfirmed (the reference knows nothing of F).
  EXPECT_EQ(c.links, (ElementCounts{2, 5, 1, 1, 3, 1}));
  EXPECT_EQ(precision(c.links), 1.0 / 4.0);
  EXPECT_EQ(recall(c.links), 1.0 / 2.0);
}

TEST(GraphComparison, SwappedRolesSwapMissingAndJudgedClaims) {
  // With the other graph as reference, the old reference's A, B, C: A found, B spurious (touching in the
  // new reference), C unconfirmed (not listed there); missing D, E, F.
  const GraphComparison c = compare_graphs(other(), reference());
  EXPECT_EQ(c.cells, (ElementCounts{4, 3, 1, 3, 1, 1}));
  // Links AB found; AC unconfirmed (C unknown to the new reference, A interior); missing AD, AE, AF, BC.
  EXPECT_EQ(c.links, (ElementCounts{5, 2, 1, 4, 0, 1}));
  EXPECT_EQ(precision(c.links), 1.0);
  EXPECT_EQ(recall(c.links), 1.0 / 5.0);
}

TEST(GraphComparison, AGraphAgainstItselfIsPerfect) {
  const GraphComparison c = compare_graphs(reference(), reference());
  EXPECT_EQ(c.cells, (ElementCounts{3, 3, 3, 0, 0, 0}));
  EXPECT_EQ(c.links, (ElementCounts{2, 2, 2, 0, 0, 0}));
}

TEST(GraphComparison, NothingToJudgeHasNoRatio) {
  SwitchingGraph empty = base();
  const GraphComparison c = compare_graphs(empty, empty);
  EXPECT_FALSE(precision(c.cells).has_value());
  EXPECT_FALSE(recall(c.links).has_value());
}

std::string refusal(const SwitchingGraph& other) {
  try {
    require_comparable(reference(), "ref.json", other, "other.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GraphComparison, RefusesAnotherObjectFrictionOrComboList) {
  SwitchingGraph g = other();
  EXPECT_EQ(refusal(g), "");
  g.object.path = "elsewhere/object.off";  // the path may differ
  EXPECT_EQ(refusal(g), "");
  g.object.hash = "fedcba9876543210";
  EXPECT_EQ(refusal(g), "other.json: cannot compare with ref.json: another object (6 faces, hash fedcba9876543210 "
                        "against 6 faces, hash 0123456789abcdef)");
  g = other();
  g.mu = Rational(1, 10);
  EXPECT_EQ(refusal(g), "other.json: cannot compare with ref.json: another friction (mu = 1/10 against mu = 1/5)");
  g = other();
  g.combos.pop_back();
  EXPECT_EQ(refusal(g), "other.json: cannot compare with ref.json: the combos differ (5 against 6)");
}

TEST(GraphComparison, DescribesMethods) {
  EXPECT_EQ(describe_method(other().method), "faceted m=16 outer");
  MethodInfo sampling{"sampling", {{"samples", std::uint64_t{1000}}, {"seed", std::uint64_t{3}}}};
  EXPECT_EQ(describe_method(sampling), "sampling N=1000 seed 3");
  EXPECT_EQ(describe_method(reference().method), "exact");
}

}  // namespace
