// Rational inner and outer pyramids of the friction cone: double construction, exact verification.
#include "quadric/faceted/faceted_pyramid.h"

#include "core/face_geometry.h"
#include "core/precondition.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace regrasp {
namespace {

// A double rounded to the grid 2^-bits (an exact dyadic rational with a small denominator).
Rational on_grid(double value, int bits) {
  Rational r(Integer(std::nearbyint(std::ldexp(value, bits))), Integer(1) << bits);
  r.canonicalize();
  return r;
}

// The double construction: N/|N| + rho (cos phi_k u + sin phi_k w), phi_k = 2 pi k / m, rounded to the grid.
std::vector<Vec3q> ring_generators(const Vec3q& normal, double rho, std::size_t m) {
  const Vec3d n0 = convert<double>(normal, [](const Rational& q) { return q.get_d(); });
  const double len = std::sqrt(dot(n0, n0));
  const Vec3d n = (1 / len) * n0;
  // u: orthogonal to n, from the coordinate axis least aligned with n.
  Vec3d axis{1, 0, 0};
  if (std::abs(n.y) <= std::abs(n.x) && std::abs(n.y) <= std::abs(n.z)) axis = {0, 1, 0};
  else if (std::abs(n.z) <= std::abs(n.x) && std::abs(n.z) <= std::abs(n.y)) axis = {0, 0, 1};
  Vec3d u = cross(n, axis);
  u = (1 / std::sqrt(dot(u, u))) * u;
  const Vec3d w = cross(n, u);
  std::vector<Vec3q> out;
  for (std::size_t k = 0; k < m; ++k) {
    const double phi = 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(m);
    const Vec3d d = n + rho * (std::cos(phi) * u + std::sin(phi) * w);
    out.push_back(primitive_integer_vector({on_grid(d.x, 24), on_grid(d.y, 24), on_grid(d.z, 24)}));
  }
  return out;
}

}  // namespace

std::vector<Vec3q> pyramid_facet_normals(const std::vector<Vec3q>& generators, const Vec3q& normal) {
  std::vector<Vec3q> out;
  for (std::size_t k = 0; k < generators.size(); ++k) {
    Vec3q f = cross(generators[k], generators[(k + 1) % generators.size()]);
    if (f == Vec3q{}) return {};  // coincident generators: not a pyramid
    f = primitive_integer_vector(f);
    out.push_back(sgn(dot(f, normal)) < 0 ? -f : f);
  }
  return out;
}

const char* to_string(PyramidKind kind) { return kind == PyramidKind::inner ? "inner" : "outer"; }

bool in_friction_cone(const Vec3q& d, const Vec3q& normal, const Rational& mu) {
  const Rational dn = dot(d, normal);
  return sgn(dn) > 0 && (1 + mu * mu) * dn * dn >= squared_length(d) * squared_length(normal);
}

bool halfspace_contains_friction_cone(const Vec3q& f, const Vec3q& normal, const Rational& mu) {
  const Rational fn = dot(f, normal);
  return sgn(fn) > 0 && (1 + mu * mu) * fn * fn >= mu * mu * squared_length(f) * squared_length(normal);
}

bool verify_pyramid(const FacetedPyramid& p, const Vec3q& normal, const Rational& mu) {
  const std::size_t m = p.generators.size();
  if (m < 3 || p.facet_normals.size() != m) return false;
  for (std::size_t k = 0; k < m; ++k) {
    const Vec3q& f = p.facet_normals[k];
    if (dot(f, p.generators[k]) != 0 || dot(f, p.generators[(k + 1) % m]) != 0) return false;
    for (const Vec3q& g : p.generators)
      if (sgn(dot(f, g)) < 0) return false;
    if (p.kind == PyramidKind::outer && !halfspace_contains_friction_cone(f, normal, mu)) return false;
    if (p.kind == PyramidKind::inner && !in_friction_cone(p.generators[k], normal, mu)) return false;
  }
  return true;
}

FacetedPyramid faceted_pyramid(const Vec3q& normal, const Rational& mu, std::size_t facets, PyramidKind kind) {
  REGRASP_PRECONDITION(sgn(mu) > 0, "mu must be positive, got " + to_string(mu));
  REGRASP_PRECONDITION(facets >= 3, "at least 3 facets are needed, got " + std::to_string(facets));
  REGRASP_PRECONDITION(normal != Vec3q{}, "the normal must not be zero");
  const double tan_theta = mu.get_d();
  const double circumscribed = tan_theta / std::cos(std::numbers::pi / static_cast<double>(facets));
  // Start 2^-20 inside (outside) the exact radius; each failure doubles the margin.
  for (double margin = 0x1p-20; margin < 0.5; margin *= 2) {
    const double rho = kind == PyramidKind::inner ? tan_theta * (1 - margin) : circumscribed * (1 + margin);
    FacetedPyramid p{kind, ring_generators(normal, rho, facets), {}};
    p.facet_normals = pyramid_facet_normals(p.generators, normal);
    if (verify_pyramid(p, normal, mu)) return p;
  }
  throw std::logic_error("faceted_pyramid: no verified pyramid for mu = " + to_string(mu));
}

}  // namespace regrasp
