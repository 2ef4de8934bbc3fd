// The plan verifier's own SPEC §2 predicate (exact square roots in CORE::Expr) against the analytic cases
// whose boundary mu is known, and against core/theta_spanning (an independent exact method) on random
// normal sets: two of the three implementations of the trusted base (papers/decisions.md); the checker's
// is held to core in tests/graph/graph_check_test.cpp.
#include "core/theta_spanning.h"
#include "graph/plan/plan_verifier.h"
#include "tests/support/spanning_test_support.h"

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace regrasp;
using Quad = std::array<Vec3q, 4>;

// On the boundary the normals do not span (SPEC §2 is strict); just inside they do, just outside not.
void expect_boundary(const Quad& n, const Rational& mu_star) {
  EXPECT_FALSE(verifier_theta_positively_spans(n, mu_star));
  EXPECT_TRUE(verifier_theta_positively_spans(n, mu_star * Rational(999999, 1000000)));
  EXPECT_FALSE(verifier_theta_positively_spans(n, mu_star * Rational(1000001, 1000000)));
}

TEST(VerifierThetaSpanning, AnalyticCases) {
  // Facet distance 1/3: spans iff mu^2 < 1/8; (35/99)^2 < 1/8 < (99/280)^2.
  EXPECT_TRUE(verifier_theta_positively_spans(regrasp::testing::regular_tetrahedron(), Rational(35, 99)));
  EXPECT_FALSE(verifier_theta_positively_spans(regrasp::testing::regular_tetrahedron(), Rational(99, 280)));
  {
    SCOPED_TRACE("sigma = 7/25, boundary mu = 7/24");
    expect_boundary(regrasp::testing::boundary_at_seven_twentyfourths(), Rational(7, 24));
  }
  {
    SCOPED_TRACE("sigma = 1/sqrt(10), boundary mu = 1/3");
    expect_boundary(regrasp::testing::boundary_at_one_third(), Rational(1, 3));
  }
  // Four normals in one half-space never span.
  EXPECT_FALSE(verifier_theta_positively_spans({{{1, 0, 1}, {0, 1, 1}, {-1, 0, 1}, {0, -1, 1}}}, Rational(1, 100)));
}

TEST(VerifierThetaSpanning, AgreesWithCoreOnRandomNormals) {
  std::mt19937 rng(11);
  std::size_t spanning = 0, total = 0;
  for (int trial = 0; trial < 600; ++trial) {
    // Half the sets in general position, half with the degenerate kinds (repeats, antipodes, poles, ...).
    Quad n;
    if (trial % 2 == 0) {
      for (Vec3q& v : n) v = regrasp::testing::random_nonzero_vector(rng, 20);
    } else {
      const std::vector<Vec3q> v = regrasp::testing::random_normals(rng, 4, 6);
      n = {v[0], v[1], v[2], v[3]};
    }
    for (const Rational& mu : {Rational(0), Rational(1, 10), Rational(1, 5), Rational(1, 3)}) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << ", mu = " << mu);
      const bool core = theta_positively_spans(n, mu);
      EXPECT_EQ(verifier_theta_positively_spans(n, mu), core);
      spanning += core;
      ++total;
    }
  }
  // Both answers occur often enough for the agreement to mean something.
  EXPECT_GT(spanning, total / 50);
  EXPECT_LT(spanning, total - total / 50);
}

}  // namespace
