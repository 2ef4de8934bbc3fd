// The dual-certificate checker of SPEC §3 in plain rational arithmetic.
#include "quadric/certificates/certificate_check.h"

#include <algorithm>

namespace regrasp {

const char* to_string(DualCheck check) {
  switch (check) {
    case DualCheck::proves_empty: return "proves_empty";
    case DualCheck::proves_no_interior: return "proves_no_interior";
    case DualCheck::invalid: return "invalid";
  }
  return "invalid";
}

DualCheck check_dual_certificate(const Polyhedron& polyhedron, const Rational& mu, const std::vector<PieceFace>& piece,
                                 const DualCertificate& certificate) {
  if (certificate.w.size() != piece.size() || piece.empty()) return DualCheck::invalid;
  Vec3q total{};
  Rational sigma = 0;
  bool nonzero = false;
  for (std::size_t i = 0; i < piece.size(); ++i) {
    const Vec3q& w = certificate.w[i];
    const Face& face = polyhedron.faces[piece[i].face];
    const Vec3q& n = face.normal;
    const Rational wn = dot(w, n);
    // Polar cone of s K: -s w·N >= 0 and the angle between w and -s N at most 90° - theta.
    if (static_cast<int>(piece[i].side) * sgn(wn) > 0) return DualCheck::invalid;
    if ((1 + mu * mu) * wn * wn < mu * mu * squared_length(w) * squared_length(n)) return DualCheck::invalid;
    Rational best = dot(w, face_vertex(polyhedron, piece[i].face, 0));
    for (std::size_t k = 1; k < face.vertices.size(); ++k)
      best = std::max(best, Rational(dot(w, face_vertex(polyhedron, piece[i].face, k))));
    sigma += best;
    total = total + w;
    nonzero = nonzero || !(w == Vec3q{});
  }
  if (!(total == Vec3q{})) return DualCheck::invalid;
  if (sgn(sigma) < 0) return DualCheck::proves_empty;
  if (sgn(sigma) == 0 && nonzero) return DualCheck::proves_no_interior;
  return DualCheck::invalid;
}

}  // namespace regrasp
