#include "graph/plan/grasp_validity.h"

#include "core/contact_region.h"
#include "core/piece.h"
#include "core/theta_spanning.h"
#include "quadric/faceted/faceted_pyramid.h"
#include "quadric/faceted/faceted_volume.h"
#include "quadric/faceted/piece_lp.h"

#include <set>

namespace regrasp {

const char* to_string(GraspDefect defect) {
  switch (defect) {
    case GraspDefect::none: return "valid";
    case GraspDefect::contact_outside_face: return "contact outside its face";
    case GraspDefect::repeated_face: return "two contacts on one face";
    case GraspDefect::not_theta_spanning: return "not theta-spanning";
    case GraspDefect::no_concurrency_point: return "no common concurrency point";
    case GraspDefect::undecided: return "concurrency point undecided";
  }
  return "?";
}

namespace {

std::string text(const FingerContact& c) {
  return "F" + std::to_string(c.face) + ":" + to_string(c.point.x) + "," + to_string(c.point.y) + "," +
         to_string(c.point.z);
}

// Strictly inside the double cone at p about N: |x - p|^2 |N|^2 < (1 + mu^2) ((x - p)·N)^2 (so h != 0).
bool strictly_in_double_cone(const Vec3q& x, const FingerContact& c, const Vec3q& normal, const Rational& mu) {
  const Vec3q d = x - c.point;
  const Rational h = dot(d, normal);
  return squared_length(d) * squared_length(normal) < (1 + mu * mu) * h * h;
}

// The LP of one sign pattern: x in p_i + s_i Pyr_i for every i, Pyr_i = {d : f·d >= 0 for its facets f}.
PieceSolution cone_lp(const std::array<FingerContact, 4>& contacts, const std::array<FacetedPyramid, 4>& pyramids,
                      PiecePattern pattern) {
  std::array<FacetedVolume, 4> cones;
  std::vector<const FacetedVolume*> pointers;
  for (std::size_t i = 0; i < 4; ++i) {
    const Rational s = side_of(pattern, i) == Side::below ? -1 : 1;
    for (const Vec3q& f : pyramids[i].facet_normals) {
      const Vec3q g = s * f;
      cones[i].halfspaces.push_back(HalfSpace{g, dot(g, contacts[i].point)});
    }
    pointers.push_back(&cones[i]);
  }
  return solve_piece(pointers);
}

}  // namespace

GraspValidity check_grasp(const Polyhedron& polyhedron, const Rational& mu, const std::array<FingerContact, 4>& contacts,
                       const std::vector<Vec3q>& candidates) {
  std::array<UnionVolume, 4> volumes{UnionVolume(polyhedron, contacts[0].face, mu), UnionVolume(polyhedron, contacts[1].face, mu),
                                     UnionVolume(polyhedron, contacts[2].face, mu), UnionVolume(polyhedron, contacts[3].face, mu)};
  std::array<Vec3q, 4> normals;
  std::set<std::size_t> faces;
  for (std::size_t i = 0; i < 4; ++i) {
    // A contact on its face is its own contact region at x = p (radius 0, pi(p) = p).
    if (!in_contact_region(volumes[i], contacts[i].point, contacts[i].point))
      return {GraspDefect::contact_outside_face, "contact " + std::to_string(i + 1) + " (" + text(contacts[i]) +
                                                     ") is not on face " + std::to_string(contacts[i].face), {}};
    if (!faces.insert(contacts[i].face).second)
      return {GraspDefect::repeated_face, "contacts on face " + std::to_string(contacts[i].face) +
                                              " twice: a grasp needs four distinct faces", {}};
    normals[i] = polyhedron.faces[contacts[i].face].normal;
  }
  if (!theta_positively_spans(normals, mu))
    return {GraspDefect::not_theta_spanning, "the normals of faces " + std::to_string(contacts[0].face) + ", " +
                                                 std::to_string(contacts[1].face) + ", " + std::to_string(contacts[2].face) +
                                                 ", " + std::to_string(contacts[3].face) + " do not theta-positively span R^3", {}};
  auto strictly_concurrent = [&](const Vec3q& x) {
    for (std::size_t i = 0; i < 4; ++i)
      if (!strictly_in_double_cone(x, contacts[i], normals[i], mu)) return false;
    return true;
  };
  for (const Vec3q& x : candidates)
    if (strictly_concurrent(x)) return {GraspDefect::none, "", x};
  // Finer pyramids close the gap between inner and outer; a tie (cones touching) stays undecided.
  for (std::size_t facets : {8, 32, 128}) {
    std::array<FacetedPyramid, 4> inner, outer;
    for (std::size_t i = 0; i < 4; ++i) {
      inner[i] = faceted_pyramid(normals[i], mu, facets, PyramidKind::inner);
      outer[i] = faceted_pyramid(normals[i], mu, facets, PyramidKind::outer);
    }
    bool all_outer_empty = true;
    for (PiecePattern pattern = 0; pattern < 16; ++pattern) {
      const PieceSolution s = cone_lp(contacts, inner, pattern);
      if (s.status == PieceStatus::interior && strictly_concurrent(s.point)) return {GraspDefect::none, "", s.point};
      if (cone_lp(contacts, outer, pattern).status != PieceStatus::empty) all_outer_empty = false;
    }
    if (all_outer_empty)
      return {GraspDefect::no_concurrency_point,
              "no point x0 has every contact in its independent contact region R_i(x0) (the 16 outer-pyramid "
              "LPs are empty)", {}};
  }
  return {GraspDefect::undecided,
          "the friction cones at the contacts may only touch: no concurrency point with room found, none excluded", {}};
}

}  // namespace regrasp
