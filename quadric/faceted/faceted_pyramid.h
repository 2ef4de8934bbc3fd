// Rational m-facet pyramids inscribed in (inner) or circumscribed about (outer) the friction cone
// K = {d : angle(d, N) <= atan mu}, built approximately in doubles and then verified exactly.
//
// Exact tests (no square roots; papers/faceted.md §1):
//   d in K                       iff  d·N > 0 and (1 + mu^2)(d·N)^2 >= |d|^2 |N|^2
//   {x : f·x >= 0} contains K    iff  f·N > 0 and (1 + mu^2)(f·N)^2 >= mu^2 |f|^2 |N|^2
#pragma once

#include "core/rational.h"
#include "core/vec3.h"

#include <cstddef>
#include <vector>

namespace regrasp {

enum class PyramidKind { inner, outer };

const char* to_string(PyramidKind kind);

// The pointed cone spanned by `generators` (primitive integer vectors, in cyclic order about N), equal to
// {x : f·x >= 0 for every f in facet_normals}, facet k spanned by generators k and k+1 (mod m).
struct FacetedPyramid {
  PyramidKind kind = PyramidKind::inner;
  std::vector<Vec3q> generators;
  std::vector<Vec3q> facet_normals;  // primitive integer, pointing into the pyramid
};

// Facet k through generators k and k+1 (mod m), primitive, oriented towards N; empty when two consecutive
// generators are parallel (no pyramid).
std::vector<Vec3q> pyramid_facet_normals(const std::vector<Vec3q>& generators, const Vec3q& normal);

// Predicates of the friction cone of half-angle atan(mu) about N (N != 0, mu > 0).
bool in_friction_cone(const Vec3q& d, const Vec3q& normal, const Rational& mu);
bool halfspace_contains_friction_cone(const Vec3q& f, const Vec3q& normal, const Rational& mu);

// True iff every generator is in K (inner) or every facet half-space contains K (outer), and the
// facets are those of a convex pyramid over the generators (every generator on every facet's side).
bool verify_pyramid(const FacetedPyramid& pyramid, const Vec3q& normal, const Rational& mu);

// Inputs: N (non-zero, rational), mu > 0, m >= 3 facets, the kind.
// Output: a pyramid that passes verify_pyramid (the double construction is shrunk or enlarged until it
// does). Preconditions (checked): mu > 0, m >= 3, N != 0.
FacetedPyramid faceted_pyramid(const Vec3q& normal, const Rational& mu, std::size_t facets, PyramidKind kind);

}  // namespace regrasp
