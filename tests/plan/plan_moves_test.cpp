// Alignment across the pieces of one cell (papers/plans.md §3): a steep segment through a face polygon
// aligns in one step at the crossing point, a flat one cannot; a cell witness on a face plane is nudged into
// both pieces; and on the exact graph of paper-d-42 every pair of cells that a same-piece roadmap cannot
// join plans through a face polygon, verified independently.
#include "core/combos.h"
#include "core/contact_region.h"
#include "core/geometry_hash.h"
#include "core/read_polyhedron.h"
#include "graph/exact_builder.h"
#include "graph/plan/plan_search.h"
#include "graph/plan/plan_verifier.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <map>
#include <numeric>

namespace regrasp {
namespace {

using testing::source_path;

const Rational kMu(1, 5);

Rational height(const Polyhedron& p, std::size_t face, const Vec3q& x) {
  return dot(x - face_vertex(p, face, 0), p.faces[face].normal);
}

// Bit j: x below the combo's j-th face. Computed from the plain height, independently of the roadmap.
unsigned signs(const Polyhedron& p, const Combo& c, const Vec3q& x) {
  unsigned s = 0;
  for (std::size_t j = 0; j < 4; ++j) s |= (sgn(height(p, c[j], x)) < 0 ? 1u : 0u) << j;
  return s;
}

struct Tetrahedron {
  Polyhedron p = read_polyhedron(source_path("data/objects/tetrahedron.off"));
  std::vector<UnionVolume> u;
  Combo combo{0, 1, 2, 3};
  Vec3q centroid;  // of F_0: on its plane, in its open polygon
  Tetrahedron() {
    for (std::size_t f = 0; f < 4; ++f) u.emplace_back(p, f, kMu);
    centroid = Rational(1, 3) * (face_vertex(p, 0, 0) + face_vertex(p, 0, 1) + face_vertex(p, 0, 2));
  }
  GraspVolumes volumes() const { return {&u[0], &u[1], &u[2], &u[3]}; }
  ObjectInfo info() const { return {"tetrahedron.off", 4, geometry_hash(p)}; }
};

// The plan of an alignment alone: fingers at c_i(a), x0 = a, then the slides.
Plan alignment_plan(const Tetrahedron& t, const Vec3q& a, const std::vector<Slide>& slides) {
  Plan plan;
  plan.object = t.info();
  plan.mu = kMu;
  plan.graph_method = "none";
  plan.cells = {t.combo};
  HandRecorder recorder(plan);
  const std::array<Vec3q, 4> c = nearest_contacts(t.volumes(), a);
  recorder.start({FingerContact{0, c[0]}, FingerContact{1, c[1]}, FingerContact{2, c[2]}, FingerContact{3, c[3]}}, a);
  for (const Slide& s : slides) recorder.slide(s.slot, s.to, s.x0);
  return plan;
}

// The segment a = x* + d/64, b = x* - 2d/64 (crossing the plane of F_0 at x*, one third of the way, a point
// dyadic halving never reaches), d = N_0 + lambda e with e along an edge: steep iff lambda^2 |e|^2 <= mu^2 |N|^2.
// A steep one aligns: x* itself is in R_0 of both ends. A flat one cannot: a step (a', b') across the plane
// needs a point p of F_0 with a' - p and p - b' in K_0, so a' - b' in K_0, which a flat direction is not.
TEST(CrossingAlignment, SteepSegmentAlignsAtTheCrossingPointFlatOneDoesNot) {
  const Tetrahedron t;
  const Vec3q n = t.p.faces[0].normal;
  const Vec3q e = face_vertex(t.p, 0, 1) - face_vertex(t.p, 0, 0);
  ASSERT_EQ(dot(n, e), 0);
  // ratio = lambda^2 |e|^2 / (mu^2 |N|^2): the tangent of the direction's angle to N over mu, squared.
  auto ratio_of = [&](const Rational& lambda) -> Rational { return lambda * lambda * squared_length(e) / (kMu * kMu * squared_length(n)); };
  for (const auto& [target, steep] : {std::pair{Rational(7, 10), true}, std::pair{Rational(3, 2), false}}) {
    Rational lambda(1, 256);
    for (int k = 2; k <= 4096; ++k)
      if (abs(ratio_of(Rational(k, 256)) - target) < abs(ratio_of(lambda) - target)) lambda = Rational(k, 256);
    const Rational ratio = ratio_of(lambda);
    SCOPED_TRACE("ratio " + to_string(ratio));
    if (steep) ASSERT_TRUE(ratio > Rational(4, 9) && ratio < 1);
    else ASSERT_GT(ratio, Rational(5, 4));
    const Vec3q d = n + lambda * e;
    const Vec3q a = t.centroid + Rational(1, 64) * d, b = t.centroid - Rational(2, 64) * d;
    ASSERT_EQ(signs(t.p, t.combo, a), 0u);
    ASSERT_EQ(signs(t.p, t.combo, b), 1u);
    for (std::size_t j = 0; j < 4; ++j) {
      ASSERT_EQ(t.u[j].locate(a), Location::inside);
      ASSERT_EQ(t.u[j].locate(b), Location::inside);
    }
    const auto slides = alignment_slides(t.volumes(), nearest_contacts(t.volumes(), a), a, b, 512);
    if (!steep) {
      EXPECT_FALSE(slides.has_value());
      continue;
    }
    ASSERT_TRUE(slides.has_value());
    const Vec3q crossing = a + Rational(1, 3) * (b - a);
    ASSERT_EQ(height(t.p, 0, crossing), 0);
    bool through_crossing = false;
    for (const Slide& s : *slides) through_crossing = through_crossing || (s.slot == 0 && s.to == crossing);
    EXPECT_TRUE(through_crossing);
    const Plan plan = alignment_plan(t, a, *slides);
    const PlanVerdict verdict = verify_plan(t.p, plan, VerifyOptions{8, false});
    EXPECT_TRUE(verdict.ok()) << verdict.errors.front();
    EXPECT_EQ(plan.states.back().x0, b);
  }
}

// A graph whose only node is a cell witness on the plane of F_0 (the centroid of F_0, strictly inside the
// other three union volumes): in no piece, so a roadmap of same-piece arcs leaves it alone and plans nothing
// from it. The roadmap nudges it into the pieces above and below F_0 and plans from it to grasps beside F_0.
TEST(CrossingAlignment, WitnessOnAFacePlaneIsJoinedToThePiecesBesideIt) {
  const Tetrahedron t;
  ASSERT_EQ(enumerate_combos(face_normals(t.p), kMu), std::vector<Combo>{t.combo});
  ASSERT_EQ(height(t.p, 0, t.centroid), 0);
  for (std::size_t j = 1; j < 4; ++j) {
    ASSERT_EQ(t.u[j].locate(t.centroid), Location::inside);
    ASSERT_GT(height(t.p, j, t.centroid), 0);
  }
  SwitchingGraph g;
  g.object = t.info();
  g.mu = kMu;
  g.method.name = "handmade";
  g.combos = {t.combo};
  Cell cell;
  cell.witness = t.centroid;
  g.cells[t.combo] = cell;
  PlanRoadmap roadmap(t.p, g);
  const Vec3q n = t.p.faces[0].normal;
  for (const Rational& step : {Rational(1, 32), Rational(-1, 32)}) {
    SCOPED_TRACE("goal x0 = centroid + " + to_string(step) + " N_0");
    const Vec3q y = t.centroid + step * n;
    GraspSpec start, goal;
    start.combo = t.combo;
    std::array<FingerContact, 4> contacts;
    for (std::size_t j = 0; j < 4; ++j) contacts[j] = {j, nearest_contact_point(t.u[j], y)};
    goal.contacts = contacts;
    const Plan plan = roadmap.plan(start, goal);
    const PlanVerdict verdict = verify_plan(t.p, plan, VerifyOptions{8, false});
    ASSERT_TRUE(verdict.ok()) << verdict.errors.front();
    EXPECT_EQ(plan.states.front().x0, t.centroid);
    for (const FingerContact& c : contacts) {
      bool found = false;
      for (std::size_t f : plan.states.back().in_use) found = found || *plan.states.back().fingers[f] == c;
      EXPECT_TRUE(found) << "goal contact on F" << c.face;
    }
  }
}

// The reachability of a roadmap whose cells join only nodes of one piece (the roadmap before portals): union
// of (cell, sign pattern) groups of the witnesses and link witnesses, each link joining its two groups.
class SamePieceModel {
 public:
  SamePieceModel(const Polyhedron& p, const SwitchingGraph& g) {
    for (const auto& [combo, cell] : g.cells)
      if (cell.status == CellStatus::interior && cell.witness) witness_group_[combo] = group(combo, signs(p, combo, *cell.witness));
    for (const auto& [key, link] : g.links) {
      if (link.status != CellStatus::interior || !link.witness) continue;
      const std::size_t a = group(key.first, signs(p, key.first, *link.witness));
      const std::size_t b = group(key.second, signs(p, key.second, *link.witness));
      parent_[find(a)] = find(b);
    }
  }
  // Some node of `goal` in the group of the witness of `start`.
  bool joins(const Combo& start, const Combo& goal) {
    const std::size_t s = find(witness_group_.at(start));
    for (const auto& [key, id] : groups_)
      if (key.first == goal && find(id) == s) return true;
    return false;
  }

