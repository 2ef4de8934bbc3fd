// theta-positive spanning of four internal normals (paper Definition 1, SPEC §2), decided exactly.
// Normals are exact (unnormalised) rational vectors; mu = tan(theta) is an exact rational >= 0.
// Proof of the criterion and of the exact sign method: papers/theta-spanning.md.
#pragma once

#include "core/vec3.h"

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace regrasp {

// True iff a, b, c, d positively span R^3 (the origin strictly inside their cone hull).
bool positively_spans(const Vec3q& a, const Vec3q& b, const Vec3q& c, const Vec3q& d);

// True iff the directions of the four normals theta-positively span R^3, theta = atan(mu):
// they positively span and every facet of the tetrahedron of the unit normals is at distance
// > sin(theta) from the origin. The boundary case (distance exactly sin theta) is not spanning.
// mu = 0 reduces to positively_spans. Pure exact arithmetic (no filter).
bool theta_positively_spans(const std::array<Vec3q, 4>& normals, const Rational& mu);

// The same predicate over a fixed set of normals, with per-normal data precomputed:
// a certified interval filter first, the exact test only when the filter cannot decide.
// Throws InputError for a zero normal or a negative mu.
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
