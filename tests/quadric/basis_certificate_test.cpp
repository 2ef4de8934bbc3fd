// kernel_certificate and basis_vertex against tests/data/predicates/basis_certificate.txt: exact bases
// whose kernel (positive, mixed or two-dimensional) and common point are worked out by hand in the table.
#include "quadric/certificates/basis_certificate.h"
#include "tests/support/predicate_table.h"

#include <gtest/gtest.h>

namespace regrasp {
namespace {

using namespace testing;

// "gx,gy,gz,b@factor".
ExactBasis basis_of(const std::vector<std::string>& tokens) {
  ExactBasis basis;
  for (std::size_t k = 0; k < 4; ++k) {
    const std::string& t = tokens[k];
    const std::size_t at = t.find('@');
    const std::vector<Rational> v = rationals_token(t.substr(0, at));
    if (at == std::string::npos || v.size() != 4) throw std::runtime_error("not a row: " + t);
    basis.rows[k] = HalfSpace{{v[0], v[1], v[2]}, v[3]};
    basis.factors[k] = std::stoul(t.substr(at + 1));
  }
  return basis;
}

// a = lambda b for one lambda > 0 over all vectors (a and b of the same length, b not all zero).
bool positive_multiple(const std::vector<Vec3q>& a, const std::vector<Vec3q>& b) {
  if (a.size() != b.size()) return false;
  std::optional<Rational> lambda;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (const auto& [x, y] : {std::pair{a[i].x, b[i].x}, {a[i].y, b[i].y}, {a[i].z, b[i].z}}) {
      if (sgn(y) == 0) {
        if (sgn(x) != 0) return false;
        continue;
      }
      if (!lambda) lambda = x / y;
      if (x != *lambda * y) return false;
    }
  return lambda && sgn(*lambda) > 0;
}

TEST(BasisCertificateTable, EveryCaseHasItsExpectedAnswer) {
  std::size_t kernels = 0, refused = 0, vertices = 0;
  for (const TableCase& c : read_table("basis_certificate")) {
    SCOPED_TRACE(c.text);
    ASSERT_GE(c.tokens.size(), 6u);
    const std::vector<std::string> rows(c.tokens.begin() + 1, c.tokens.begin() + 5);
    const ExactBasis basis = basis_of(rows);
    if (c.tokens[0] == "kernel") {
      const std::size_t factors = std::stoul(c.tokens[5]);
      const std::optional<DualCertificate> w = kernel_certificate(basis, factors);
      if (c.tokens[6] == "none") {
        ++refused;
        EXPECT_FALSE(w.has_value());
        continue;
      }
      ++kernels;
      std::vector<Vec3q> expected;
      for (std::size_t k = 6; k < c.tokens.size(); ++k) expected.push_back(vector_token(c.tokens[k]));
      ASSERT_TRUE(w.has_value());
      EXPECT_TRUE(positive_multiple(w->w, expected));
    } else {
      ASSERT_EQ(c.tokens[0], "vertex");
      const std::optional<Vec3q> x = basis_vertex(basis);
      if (c.tokens[5] == "none") {
        ++refused;
        EXPECT_FALSE(x.has_value());
        continue;
      }
      ++vertices;
      ASSERT_TRUE(x.has_value());
      EXPECT_EQ(*x, vector_token(c.tokens[5]));
    }
  }
  EXPECT_GE(kernels, 3u);
  EXPECT_GE(refused, 3u);
  EXPECT_GE(vertices, 1u);
}

}  // namespace
}  // namespace regrasp