 private:
  std::size_t group(const Combo& c, unsigned pattern) {
    auto [it, fresh] = groups_.try_emplace({c, pattern}, parent_.size());
    if (fresh) parent_.push_back(it->second);
    return it->second;
  }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  std::map<std::pair<Combo, unsigned>, std::size_t> groups_;
  std::map<Combo, std::size_t> witness_group_;
  std::vector<std::size_t> parent_;
};

// The exact graph of paper-d-42 (every cell one component): pairs of cells in one component of the graph that
// the same-piece model cannot join (46 cells, 64 links: 240 of its 462 pairs) plan now, and each such plan
// moves its concurrency point through a face plane inside one cell.
TEST(CrossingAlignment, ExactPaperD42PairsBeyondOnePiecePlanThroughAFacePolygon) {
  const std::string path = source_path("data/objects/paper-d-42.off");
  const Polyhedron p = read_polyhedron(path);
  SwitchingGraph g = build_exact(p, kMu, enumerate_combos(face_normals(p), kMu), {});
  g.object = {path, p.faces.size(), geometry_hash(p)};
  for (const auto& [combo, cell] : g.cells) {
    if (cell.status == CellStatus::interior) {
      ASSERT_EQ(cell.components, std::optional<std::size_t>(1));
    }
  }
  PlanRoadmap roadmap(p, g);
  SamePieceModel model(p, g);
  const std::vector<Combo>& cells = roadmap.cells();
  std::size_t missed = 0, tested = 0;
  for (std::size_t a = 0; a < cells.size(); ++a)
    for (std::size_t b = a + 1; b < cells.size(); ++b) {
      if (roadmap.component(cells[a]) != roadmap.component(cells[b]) || model.joins(cells[a], cells[b])) continue;
      ++missed;
      if (missed % 8 != 1) continue;  // every 8th pair keeps the test short; the tool runs them all
      ++tested;
      SCOPED_TRACE("pair " + std::to_string(a) + " -> " + std::to_string(b));
      GraspSpec start, goal;
      start.combo = cells[a];
      goal.combo = cells[b];
      const Plan plan = roadmap.plan(start, goal);
      const PlanVerdict verdict = verify_plan(p, plan, VerifyOptions{8, false});
      ASSERT_TRUE(verdict.ok()) << verdict.errors.front();
      bool crossed = false;
      for (std::size_t k = 0; k + 1 < plan.states.size(); ++k) {
        const Combo c = grasp_faces(plan.states[k]);
        crossed = crossed || (grasp_faces(plan.states[k + 1]) == c &&
                              signs(p, c, plan.states[k].x0) != signs(p, c, plan.states[k + 1].x0));
      }
      EXPECT_TRUE(crossed);
    }
  EXPECT_EQ(missed, 240u);
  EXPECT_GE(tested, 30u);
}

}  // namespace
}  // namespace regrasp
