// Whether a point given exactly as doubles lies in the interior of a piece P^s of a union volume: the
// certified filters decide when they can, exact rational arithmetic (UnionVolume::locate) otherwise.
#pragma once
//
// int P^s = int U ∩ {s h > 0}: the union volume's filter certifies x in int U (every atom it accepts is a
// strict inequality, papers/union-volume.md), a certified sign of the height h(x) the side.

#include "core/union_volume.h"

namespace regrasp {

// The sign of h'(x) = N·x - N·v_0 at a double point, certified by a forward error bound, or 0 when the
// bound cannot tell (then the exact test runs). Proof: papers/exact-method.md, "The fast path".
class HeightFilter {
 public:
  explicit HeightFilter(const FacePolygon& polygon);
  int sign(const Vec3d& x) const;

 private:
  double nx_, ny_, nz_, offset_;
};

class StrictInsideTest {
 public:
  explicit StrictInsideTest(const UnionVolume& volume) : volume_(&volume), height_(volume.polygon()) {}
  // x in the interior of P^side.
  bool operator()(const Vec3d& x, Side side) const;

 private:
  const UnionVolume* volume_;
  HeightFilter height_;
};

}  // namespace regrasp
