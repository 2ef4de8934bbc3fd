// A certified floating-point filter for "x in U" (the closed union volume of one face) at a point
// given exactly as doubles: answers inside/outside only when the rounding errors cannot change it.
//
// Semi-static: every quantity is an affine form of x with double coefficients, and its error is
// bounded by a constant times (max|x_k| + max|v_k|), constants proved in papers/union-volume.md for
// any IEEE rounding mode. `uncertain` (near the boundary, or outside the proved range) sends the
// caller to the exact test. No allocation: a bounding-cone reject (U lies in the cone of radius
// R + mu|h| about a disk holding F), then one pass over the corners.
#pragma once

#include "core/face_regions.h"

#include <vector>

namespace regrasp {

enum class FilterVerdict { outside, inside, uncertain };

class UnionVolumeFilter {
 public:
  UnionVolumeFilter(const FacePolygon& f, const Rational& mu);
  FilterVerdict operator()(const Vec3d& x) const;

 private:
  // c·x - offset with c a rounded unit vector: a rounded signed distance.
  struct Form {
    double cx, cy, cz, offset;
    double operator()(const Vec3d& p) const { return cx * p.x + cy * p.y + cz * p.z - offset; }
  };
  // Corner i in the orthonormal frame of edge i: inward = a_i/|m_i|, along = (x - v_i)·e_i/|e_i|,
  // back = (x - v_i)·e_{i-1}/|e_{i-1}| (its sign tells the wedge of corner i from edge i-1's strip).
  struct Corner {
    Form inward, along, back;
  };
  Form height_;                  // h(x)
  Form disk_u_, disk_w_;         // orthonormal plane coordinates of pi(x) about the disk's centre
  double disk_radius_ = 0;       // R >= |v_k - centre| for every corner: F in Disk(centre, R)
  std::vector<Corner> corners_;
  double mu_ = 0;
  double vertex_bound_ = 0;      // V >= max |v_k| over the corners
  double sum_bound_ = 0;         // error of a_i + mu|h| per unit of (X + V)
  double cone_bound_ = 0;        // error of mu^2 h^2 - |pi(x) - v_i|^2 per unit of (X + V)^2
  double disk_bound_ = 0;        // error of |pi(x) - centre|^2 - (R + mu|h|)^2 per unit of (X + V)^2
  bool enabled_ = false;         // false: data outside the proved range, every verdict uncertain
};

}  // namespace regrasp
