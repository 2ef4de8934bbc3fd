// Candidate separating directions of two factors, each verified by the SPEC §3 checker.
#include "quadric/certificates/pair_certificate.h"

#include <cmath>

namespace regrasp {
namespace {

// round(1024 |N|): a rational stand-in for the irrational length, good enough to aim a candidate.
Integer scaled_length(const Vec3q& n) {
  return Integer(std::round(1024.0 * std::sqrt(squared_length(n).get_d())));
}

}  // namespace

std::optional<Vec3q> separating_direction(const Polyhedron& polyhedron, const Rational& mu, PieceFace a, PieceFace b) {
  const Vec3q& na = polyhedron.faces[a.face].normal;
  const Vec3q& nb = polyhedron.faces[b.face].normal;
  const Rational sa = static_cast<int>(a.side), sb = static_cast<int>(b.side);
  const Vec3q axis_a = Rational(-sa) * na, axis_b = sb * nb;  // the axes of the polar cones of s_a K_a and -(s_b K_b)
  const Vec3q bisector = Rational(scaled_length(nb)) * axis_a + Rational(scaled_length(na)) * axis_b;
  for (const Vec3q& w : {bisector, axis_a, axis_b})
    if (check_dual_certificate(polyhedron, mu, {a, b}, DualCertificate{{w, -w}}) == DualCheck::proves_empty) return w;
  return std::nullopt;
}

}  // namespace regrasp
