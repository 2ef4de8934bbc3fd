// Test helper: a sampling switching graph of a bundled object built in-process (optionally on the combos of a
// subset of faces only), and random grasps strictly inside one convex piece of a cell, for the plan tests.
#pragma once

#include "core/combos.h"
#include "core/contact_region.h"
#include "core/geometry_hash.h"
#include "core/read_polyhedron.h"
#include "core/sampling_region.h"
#include "graph/plan/plan_search.h"
#include "graph/sampling_builder.h"

#include <random>
#include <string>

namespace regrasp::testing {

struct PlannedObject {
  Polyhedron polyhedron;
  SwitchingGraph graph;
};

// faces == 0: every combo of the object; otherwise the combos among its first `faces` faces only (the
// samples are still tested against every face's union volume, so every cell and link found is real).
inline PlannedObject planned_object(const std::string& path, const Rational& mu, std::uint64_t samples,
                                    std::size_t faces = 0) {
  PlannedObject out{read_polyhedron(path), {}};
  std::vector<Vec3q> normals = face_normals(out.polyhedron);
  if (faces != 0 && faces < normals.size()) normals.resize(faces);
  std::vector<Combo> combos = enumerate_combos(normals, mu);
  out.graph = build_by_sampling(out.polyhedron, mu, std::move(combos),
                                SamplingOptions{samples, 7, paper_sampling_region(out.polyhedron), nullptr});
  out.graph.object = {path, out.polyhedron.faces.size(), geometry_hash(out.polyhedron)};
  return out;
}

// A random point near x (within 1/2^k of it, k = 4..12) with the same height signs on the combo's faces and
// strictly inside their union volumes, or x itself when none of the tries is.
inline Vec3q nearby_point(const Polyhedron& p, const Rational& mu, const Combo& combo, const Vec3q& x,
                          std::mt19937_64& rng) {
  std::uniform_int_distribution<int> digit(-8, 8);
  for (int k = 4; k <= 12; ++k) {
    const Rational scale(1, Integer(1) << (k + 3));
    const Vec3q y = x + scale * Vec3q{Rational(digit(rng)), Rational(digit(rng)), Rational(digit(rng))};
    bool ok = true;
    for (std::size_t f : combo) {
      const UnionVolume u(p, f, mu);
      const Rational hx = dot(x - face_vertex(p, f, 0), p.faces[f].normal);
      const Rational hy = dot(y - face_vertex(p, f, 0), p.faces[f].normal);
      if (u.locate(y) != Location::inside || sgn(hx) != sgn(hy)) ok = false;
    }
    if (ok) return y;
  }
  return x;
}

// Four contacts at the nearest contact points of a concurrency point x of `combo`.
inline std::array<FingerContact, 4> contacts_at(const Polyhedron& p, const Rational& mu, const Combo& combo, const Vec3q& x) {
  std::array<FingerContact, 4> out;
  for (std::size_t i = 0; i < 4; ++i) out[i] = {combo[i], nearest_contact_point(UnionVolume(p, combo[i], mu), x)};
  return out;
}

}  // namespace regrasp::testing
