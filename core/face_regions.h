// The Voronoi regions of a convex face polygon in its plane (interior, one strip per edge, one wedge
// per vertex) and which of them holds the projection pi(x) of a point: exact, in integer arithmetic.
//
// These regions are what the boundary of a union volume is made of: above an edge's strip lies a
// tilted plane, above a vertex's wedge a cone sector (SPEC §3, papers/union-volume.md). All
// quantities are written without square roots: with N the exact internal normal (any positive
// scale), h'(x) = (x - v_0)·N = |N| h(x) is the scaled height.
#pragma once

#include "core/polyhedron.h"

#include <cstddef>
#include <vector>

namespace regrasp {

// A point (x, y, z)/d with integers and d > 0: exact tests run on it in integer arithmetic (no gcd
// per operation, several times faster than rationals).
struct IntegerPoint {
  Integer x, y, z, d;
};
IntegerPoint integer_point(const Vec3q& x);

// The affine form k (c·x - o) for rational c, o and a fixed k > 0 making every coefficient an
// integer: at p = X/d it returns k d (c·x - o), an integer with the form's sign.
struct IntegerForm {
  Integer cx, cy, cz, offset;
  Rational scale;  // k
  Integer operator()(const IntegerPoint& p) const { return cx * p.x + cy * p.y + cz * p.z - offset * p.d; }
};
IntegerForm integer_form(const Vec3q& c, const Rational& o);

// Exact data of one face, derived once. Corner i is the face's i-th vertex; edge i runs from corner i
// to corner i+1 (mod k). Every in-plane form below is evaluated at x directly: its direction is
// orthogonal to N, so it takes the same value at x and at pi(x).
struct FacePolygon {
  std::vector<Vec3q> corners;         // v_i, counter-clockwise seen from outside
  Vec3q normal;                       // N, pointing into the object
  Rational normal_sq;                 // |N|^2
  std::vector<Vec3q> edges;           // e_i = v_{i+1} - v_i
  std::vector<Rational> edge_sq;      // |e_i|^2
  IntegerForm height;                 // h'(x) = (x - v_0)·N
  std::vector<IntegerForm> inward;    // a_i = (x - v_i)·m_i, m_i = e_i x N: into the polygon, |m_i|^2 = |e_i|^2 |N|^2
  std::vector<IntegerForm> along;     // t_i = (x - v_i)·e_i
  std::vector<IntegerForm> along_end; // (x - v_{i+1})·e_i = t_i - |e_i|^2
  std::vector<IntegerForm> back;      // (x - v_i)·e_{i-1}
};

// Inputs: a polyhedron whose face `face` is convex and planar with a non-zero internal normal.
// InputError when the normal does not oppose the vertex order's right-hand normal or a corner is
// not a strict turn (a straight corner would have a degenerate wedge).
FacePolygon face_polygon(const Polyhedron& polyhedron, std::size_t face);

// h'(x) = (x - v_0)·N: positive on the object's side of the face.
Rational scaled_height(const FacePolygon& f, const Vec3q& x);

// The Voronoi region of the polygon holding pi(x), i.e. the feature of F nearest to pi(x):
//   interior    pi(x) in the open polygon (a_i > 0 for every edge, a_i = (x - v_i)·m_i);
//   edge i      a_i <= 0 and 0 < (x - v_i)·e_i < |e_i|^2: the open strip beyond edge i, with the
//               open edge itself;
//   vertex i    pi(x) - v_i in the polygon's normal cone at v_i: (x - v_i)·e_i <= 0 and
//               (x - v_i)·e_{i-1} >= 0; the corner itself included.
// The regions partition the plane (the nearest point of a convex set is unique), so pi(x) is on the
// polygon's boundary iff its region is not `interior` and its distance is 0. dist(pi(x), F)^2 |N|^2
// is 0 (interior), a_i^2 / |e_i|^2 (edge i), (a_i^2 + t_i^2 |N|^2) / |e_i|^2 (vertex i: the plane
// coordinates of pi(x) - v_i along m_i and e_i).
struct PlaneRegion {
  enum class Kind { interior, edge, vertex };
  Kind kind;
  std::size_t index;  // the edge or corner; 0 for interior
};
PlaneRegion plane_region(const FacePolygon& f, const IntegerPoint& x);

// The point of F nearest to pi(x) (and to x): pi(x), its projection on edge i's line, or corner i.
// Rational, because projections onto rational lines and planes are.
Vec3q nearest_point(const FacePolygon& f, const Vec3q& x, const PlaneRegion& region);

}  // namespace regrasp
