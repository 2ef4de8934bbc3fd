#include "quadric/decision/algebraic_context.h"

#include "quadric/quadric_predicates.h"

#include <algorithm>

namespace regrasp {

AlgebraicContext::AlgebraicContext(const Polyhedron& p, const Rational& m) : polyhedron(p), mu(m), frame(lp_frame(p)) {
  for (std::size_t f = 0; f < p.faces.size(); ++f)
    boundaries.push_back({piece_boundary(p, f, m, Side::above), piece_boundary(p, f, m, Side::below)});
  for (std::size_t facets : {8, 16, 32, 64}) outer.emplace_back(p, m, facets, PyramidKind::outer);
}

int Candidate::compare_along(const Vec3q& c, const Candidate& other) const {
  if (rational && other.rational) return sgn(dot(c, *rational) - dot(c, *other.rational));
  if (rational) return -other.algebraic->sign(affine(c, *rational));
  if (other.rational) return algebraic->sign(affine(c, *other.rational));
  return algebraic->compare_along(c, *other.algebraic);
}

Vec3q Candidate::approximation(int digits) const {
  if (rational) return *rational;
  const auto box = algebraic->enclosure(digits);
  return {(box[0].lower + box[0].upper) / 2, (box[1].lower + box[1].upper) / 2, (box[2].lower + box[2].upper) / 2};
}

Candidate rational_candidate(const Vec3q& x) { return {x, std::nullopt}; }

Candidate algebraic_candidate(AlgebraicPoint p) {
  if (p.degree() == 1)
    if (auto x = p.rational()) return {*x, std::nullopt};
  return {std::nullopt, std::move(p)};
}

bool same_point(const Candidate& a, const Candidate& b) {
  if (a.rational && b.rational) return *a.rational == *b.rational;
  for (const Vec3q& e : {Vec3q{Rational(1), Rational(0), Rational(0)}, Vec3q{Rational(0), Rational(1), Rational(0)},
                         Vec3q{Rational(0), Rational(0), Rational(1)}})
    if (a.compare_along(e, b) != 0) return false;
  return true;
}

const Candidate& preferred_witness(const std::vector<Candidate>& points) {
  const auto r = std::find_if(points.begin(), points.end(), [](const Candidate& x) { return x.rational.has_value(); });
  return r != points.end() ? *r : points.front();
}

bool structural_pair(const std::vector<const PieceBoundary*>& bounds, const Quadric& a, const Quadric& b) {
  for (const PieceBoundary* f : bounds) {
    const std::size_t n = f->vertices.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3q& p = f->vertices[k];
      const Vec3q e = f->vertices[(k + 1) % n] - p;
      if (contains_line(a, p, e) && contains_line(b, p, e) && cylinder_along(a, e) && cylinder_along(b, e) &&
          meet_exactly_in_line(a, b, p, e))
        return true;
    }
  }
  return false;
}

std::optional<Vec3q> common_apex(const std::vector<const PieceBoundary*>& bounds, const Quadric& a, const Quadric& b) {
  for (const PieceBoundary* f : bounds)
    for (const Vec3q& v : f->vertices)
      if (homogeneous_about(a, v) && homogeneous_about(b, v)) return v;
  return std::nullopt;
}

bool common_apex(const std::vector<const PieceBoundary*>& bounds, const Quadric& a, const Quadric& b, const Quadric& c) {
  for (const PieceBoundary* f : bounds)
    for (const Vec3q& v : f->vertices)
      if (homogeneous_about(a, v) && homogeneous_about(b, v) && homogeneous_about(c, v)) return true;
  return false;
}

}  // namespace regrasp
