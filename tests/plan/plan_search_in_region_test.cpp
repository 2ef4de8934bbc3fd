// Plans aligned by switchings within a region (PlanOptions::align_by, papers/plans.md §3a) on bundled
// objects, combo and contact starts and goals: the independent verifier accepts them; they have no slide at
// all; every place is followed by its lift, and a pair on one face keeps the grasp's faces and holds x0; and
// the search counts two moves per repositioning: against the slide plan of the same query, each
// objective's optimum bounds the other's.
#include "graph/plan/plan_search.h"
#include "graph/plan/plan_verifier.h"
#include "tests/support/plan_support.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <random>

namespace regrasp {
namespace {

using testing::source_path;

struct ObjectCase {
  std::string file;
  std::uint64_t samples;
};

std::ostream& operator<<(std::ostream& out, const ObjectCase& c) { return out << c.file; }

std::size_t touching(const HandState& s) {
  return static_cast<std::size_t>(std::count_if(s.fingers.begin(), s.fingers.end(), [](const auto& f) { return f.has_value(); }));
}

// The gait's shape: four fingers touch in every state but the one between a place and its lift (five); a
// pair on one face (a switching within a region) keeps the grasp's faces and holds x0 from the place to the
// lift (x0 may jump at the place, as at a slide: the grasp before is valid at both), the lifted finger was in
// the grasp and the placed one replaces it.
void expect_gait(const Plan& plan) {
  for (std::size_t k = 0; k < plan.states.size(); ++k) {
    const bool after_place = k > 0 && plan.moves[k - 1].kind == MoveKind::place;
    EXPECT_EQ(touching(plan.states[k]), after_place ? 5u : 4u) << "state " << k;
  }
  for (std::size_t k = 0; k < plan.moves.size(); ++k) {
    const Move& place = plan.moves[k];
    if (place.kind != MoveKind::place) continue;
    ASSERT_LT(k + 1, plan.moves.size()) << "a place ends the plan";
    const Move& lift = plan.moves[k + 1];
    ASSERT_EQ(lift.kind, MoveKind::lift) << "move " << k + 1;
    if (lift.face != place.face) continue;  // a switching between cells
    const HandState& before = plan.states[k];
    const HandState& after = plan.states[k + 2];
    EXPECT_EQ(grasp_faces(before), grasp_faces(after)) << "move " << k;
    EXPECT_EQ(plan.states[k + 1].x0, after.x0) << "move " << k;
    EXPECT_NE(std::find(before.in_use.begin(), before.in_use.end(), lift.finger), before.in_use.end());
    EXPECT_NE(std::find(after.in_use.begin(), after.in_use.end(), place.finger), after.in_use.end());
  }
}

class InRegionPlans : public ::testing::TestWithParam<ObjectCase> {};

TEST_P(InRegionPlans, VerifiedWithoutSlidesAndCountedAsTwoMoves) {
  const Rational mu(1, 5);
  const testing::PlannedObject object =
      testing::planned_object(source_path("data/objects/" + GetParam().file), mu, GetParam().samples);
  PlanRoadmap roadmap(object.polyhedron, object.graph);
  const auto& cells = roadmap.cells();
  ASSERT_FALSE(cells.empty());
  std::mt19937_64 rng(11);
  std::size_t planned = 0, in_region = 0;
  for (int attempt = 0; attempt < 200 && planned < 8; ++attempt) {
    GraspSpec start, goal;
    start.combo = cells[rng() % cells.size()];
    goal.combo = cells[rng() % cells.size()];
    if (start.combo == goal.combo || roadmap.component(*start.combo) != roadmap.component(*goal.combo)) continue;
    // Every other start and every third goal are four contacts near the cell witness: repositionings at the
    // ends, outside the search.
    auto as_contacts = [&](GraspSpec& spec) {
      const Combo cell = *spec.combo;
      const Vec3q x = testing::nearby_point(object.polyhedron, mu, cell, *find_cell(object.graph, cell)->witness, rng);
      spec.combo.reset();
      spec.contacts = testing::contacts_at(object.polyhedron, mu, cell, x);
    };
    if (attempt % 2 == 1) as_contacts(start);
    if (attempt % 3 == 0) as_contacts(goal);
    SCOPED_TRACE("attempt " + std::to_string(attempt));
    Plan slid, switched;
    try {
      slid = roadmap.plan(start, goal);
    } catch (const PlanFailure& failure) {
      ASSERT_EQ(failure.kind, PlanFailure::Kind::unreachable) << failure.what();
      continue;
    }
    switched = roadmap.plan(start, goal, PlanOptions{false, AlignBy::switch_in_region});
    const PlanVerdict verdict = verify_plan(object.polyhedron, switched, VerifyOptions{8, false});
    ASSERT_TRUE(verdict.ok()) << verdict.errors.front();
    EXPECT_EQ(count_moves(switched, MoveKind::slide), 0u);
    expect_gait(switched);
    const HandState& last = switched.states.back();
    if (goal.contacts)
      for (const FingerContact& g : *goal.contacts)
        EXPECT_TRUE(std::any_of(last.in_use.begin(), last.in_use.end(), [&](std::size_t f) { return *last.fingers[f] == g; }))
            << "goal contact on F" << g.face << " not reached";
    const std::size_t r = count_in_region_switchings(switched);
    EXPECT_EQ(count_moves(switched, MoveKind::lift), r + switched.cells.size() - 1);
    // Path P: S(P) repositionings, W(P) switchings between cells, F fixed repositionings at the ends. Slide
    // plans cost S + 2W + F, switch plans 2S + 2W + 2F; each optimum is at most the other's path's cost.
    const std::size_t slides = count_moves(slid, MoveKind::slide);
    EXPECT_LE(switched.moves.size(), 2 * slides + 2 * (slid.cells.size() - 1));
    EXPECT_LE(slid.moves.size(), r + 2 * (switched.cells.size() - 1));
    in_region += r;
    ++planned;
  }
  EXPECT_EQ(planned, 8u);
  EXPECT_GT(in_region, 0u) << "no plan needed a repositioning";
}

INSTANTIATE_TEST_SUITE_P(Bundled, InRegionPlans,
                         ::testing::Values(ObjectCase{"cuboctahedron.off", 20000}, ObjectCase{"paper-b-24.off", 20000},
                                           ObjectCase{"paper-d-42.off", 20000}, ObjectCase{"random-20.off", 20000},
                                           ObjectCase{"random-42.off", 20000},
                                           ObjectCase{"truncated-octahedron.off", 20000}),
                         [](const auto& info) {
                           std::string name = info.param.file.substr(0, info.param.file.find('.'));
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace regrasp
