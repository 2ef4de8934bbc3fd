// The union volume U of a face (paper Definition 2, SPEC §3): every x whose inverted double
// friction cone meets the face, U = P+ ∪ P-, P± = F ⊕ (±K). Membership is decided exactly.
#pragma once

#include "core/location.h"
#include "core/polyhedron.h"

#include <cstddef>
#include <memory>

namespace regrasp {

enum class Side { above = 1, below = -1 };  // P+ (h >= 0, inside the object's side) and P- (h <= 0)

class UnionVolume {
 public:
  UnionVolume(const Polyhedron& polyhedron, std::size_t face, const Rational& mu);

  // x in U: dist(pi(x), F)^2 <= mu^2 h(x)^2. `boundary` when equality holds.
  Location locate(const Vec3q& x) const;
  // x in P± = U ∩ {±h >= 0}.
  Location locate(const Vec3q& x, Side side) const;
  // Fast membership for points given exactly as doubles (the sampling hot path): a certified
  // floating-point filter, with the exact test behind it. Closed set: boundary counts as inside.
  bool contains(const Vec3d& x) const;

  std::size_t face() const;

 private:
  struct Data;
  std::shared_ptr<const Data> data_;
};

// The independent contact region R(x) = F ∩ Disk(pi(x), mu |h(x)|) of x on the face of `u`.
// Non-empty iff x is in U. `p` must lie in the face's plane (checked exactly).
bool in_contact_region(const UnionVolume& u, const Vec3q& x, const Vec3q& p);
// The point of F nearest to pi(x): a rational point of R(x) whenever R(x) is non-empty.
Vec3q nearest_contact_point(const UnionVolume& u, const Vec3q& x);

}  // namespace regrasp
