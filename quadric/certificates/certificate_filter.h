// A certified interval filter for SPEC §3's emptiness certificates with integer w_i: answers
// `proves_empty` only when interval arithmetic shows every condition of check_dual_certificate.
#pragma once
//
// The fast path's hot check: no rational arithmetic. When the filter cannot tell (sigma = 0 certificates
// always, margins below rounding otherwise), the caller runs the exact check_dual_certificate.

#include "core/polyhedron.h"
#include "quadric/certificates/certificate_check.h"

#include <array>
#include <cstdint>
#include <vector>

namespace regrasp {

using IntegerVector = std::array<std::int64_t, 3>;  // |components| < 2^53, so exact in doubles

// An integer certificate as the checker's data.
DualCertificate dual_certificate(const std::vector<IntegerVector>& w);

class DualCertificateFilter {
 public:
  DualCertificateFilter(const Polyhedron& polyhedron, const Rational& mu);
  // true: check_dual_certificate(polyhedron, mu, piece, dual_certificate(w)) is proves_empty.
  // false: unknown.
  bool proves_empty(const std::vector<PieceFace>& piece, const std::vector<IntegerVector>& w) const;

 private:
  struct Bounds {  // [inf, sup] enclosures
    double lo, hi;
  };
  struct FaceData {
    std::array<Bounds, 3> normal;
    Bounds normal_sq;
    std::vector<std::array<Bounds, 3>> corners;
  };
  std::vector<FaceData> faces_;
  Bounds mu_sq_, one_plus_mu_sq_;
};

}  // namespace regrasp
