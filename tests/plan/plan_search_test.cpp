// Regrasp plans on every bundled object: random reachable start/goal pairs give plans that the independent
// verifier accepts; the plan starts at the start grasp and ends at the goal; the JSON round-trips; the two
// objectives order as they must.
#include "graph/plan/plan_json.h"
#include "graph/plan/plan_search.h"
#include "graph/plan/plan_verifier.h"
#include "tests/support/plan_support.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <sstream>

namespace regrasp {
namespace {

using testing::planned_object;
using testing::source_path;

struct ObjectCase {
  std::string file;
  std::uint64_t samples;
  std::size_t faces;  // 0: all combos; else the combos of the first `faces` faces (see papers/plans.md §7)
};

std::ostream& operator<<(std::ostream& out, const ObjectCase& c) { return out << c.file; }

// The points of each cell the roadmap knows: its witness and the witnesses of its links.
std::map<Combo, std::vector<Vec3q>> cell_points(const SwitchingGraph& g) {
  std::map<Combo, std::vector<Vec3q>> points;
  for (const auto& [combo, cell] : g.cells)
    if (cell.status == CellStatus::interior && cell.witness) points[combo].push_back(*cell.witness);
  for (const auto& [key, link] : g.links)
    if (link.status == CellStatus::interior && link.witness) {
      points[key.first].push_back(*link.witness);
      points[key.second].push_back(*link.witness);
    }
  return points;
}

std::string combo_text(const Combo& c) {
  return "{" + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) + "," +
         std::to_string(c[3]) + "}";
}

class PlansOnObject : public ::testing::TestWithParam<ObjectCase> {};

TEST_P(PlansOnObject, RandomReachablePairsPassVerifyPlan) {
  const ObjectCase& c = GetParam();
  const Rational mu(1, 5);
  const testing::PlannedObject object = planned_object(source_path("data/objects/" + c.file), mu, c.samples, c.faces);
  const Polyhedron& p = object.polyhedron;
  PlanRoadmap roadmap(p, object.graph);
  const auto points = cell_points(object.graph);
  ASSERT_FALSE(points.empty()) << "no interior cell found";
  std::vector<Combo> cells;
  for (const auto& entry : points) cells.push_back(entry.first);

  std::mt19937_64 rng(2024);
  auto pick = [&rng](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  // Every pair in one component of the cell graph must plan: no failure is skipped (papers/plans.md §7 says
  // why the graph component is the true reachability on these objects).
  std::size_t planned = 0, attempts = 0;
  while (planned < 20 && attempts < 400) {
    ++attempts;
    const Combo start_cell = cells[pick(cells.size())];
    std::vector<Combo> same_component;
    for (const Combo& g : cells)
      if (roadmap.component(g) == roadmap.component(start_cell)) same_component.push_back(g);
    const Combo goal_cell = same_component[pick(same_component.size())];
    // Starts and goals alternate between combos (automatic placement) and four contacts near a known point.
    auto grasp = [&](const Combo& cell, bool as_contacts) {
      GraspSpec spec;
      if (!as_contacts) {
        spec.combo = cell;
        return spec;
      }
      const auto& known = points.at(cell);
      const Vec3q x = testing::nearby_point(p, mu, cell, known[pick(known.size())], rng);
      auto contacts = testing::contacts_at(p, mu, cell, x);
      std::shuffle(contacts.begin(), contacts.end(), rng);
      spec.contacts = contacts;
      return spec;
    };
    const GraspSpec start = grasp(start_cell, attempts % 2 == 0);
    const GraspSpec goal = grasp(goal_cell, attempts % 3 == 0);
    if (goal.combo && start_cell == goal_cell && start.combo) continue;  // nothing to do
    SCOPED_TRACE("attempt " + std::to_string(attempts));
    Plan plan;
    try {
      plan = roadmap.plan(start, goal);
    } catch (const PlanFailure& failure) {
      FAIL() << combo_text(start_cell) << " -> " << combo_text(goal_cell) << ": " << failure.what();
    }
    const PlanVerdict verdict = verify_plan(p, plan, VerifyOptions{8, planned == 0});
    ASSERT_TRUE(verdict.ok()) << verdict.errors.front();
    if (planned == 0) {
      for (const StateVerdict& s : verdict.states) EXPECT_TRUE(s.proposition1);
    }
    // The plan starts at the start grasp and ends at the goal.
    if (start.contacts) {
      for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(*plan.states.front().fingers[i], (*start.contacts)[i]);
    }
    EXPECT_EQ(grasp_faces(plan.states.front()), start_cell);
    EXPECT_EQ(grasp_faces(plan.states.back()), goal_cell);
    if (goal.contacts) {
      const HandState& last = plan.states.back();
      for (const FingerContact& g : *goal.contacts) {
        bool found = false;
        for (std::size_t f : last.in_use) found = found || *last.fingers[f] == g;
        EXPECT_TRUE(found) << "goal contact on F" << g.face << " not reached";
      }
    }
    std::stringstream file;
    write_plan(file, plan);
    EXPECT_EQ(read_plan(file, "round trip"), plan);
    ++planned;
  }
  EXPECT_EQ(planned, 20u) << attempts << " attempts";
}

INSTANTIATE_TEST_SUITE_P(
    Bundled, PlansOnObject,
    ::testing::Values(ObjectCase{"cuboctahedron.off", 20000, 0}, ObjectCase{"octahedron.off", 20000, 0},
                      ObjectCase{"paper-a-14.off", 20000, 0}, ObjectCase{"paper-b-24.off", 20000, 0},
                      ObjectCase{"paper-c-40.off", 20000, 0}, ObjectCase{"paper-d-42.off", 20000, 0},
                      ObjectCase{"random-20.off", 20000, 0}, ObjectCase{"random-42.off", 20000, 0},
                      ObjectCase{"random-80.off", 5000, 0}, ObjectCase{"random-160.off", 1000, 0},
                      ObjectCase{"random-400.off", 20000, 48}, ObjectCase{"rhombic-dodecahedron.off", 20000, 0},
                      ObjectCase{"tetrahedron.off", 20000, 0}, ObjectCase{"truncated-octahedron.off", 20000, 0},
                      ObjectCase{"truncated-tetrahedron.off", 20000, 0}),
    [](const auto& info) {
      std::string name = info.param.file.substr(0, info.param.file.find('.'));
      for (char& ch : name)
        if (ch == '-') ch = '_';
      return name;
    });

// The cube has no combo at mu = 1/5 (any four of its six axis normals leave out a closed half-space: e.g.
// +-x, +-y lie in z = 0), so it has no grasp to plan from.
TEST(Plan, CubeHasNoGrasp) {
  const Rational mu(1, 5);
  const testing::PlannedObject cube = planned_object(source_path("data/objects/cube.off"), mu, 2000);
  PlanRoadmap roadmap(cube.polyhedron, cube.graph);
  EXPECT_TRUE(roadmap.cells().empty());
  GraspSpec start, goal;
  start.combo = Combo{0, 1, 2, 3};
  goal.combo = Combo{0, 1, 2, 4};
  try {
    roadmap.plan(start, goal);
    FAIL() << "planned on the cube";
  } catch (const PlanFailure& f) {
    EXPECT_EQ(f.kind, PlanFailure::Kind::invalid_start);
    EXPECT_EQ(f.defect, GraspDefect::not_theta_spanning);
  }
}

// Fewest moves and fewest switchings order the way their definitions say, on the same pairs.
TEST(Plan, ObjectivesOrder) {
  const Rational mu(1, 5);
  const testing::PlannedObject object = planned_object(source_path("data/objects/random-42.off"), mu, 20000);
  PlanRoadmap roadmap(object.polyhedron, object.graph);
  std::mt19937_64 rng(5);
  const auto& cells = roadmap.cells();
  std::size_t compared = 0;
  for (int k = 0; k < 200 && compared < 15; ++k) {
    GraspSpec start, goal;
    start.combo = cells[rng() % cells.size()];
    goal.combo = cells[rng() % cells.size()];
    if (start.combo == goal.combo || roadmap.component(*start.combo) != roadmap.component(*goal.combo)) continue;
    try {
      const Plan moves = roadmap.plan(start, goal);
      const Plan switchings = roadmap.plan(start, goal, PlanOptions{true});
      SCOPED_TRACE("pair " + std::to_string(k));
      EXPECT_LE(moves.moves.size(), switchings.moves.size());
      EXPECT_LE(switchings.cells.size(), moves.cells.size());
      EXPECT_TRUE(verify_plan(object.polyhedron, switchings, VerifyOptions{8, false}).ok());
      ++compared;
    } catch (const PlanFailure&) {
    }
  }
  EXPECT_GE(compared, 10u);
}

// A goal in another component of the switching graph is reported with both components.
TEST(Plan, UnreachableGoalNamesComponents) {
  const Rational mu(1, 5);
  const testing::PlannedObject object = planned_object(source_path("data/objects/rhombic-dodecahedron.off"), mu, 20000);
  ASSERT_TRUE(object.graph.links.empty());  // six cells, no link: six components
  PlanRoadmap roadmap(object.polyhedron, object.graph);
  ASSERT_GE(roadmap.cells().size(), 2u);
  GraspSpec start, goal;
  start.combo = roadmap.cells()[0];
  goal.combo = roadmap.cells()[1];
  try {
    roadmap.plan(start, goal);
    FAIL() << "planned between two cells without a link";
  } catch (const PlanFailure& f) {
    EXPECT_EQ(f.kind, PlanFailure::Kind::unreachable);
    ASSERT_TRUE(f.start_component && f.goal_component);
    EXPECT_NE(*f.start_component, *f.goal_component);
    EXPECT_NE(std::string(f.what()).find("component"), std::string::npos) << f.what();
  }
}

}  // namespace
}  // namespace regrasp
