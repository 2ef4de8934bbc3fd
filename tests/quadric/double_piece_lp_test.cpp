// The double piece LP proposer against CGAL's exact piece LP on faceted pieces of random hulls (t* agrees
// to rounding, the optimal x is feasible), and the interval certificate filter against the exact checker
// (it never claims what the checker refuses, and it is not vacuous).
#include "core/combos.h"
#include "core/random_polyhedron.h"
#include "quadric/certificates/certificate_check.h"
#include "quadric/certificates/certificate_filter.h"
#include "quadric/decision/piece_decision.h"
#include "quadric/faceted/double_piece_lp.h"
#include "quadric/faceted/faceted_volume.h"
#include "quadric/faceted/piece_lp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace regrasp;

constexpr double kRadius = 100;  // random_convex_polyhedron(.., .., 100): rows scaled by 1/100

std::vector<LpRow> rows_of(const std::vector<const FacetedVolume*>& piece) {
  std::vector<LpRow> rows;
  for (const FacetedVolume* v : piece)
    for (const HalfSpace& h : v->halfspaces) {
      const Rational l1 = abs(h.normal.x) + abs(h.normal.y) + abs(h.normal.z);
      rows.push_back({{Rational(h.normal.x / l1).get_d(), Rational(h.normal.y / l1).get_d(),
                       Rational(h.normal.z / l1).get_d()},
                      Rational(h.offset / l1).get_d() / kRadius});
    }
  return rows;
}

TEST(DoublePieceLp, AgreesWithTheExactLp) {
  const Rational mu(1, 5);
  int interior = 0, empty = 0;
  for (unsigned seed : {21u, 22u, 23u}) {
    const Polyhedron p = random_convex_polyhedron(seed, 12, 100);
    const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
    ASSERT_FALSE(combos.empty());
    for (std::size_t m : {8, 32}) {
      const FacetedUnionVolumes v(p, mu, m, PyramidKind::outer);
      for (std::size_t c = 0; c < combos.size(); c += 5)
        for (unsigned s = 0; s < 16; s += 3) {
          SCOPED_TRACE(::testing::Message() << "seed " << seed << " m " << m << " combo " << c << " pattern " << s);
          std::vector<const FacetedVolume*> piece;
          for (std::size_t k = 0; k < 4; ++k) piece.push_back(&v.volume(combos[c][k], (s >> k) & 1 ? Side::below : Side::above));
          const std::vector<LpRow> rows = rows_of(piece);
          const DoubleLpSolution d = solve_piece_lp(rows);
          const PieceSolution e = solve_piece(piece);
          ASSERT_TRUE(d.solved);
          // The exact LP caps t at 1 in world units, the scaled one at 1 in units of kRadius.
          if (e.t < 1) {
            EXPECT_NEAR(d.t, e.t.get_d() / kRadius, 1e-9);
          } else {
            EXPECT_GE(d.t, 1 / kRadius - 1e-9);
          }
          for (const LpRow& r : rows) EXPECT_GE(r.a[0] * d.x[0] + r.a[1] * d.x[1] + r.a[2] * d.x[2] - d.t - r.b, -1e-9);
          interior += e.status == PieceStatus::interior;
          empty += e.status == PieceStatus::empty;
        }
    }
  }
  EXPECT_GT(interior, 0);
  EXPECT_GT(empty, 0);
}

TEST(DoublePieceLp, EarlyStopBoundsTheOptimum) {
  const Rational mu(1, 5);
  const Polyhedron p = random_convex_polyhedron(24, 12, 100);
  const FacetedUnionVolumes v(p, mu, 8, PyramidKind::outer);
  const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
  int stopped = 0;
  for (const Combo& c : combos)
    for (unsigned s = 0; s < 16; ++s) {
      std::vector<const FacetedVolume*> piece;
      for (std::size_t k = 0; k < 4; ++k) piece.push_back(&v.volume(c[k], (s >> k) & 1 ? Side::below : Side::above));
      const std::vector<LpRow> rows = rows_of(piece);
      const DoubleLpSolution d = solve_piece_lp(rows, -1e-3);
      ASSERT_TRUE(d.solved);
      if (!d.early) continue;
      ++stopped;
      EXPECT_LT(d.t, -1e-3);
      EXPECT_LE(solve_piece_lp(rows).t, d.t + 1e-12);  // a dual bound: never below the optimum
    }
  EXPECT_GT(stopped, 0);
}

bool small_integers(const DualCertificate& c, std::vector<IntegerVector>& out) {
  out.clear();
  for (const Vec3q& w : c.w) {
    IntegerVector v;
    for (int k = 0; k < 3; ++k) {
      const Rational& q = k == 0 ? w.x : k == 1 ? w.y : w.z;
      if (q.get_den() != 1 || !q.get_num().fits_slong_p()) return false;
      v[k] = q.get_num().get_si();
      if (std::llabs(v[k]) >= (std::int64_t{1} << 50)) return false;
    }
    out.push_back(v);
  }
  return true;
}

TEST(CertificateFilter, NeverClaimsWhatTheCheckerRefuses) {
  const Rational mu(1, 5);
  std::mt19937_64 engine(5);
  int claimed = 0, certificates = 0;
  for (unsigned seed : {31u, 32u}) {
    const Polyhedron p = random_convex_polyhedron(seed, 12, 100);
    const DualCertificateFilter filter(p, mu);
    const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
    for (const Combo& c : enumerate_combos(face_normals(p), mu))
      for (unsigned s = 0; s < 16; ++s) {
        std::vector<PieceFace> piece;
        for (std::size_t k = 0; k < 4; ++k) piece.push_back({c[k], (s >> k) & 1 ? Side::below : Side::above});
        const PieceDecision d = decider.decide(piece);
        std::vector<IntegerVector> w;
        if (d.status != PieceStatus::empty || !small_integers(*d.certificate, w)) continue;
        ++certificates;
        // The certificate itself, then corruptions that keep sum w = 0.
        for (int variant = 0; variant < 4; ++variant) {
          SCOPED_TRACE(::testing::Message() << "seed " << seed << " pattern " << s << " variant " << variant);
          std::vector<IntegerVector> v = w;
          if (variant > 0) {
            const std::size_t i = engine() % 4, j = (i + 1 + engine() % 3) % 4;
            const int axis = static_cast<int>(engine() % 3);
            const std::int64_t delta = std::int64_t{1} << (variant * 12);
            v[i][axis] += delta;
            v[j][axis] -= delta;
          }
          const bool says = filter.proves_empty(piece, v);
          claimed += says && variant == 0;
          if (says) EXPECT_EQ(check_dual_certificate(p, mu, piece, dual_certificate(v)), DualCheck::proves_empty);
        }
      }
  }
  EXPECT_GT(certificates, 0);
  EXPECT_GT(claimed, certificates / 2);
}

}  // namespace
