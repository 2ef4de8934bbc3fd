// The exact predicates of quadric/quadric_predicates.h against a table of expected answers
// (tests/data/predicates/quadric_predicates.txt, CGAL's data-driven style): constructed surfaces whose
// answers are known by hand, one case per line. orthogonal_basis, a construction, is tested directly.
#include "core/rational.h"
#include "quadric/quadric_predicates.h"
#include "tests/support/predicate_table.h"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace regrasp;

using regrasp::testing::rationals_token;
using regrasp::testing::vector_token;

// xx,yy,zz,xy,xz,yz,x,y,z,1: the polynomial's coefficients (A holds half of each mixed one).
Quadric quadric_of(const std::string& token) {
  const auto c = rationals_token(token);
  if (c.size() != 10) throw std::runtime_error("a quadric has 10 coefficients: '" + token + "'");
  Quadric q;
  for (int i = 0; i < 3; ++i) q.A[i][i] = c[i];
  q.A[0][1] = q.A[1][0] = c[3] / 2;
  q.A[0][2] = q.A[2][0] = c[4] / 2;
  q.A[1][2] = q.A[2][1] = c[5] / 2;
  q.b = {c[6], c[7], c[8]};
  q.c = c[9];
  return q;
}

using Args = std::vector<std::string>;
struct Predicate {
  std::size_t arity;
  std::function<bool(const Args&)> answer;
};

const std::map<std::string, Predicate>& predicates() {
  static const std::map<std::string, Predicate> table = {
      {"contains_line", {3, [](const Args& a) { return contains_line(quadric_of(a[0]), vector_token(a[1]), vector_token(a[2])); }}},
      {"cylinder_along", {2, [](const Args& a) { return cylinder_along(quadric_of(a[0]), vector_token(a[1])); }}},
      {"no_common_zero", {5, [](const Args& a) {
         return no_common_zero(quadric_of(a[0]), quadric_of(a[1]), vector_token(a[2]), vector_token(a[3]), vector_token(a[4]));
       }}},
      {"meet_exactly_in_line", {4, [](const Args& a) {
         return meet_exactly_in_line(quadric_of(a[0]), quadric_of(a[1]), vector_token(a[2]), vector_token(a[3]));
       }}},
      {"homogeneous_about", {2, [](const Args& a) { return homogeneous_about(quadric_of(a[0]), vector_token(a[1])); }}},
      {"opposite_normals", {3, [](const Args& a) {
         return opposite_normals(quadric_of(a[0]), quadric_of(a[1]), vector_token(a[2]));
       }}},
  };
  return table;
}

TEST(QuadricPredicates, AnswerEveryCaseOfTheTable) {
  std::map<std::string, int> cases;
  for (const regrasp::testing::TableCase& c : regrasp::testing::read_table("quadric_predicates")) {
    SCOPED_TRACE(c.text);
    const std::vector<std::string>& w = c.tokens;
    const auto p = predicates().find(w[0]);
    ASSERT_NE(p, predicates().end()) << "unknown predicate " << w[0];
    ASSERT_EQ(w.size(), p->second.arity + 2) << "arguments then the expected answer";
    ASSERT_TRUE(w.back() == "true" || w.back() == "false") << "the expected answer is true or false";
    EXPECT_EQ(p->second.answer(Args(w.begin() + 1, w.end() - 1)), w.back() == "true");
    ++cases[w[0]];
  }
  // Every predicate is covered, each with both answers among its cases (checked by the table's comments).
  for (const auto& [name, predicate] : predicates()) EXPECT_GE(cases[name], 6) << name;
}

// u, w are orthogonal to d and independent: together with d a basis.
TEST(QuadricPredicates, OrthogonalBasisSpansThePlaneNormalToD) {
  for (const Vec3q& d : {Vec3q{1, 0, 0}, Vec3q{0, 1, 0}, Vec3q{0, 0, -2}, Vec3q{1, 1, 1}, Vec3q{Rational(1, 3), -5, 7}}) {
    SCOPED_TRACE(::testing::Message() << d.x << ' ' << d.y << ' ' << d.z);
    const auto [u, w] = orthogonal_basis(d);
    EXPECT_EQ(dot(u, d), 0);
    EXPECT_EQ(dot(w, d), 0);
    EXPECT_NE(cross(u, w), Vec3q{});
  }
}

}  // namespace
