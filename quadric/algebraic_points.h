// Exact algebraic points where rational surfaces meet (SPEC §5): three quadrics, a quadric and a rational
// line, and the critical points of a linear function on the curve of two quadrics.
#pragma once
//
// A point is held as (α, X(α)/D(α), Y(α)/D(α), Z(α)/D(α)): α a real root, isolated exactly, of a square-free
// integer polynomial (degree ≤ 8 for three quadrics in general position), and X, Y, Z, D integer
// polynomials with D(α) ≠ 0. The sign of a rational quadric at the point is the sign of one univariate
// polynomial at α: an MPFI filter, then CGAL's Algebraic_kernel_d_1. The CGAL types stay in
// algebraic_points.cpp. Method: papers/exact-method.md §3. Copies share state that refining α mutates:
// one point (and its copies) must not be used by two threads at once.

#include "core/algebraic_point_data.h"
#include "core/rational.h"
#include "core/vec3.h"
#include "quadric/quadric.h"

#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace regrasp {

struct RationalInterval {
  Rational lower, upper;
};

class AlgebraicPoint {
 public:
  // sign(q(point)) ∈ {-1, 0, +1}, exact.
  int sign(const Quadric& q) const;
  // Enclosures of the coordinates, each of width ≤ 10^-digits.
  std::array<RationalInterval, 3> enclosure(int digits) const;
  // The coordinates as decimal text with `digits` decimals, each within 10^-digits of the true value.
  std::array<std::string, 3> decimals(int digits = 30) const;
  // The exact coordinates when the point is rational.
  std::optional<Vec3q> rational() const;
  // Degree of the square-free polynomial whose root α parametrises the point.
  int degree() const;
  // The point as plain data a checker re-verifies (AlgebraicPointData), with 30 decimals.
  AlgebraicPointData data() const;
  // sign(c·this − c·other), exact, also for points of different solves.
  int compare_along(const Vec3q& c, const AlgebraicPoint& other) const;
  // The same point with its own copy of α's isolating interval as it is now: refining one does not
  // refine the other, so a cached point hands out copies that behave exactly as the point did when stored.
  AlgebraicPoint detached() const;
  // Approximate memory held by the point's polynomials, in bytes (for bounding caches).
  std::size_t bytes() const;

  struct Rep;
  explicit AlgebraicPoint(std::shared_ptr<const Rep> rep);

 private:
  std::shared_ptr<const Rep> rep_;
};

// The system has infinitely many complex solutions (surfaces sharing a curve or a surface component): the
// caller must treat that stratum as a curve (papers/exact-method.md §4), not ask for its points.
struct PositiveDimensional : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Every real point of {q1 = q2 = q3 = 0}, distinct, in no particular order. At most 8 for quadrics.
// Throws PositiveDimensional when the complex solution set is not finite.
std::vector<AlgebraicPoint> intersect(const Quadric& q1, const Quadric& q2, const Quadric& q3);

// Every real point of {q = 0} on the line p + t d (d ≠ 0). At most 2. Throws PositiveDimensional when
// the line lies on the surface.
std::vector<AlgebraicPoint> intersect(const Quadric& q, const Vec3q& p, const Vec3q& d);

// Every real point of {q = 0} on the two lines p + t(u ± √r d), r > 0 rational (the generator lines of a
// cone in a plane through its axis), with p itself when q(p) = 0; nullopt when two of these points share
// a parameter t (then ask intersect on the cone and the plane). Degree ≤ 4 and small coefficients, where
// the three-surface intersect needs resultants. Throws PositiveDimensional when a line lies on the surface.
std::optional<std::vector<AlgebraicPoint>> intersect_line_pair(const Quadric& q, const Vec3q& p, const Vec3q& u,
                                                               const Vec3q& d, const Rational& r);

// q1 and q2 share a surface component (a common plane of plane pairs, or equal up to a factor).
bool share_component(const Quadric& q1, const Quadric& q2);

// Points of {q1 = q2 = 0} where det(c, ∇q1, ∇q2) = 0: the critical points of c·x on that curve, and its
// singular and tangency points. At most 8. Throws PositiveDimensional as intersect does.
std::vector<AlgebraicPoint> critical_points(const Vec3q& c, const Quadric& q1, const Quadric& q2);

// The distinct rational roots of the polynomial Σ coefficients[k] t^k (not identically zero), ascending.
std::vector<Rational> rational_roots(const std::vector<Rational>& coefficients);

}  // namespace regrasp
