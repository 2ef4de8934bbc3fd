// Start validation and the plan verifier on constructed cases whose answers are known analytically: the
// regular octahedron |x| + |y| + |z| <= 1, and corrupted copies of a plan the verifier accepts.
#include "graph/plan/grasp_validity.h"
#include "graph/plan/plan_search.h"
#include "graph/plan/plan_verifier.h"
#include "tests/support/plan_support.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

namespace regrasp {
namespace {

using testing::source_path;

Polyhedron octahedron() { return read_polyhedron(source_path("data/objects/octahedron.off")); }

// The face with inward normal direction -(a, b, c) (outward (a, b, c)).
std::size_t face_with_outward(const Polyhedron& p, int a, int b, int c) {
  for (std::size_t f = 0; f < p.faces.size(); ++f)
    if (p.faces[f].normal == Vec3q{-a, -b, -c}) return f;
  ADD_FAILURE() << "no face with outward normal " << a << b << c;
  return 0;
}

// The alternate faces of the octahedron: inward normals tetrahedral, facet distance 1/3 > sin(theta).
std::array<std::size_t, 4> tetrahedral_faces(const Polyhedron& p) {
  return {face_with_outward(p, 1, 1, 1), face_with_outward(p, 1, -1, -1), face_with_outward(p, -1, 1, -1),
          face_with_outward(p, -1, -1, 1)};
}

Vec3q centroid(const Polyhedron& p, std::size_t f) {
  Vec3q s{0, 0, 0};
  for (std::size_t v : p.faces[f].vertices) s = s + p.vertices[v];
  return Rational(1, p.faces[f].vertices.size()) * s;
}

std::array<FingerContact, 4> centroid_contacts(const Polyhedron& p) {
  std::array<FingerContact, 4> c;
  const auto faces = tetrahedral_faces(p);
  for (std::size_t i = 0; i < 4; ++i) c[i] = {faces[i], centroid(p, faces[i])};
  return c;
}

// The four normal lines through the centroids meet at the origin, on every cone's axis: valid.
TEST(GraspValidity, CentroidsOfAlternateFacesAreConcurrent) {
  const Polyhedron p = octahedron();
  const GraspValidity c = check_grasp(p, Rational(1, 5), centroid_contacts(p), {Vec3q{0, 0, 0}});
  ASSERT_EQ(c.defect, GraspDefect::none) << c.message;
  EXPECT_EQ(*c.x0, (Vec3q{0, 0, 0}));
  // Without the candidate, the LP finds some concurrency point strictly inside all four cones.
  const GraspValidity lp = check_grasp(p, Rational(1, 5), centroid_contacts(p));
  ASSERT_EQ(lp.defect, GraspDefect::none) << lp.message;
}

TEST(GraspValidity, ContactOffItsFace) {
  const Polyhedron p = octahedron();
  auto contacts = centroid_contacts(p);
  contacts[2].point = contacts[2].point + Vec3q{0, 0, Rational(1, 100)};  // off the face's plane
  EXPECT_EQ(check_grasp(p, Rational(1, 5), contacts).defect, GraspDefect::contact_outside_face);
  contacts = centroid_contacts(p);
  // On the plane but beyond a corner: v + (v - centroid) is outside the convex polygon.
  const Vec3q v = face_vertex(p, contacts[1].face, 0);
  contacts[1].point = v + (v - contacts[1].point);
  const GraspValidity c = check_grasp(p, Rational(1, 5), contacts);
  EXPECT_EQ(c.defect, GraspDefect::contact_outside_face);
  EXPECT_NE(c.message.find("contact 2"), std::string::npos) << c.message;
}

TEST(GraspValidity, RepeatedFaceAndNotThetaSpanning) {
  const Polyhedron p = octahedron();
  auto contacts = centroid_contacts(p);
  contacts[3] = contacts[0];
  EXPECT_EQ(check_grasp(p, Rational(1, 5), contacts).defect, GraspDefect::repeated_face);
  contacts[3] = {face_with_outward(p, 1, 1, -1), centroid(p, face_with_outward(p, 1, 1, -1))};
  // Inward normals -(1,1,1), -(1,-1,-1), -(-1,1,-1), -(1,1,-1): with u = (1, 1, 0), u·n = -2, 0, 0, -2 <= 0,
  // so they lie in a closed half-space and cannot even positively span.
  EXPECT_EQ(check_grasp(p, Rational(1, 5), contacts).defect, GraspDefect::not_theta_spanning);
}

// mu = 1/100, contacts at the centroids except contact 1 at the corner (1, 0, 0) of its face. A point x in
// cones 2-4 is within mu (1/sqrt3 + r) of each of their axes, lines through the origin O along tetrahedral
// unit directions u_i; for r = |x - O| the farthest of the three axes is at distance >= sqrt(5/9) r (the
// squares (x·u_i)^2 of the three sum to x^T (4/3 I - u_1 u_1^T) x <= 4/3 r^2, so the smallest is <= 4/9 r^2).
// So r <= mu / sqrt3 / (sqrt(5/9) - mu) < 0.008. Cone 1 needs x within mu (1/sqrt3 + r) < 0.006 of the
// normal line through (1, 0, 0), which passes at distance sqrt(2/3) > 0.81 from O: no concurrency point.
TEST(GraspValidity, NoConcurrencyPoint) {
  const Polyhedron p = octahedron();
  auto contacts = centroid_contacts(p);
  contacts[0].point = Vec3q{1, 0, 0};
  const GraspValidity c = check_grasp(p, Rational(1, 100), contacts);
  EXPECT_EQ(c.defect, GraspDefect::no_concurrency_point) << c.message;
}

// ---- the verifier on corrupted copies of a good plan

class CorruptedPlan : public ::testing::Test {
 protected:
  void SetUp() override {
    plan_with({});
    ASSERT_TRUE(verify_plan(object_.polyhedron, plan_).ok());
  }
  // The plan on paper-b-24 between two fixed combos.
  void plan_with(const PlanOptions& options) {
    object_ = testing::planned_object(source_path("data/objects/paper-b-24.off"), Rational(1, 5), 20000);
    PlanRoadmap roadmap(object_.polyhedron, object_.graph);
    GraspSpec start, goal;
    start.combo = Combo{0, 7, 16, 22};
    goal.combo = Combo{0, 11, 16, 21};
    plan_ = roadmap.plan(start, goal, options);
  }
  // The first slide's index, and the first pair of consecutive slides of different fingers.
  std::size_t slide_after(std::size_t k) const {
    while (k < plan_.moves.size() && plan_.moves[k].kind != MoveKind::slide) ++k;
    return k;
  }
  bool has_error(const PlanVerdict& v, const std::string& text) const {
    for (const std::string& e : v.errors)
      if (e.find(text) != std::string::npos) return true;
    return false;
  }
  testing::PlannedObject object_;
  Plan plan_;
};

TEST_F(CorruptedPlan, ContactMovedOffItsRegion) {
  // Move a grasp finger of a state to the corner of its face farthest from x0's region: the SPEC test
  // |v - x0|^2 |N|^2 > (1 + mu^2) ((x0 - v)·N)^2 says that corner is outside R(x0).
  const std::size_t k = plan_.states.size() / 2;
  HandState& s = plan_.states[k];
  const std::size_t finger = s.in_use[0];
  const std::size_t face = s.fingers[finger]->face;
  const Vec3q& n = object_.polyhedron.faces[face].normal;
  bool moved = false;
  for (std::size_t v : object_.polyhedron.faces[face].vertices) {
    const Vec3q& corner = object_.polyhedron.vertices[v];
    const Vec3q d = s.x0 - corner;
    if (squared_length(d) * squared_length(n) > (1 + plan_.mu * plan_.mu) * dot(d, n) * dot(d, n)) {
      s.fingers[finger]->point = corner;
      moved = true;
      break;
    }
  }
  ASSERT_TRUE(moved) << "every corner of the face is in R(x0)";
  const PlanVerdict v = verify_plan(object_.polyhedron, plan_);
  EXPECT_FALSE(v.ok());
  EXPECT_TRUE(has_error(v, "state " + std::to_string(k) + ": finger " + std::to_string(finger + 1) + " on F" +
                               std::to_string(face) + ": contact outside its independent contact region R(x0)"))
      << v.errors.front();
}

TEST_F(CorruptedPlan, TwoFingersInOneMove) {
  // Drop the state between two slides of different fingers: the remaining move changes both.
  std::size_t k = slide_after(0);
  while (k + 1 < plan_.moves.size() &&
         !(plan_.moves[k].kind == MoveKind::slide && plan_.moves[k + 1].kind == MoveKind::slide &&
           plan_.moves[k].finger != plan_.moves[k + 1].finger))
    ++k;
  ASSERT_LT(k + 1, plan_.moves.size()) << "no two consecutive slides of different fingers";
  const std::size_t a = plan_.moves[k].finger, b = plan_.moves[k + 1].finger;
  plan_.states.erase(plan_.states.begin() + static_cast<std::ptrdiff_t>(k) + 1);
  plan_.moves.erase(plan_.moves.begin() + static_cast<std::ptrdiff_t>(k) + 1);
  const PlanVerdict v = verify_plan(object_.polyhedron, plan_);
  EXPECT_FALSE(v.ok());
  const std::string pair = std::to_string(std::min(a, b) + 1) + " and " + std::to_string(std::max(a, b) + 1);
  EXPECT_TRUE(has_error(v, "move " + std::to_string(k) + " (slide finger " + std::to_string(a + 1) +
                               "): changes fingers " + pair + " (one finger per move)"))
      << v.errors.front();
}

TEST_F(CorruptedPlan, ContactOffItsFaceAndSlideLeavingTheRegion) {
  Plan off = plan_;
  // Off the plane whatever the face: moved along the face's normal.
  const std::size_t face = off.states[0].fingers[0]->face;
  off.states[0].fingers[0]->point = off.states[0].fingers[0]->point + Rational(1, 1000) * object_.polyhedron.faces[face].normal;
  EXPECT_TRUE(has_error(verify_plan(object_.polyhedron, off), "state 0: finger 1 on F" + std::to_string(face) + ": contact not on its face"));
  // A slide whose fixed x0 is moved far away: its ends leave R(x0).
  const std::size_t k = slide_after(0);
  ASSERT_LT(k, plan_.moves.size());
  Plan far = plan_;
  far.moves[k].x0 = *far.moves[k].x0 + Vec3q{100, 0, 0};
  EXPECT_TRUE(has_error(verify_plan(object_.polyhedron, far), "move " + std::to_string(k) + " (slide"));
}

TEST_F(CorruptedPlan, AnotherObjectIsRejected) {
  const Polyhedron other = octahedron();
  EXPECT_FALSE(verify_plan(other, plan_, VerifyOptions{8, false}).ok());
}

// ---- switchings within a region (PlanOptions::align_by): a place onto a face the grasp already holds, then
// the lift that hands the face to the placed finger. The plan is cut after the first such pair (moves k, k+1).

class InRegionPlan : public CorruptedPlan {
 protected:
  void SetUp() override {
    plan_with(PlanOptions{false, AlignBy::switch_in_region});
    for (k_ = 0; k_ + 1 < plan_.moves.size(); ++k_)
      if (plan_.moves[k_].kind == MoveKind::place && plan_.moves[k_ + 1].face == plan_.moves[k_].face) break;
    ASSERT_LT(k_ + 1, plan_.moves.size()) << "no switching within a region";
    plan_.states.resize(k_ + 3);
    plan_.moves.resize(k_ + 2);
    placed_ = plan_.moves[k_].finger;
    lifted_ = plan_.moves[k_ + 1].finger;
    face_ = plan_.moves[k_].face;
  }
  // Puts the placed finger at `p` wherever the cut plan has it.
  void move_placed_point(const Vec3q& p) {
    plan_.moves[k_].to = p;
    plan_.states[k_ + 1].fingers[placed_]->point = p;
    plan_.states[k_ + 2].fingers[placed_]->point = p;
  }
  std::string state(std::size_t k) const { return "state " + std::to_string(k) + ": "; }
  std::string finger(std::size_t f) const { return "finger " + std::to_string(f + 1); }
  std::size_t k_ = 0, placed_ = 0, lifted_ = 0, face_ = 0;
};

TEST_F(InRegionPlan, IsAccepted) {
  ASSERT_EQ(plan_.states[k_ + 1].fingers[lifted_]->face, face_);  // two fingers on the face between the moves
  const PlanVerdict v = verify_plan(object_.polyhedron, plan_);
  ASSERT_TRUE(v.ok()) << v.errors.front();
  for (const StateVerdict& s : v.states) EXPECT_TRUE(s.proposition1);
}

TEST_F(InRegionPlan, PlacedOutsideTheRegion) {
  // A corner of the face outside R(x0) by the SPEC test: the placed finger is not in the grasp until the
  // lift, so the state after the lift is the one rejected.
  const Vec3q& x0 = plan_.states[k_ + 1].x0;
  const Vec3q& n = object_.polyhedron.faces[face_].normal;
  std::optional<Vec3q> outside;
  for (std::size_t v : object_.polyhedron.faces[face_].vertices) {
    const Vec3q d = x0 - object_.polyhedron.vertices[v];
    if (squared_length(d) * squared_length(n) > (1 + plan_.mu * plan_.mu) * dot(d, n) * dot(d, n))
      outside = object_.polyhedron.vertices[v];
  }
  ASSERT_TRUE(outside) << "every corner of the face is in R(x0)";
  move_placed_point(*outside);
  const PlanVerdict v = verify_plan(object_.polyhedron, plan_);
  EXPECT_TRUE(has_error(v, state(k_ + 2) + finger(placed_) + " on F" + std::to_string(face_) +
                               ": contact outside its independent contact region R(x0)"))
      << (v.ok() ? "accepted" : v.errors.front());
  EXPECT_FALSE(has_error(v, state(k_ + 1)));
}

TEST_F(InRegionPlan, PlacedOffTheFace) {
  move_placed_point(*plan_.moves[k_].to + Rational(1, 1000) * object_.polyhedron.faces[face_].normal);
  EXPECT_TRUE(has_error(verify_plan(object_.polyhedron, plan_),
                        state(k_ + 1) + finger(placed_) + " on F" + std::to_string(face_) + ": contact not on its face"));
}

TEST_F(InRegionPlan, LiftedFingerLeftInTheGrasp) {
  plan_.states[k_ + 2].in_use = plan_.states[k_ + 1].in_use;
  EXPECT_TRUE(has_error(verify_plan(object_.polyhedron, plan_), state(k_ + 2) + finger(lifted_) + " is in the grasp but free"));
}

TEST_F(InRegionPlan, AnotherGraspFingerLifted) {
  // The placed finger joins the grasp but a finger on another face is lifted: two grasp fingers on the face.
  HandState s = plan_.states[k_ + 1];
  const std::size_t other = s.in_use[0] == lifted_ ? s.in_use[1] : s.in_use[0];
  const FingerContact gone = *s.fingers[other];
  s.fingers[other].reset();
  std::replace(s.in_use.begin(), s.in_use.end(), other, placed_);
  plan_.states[k_ + 2] = s;
  plan_.moves[k_ + 1] = Move{MoveKind::lift, other, gone.face, gone.point, std::nullopt, std::nullopt};
  const PlanVerdict v = verify_plan(object_.polyhedron, plan_);
  EXPECT_TRUE(has_error(v, state(k_ + 2) + "two fingers of the grasp on F" + std::to_string(face_)))
      << (v.ok() ? "accepted" : v.errors.front());
}

TEST_F(InRegionPlan, PlaceAndLiftAsOneMove) {
  plan_.states.erase(plan_.states.begin() + static_cast<std::ptrdiff_t>(k_) + 1);
  plan_.moves.erase(plan_.moves.begin() + static_cast<std::ptrdiff_t>(k_) + 1);
  const std::string pair =
      std::to_string(std::min(placed_, lifted_) + 1) + " and " + std::to_string(std::max(placed_, lifted_) + 1);
  EXPECT_TRUE(has_error(verify_plan(object_.polyhedron, plan_),
                        "move " + std::to_string(k_) + " (place " + finger(placed_) + "): changes fingers " + pair));
}

}  // namespace
}  // namespace regrasp
