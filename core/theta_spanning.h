// theta-positive spanning of four internal normals (paper Definition 1, SPEC §2), decided exactly.
// Normals are exact (unnormalised) rational vectors; mu = tan(theta) is an exact rational.
#pragma once

#include "core/vec3.h"

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace regrasp {

// True iff a, b, c, d positively span R^3 (the origin strictly inside their cone hull).
bool positively_spans(const Vec3q& a, const Vec3q& b, const Vec3q& c, const Vec3q& d);

// True iff the directions of the four normals theta-positively span R^3, theta = atan(mu).
// The boundary case (a facet distance exactly sin theta) is not spanning.
bool theta_positively_spans(const std::array<Vec3q, 4>& normals, const Rational& mu);

// The same predicate over a fixed set of normals, with per-normal data precomputed:
// a certified floating-point filter first, the exact test only when the filter cannot decide.
class ThetaSpanning {
 public:
  ThetaSpanning(std::vector<Vec3q> normals, Rational mu);
  bool operator()(std::size_t a, std::size_t b, std::size_t c, std::size_t d) const;
  std::size_t size() const;

 private:
  struct Data;
  std::shared_ptr<const Data> data_;
};

}  // namespace regrasp
