// The objects bundled under data/objects/: how each is made, exactly, from integer coordinates.
// Shared by the make_objects tool (which writes them) and tests/core/bundled_objects_test.cpp (which checks them).
#pragma once

#include "core/convex_hull.h"
#include "core/make_polyhedron.h"
#include "core/object_properties.h"
#include "core/random_polyhedron.h"
#include "core/write_off.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace regrasp::objects {

struct BundledObject {
  std::string file;  // name under data/objects/
  std::string how;   // one line for the README table
  bool convex;       // claimed here, checked by the tests
  Polyhedron polyhedron;
};

using Point2 = std::array<std::int64_t, 2>;
using Facets = std::vector<std::vector<std::size_t>>;

// A prism over a simple polygon (CCW in the xy-plane). Its caps are split into convex pieces along
// diagonals (each piece a CCW list of polygon indices); vertex i has its own top and bottom height,
// so the pieces of a cap fold along the diagonals instead of lying in one plane. make_polyhedron
// rejects any piece the heights make non-planar.
inline Polyhedron folded_prism(const std::vector<Point2>& polygon, const Facets& pieces,
                               const std::vector<std::int64_t>& top, const std::vector<std::int64_t>& bottom,
                               const std::string& name) {
  const std::size_t n = polygon.size();
  std::vector<Vec3q> vertices;
  for (std::size_t i = 0; i < n; ++i) vertices.push_back(Vec3q{polygon[i][0], polygon[i][1], top[i]});
  for (std::size_t i = 0; i < n; ++i) vertices.push_back(Vec3q{polygon[i][0], polygon[i][1], bottom[i]});
  Facets facets;
  for (std::size_t i = 0; i < n; ++i) facets.push_back({n + i, n + (i + 1) % n, (i + 1) % n, i});
  for (const auto& piece : pieces) facets.push_back(piece);
  for (const auto& piece : pieces) {
    std::vector<std::size_t> reversed;
    for (auto it = piece.rbegin(); it != piece.rend(); ++it) reversed.push_back(n + *it);
    facets.push_back(reversed);
  }
  return make_polyhedron(std::move(vertices), facets, name);
}

inline std::vector<std::int64_t> negated(std::vector<std::int64_t> heights) {
  for (auto& h : heights) h = -h;
  return heights;
}

// Every signed permutation of (a, b, c) that `keep` accepts, each once.
template <class Keep>
std::vector<Vec3q> signed_permutations(std::array<std::int64_t, 3> abc, Keep keep) {
  std::vector<Vec3q> points;
  std::sort(abc.begin(), abc.end());
  do {
    for (int signs = 0; signs < 8; ++signs) {
      std::array<std::int64_t, 3> p = abc;
      for (int k = 0; k < 3; ++k)
        if (signs >> k & 1) p[k] = -p[k];
      const Vec3q v{p[0], p[1], p[2]};
      if (keep(p) && std::find(points.begin(), points.end(), v) == points.end()) points.push_back(v);
    }
  } while (std::next_permutation(abc.begin(), abc.end()));
  return points;
}

inline std::vector<Vec3q> signed_permutations(std::array<std::int64_t, 3> abc) {
  return signed_permutations(abc, [](const std::array<std::int64_t, 3>&) { return true; });
}

inline bool even_minus_signs(const std::array<std::int64_t, 3>& p) {
  return ((p[0] < 0) + (p[1] < 0) + (p[2] < 0)) % 2 == 0;
}

// paper-a: a U-shaped prism (8 sides); each cap is three convex quadrilaterals folded along the two
// diagonals from the U's inner corners, heights 3 + max(0, y - x, x + y - 6) / 2.
inline Polyhedron u_prism() {
  const std::vector<Point2> u = {{0, 0}, {6, 0}, {6, 4}, {4, 4}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  const Facets pieces = {{0, 5, 6, 7}, {0, 1, 4, 5}, {1, 2, 3, 4}};
  std::vector<std::int64_t> top;
  for (const auto& [x, y] : u) top.push_back(3 + std::max({std::int64_t{0}, y - x, x + y - 6}) / 2);
  return folded_prism(u, pieces, top, negated(top), "paper-a");
}

// paper-b: a plus-shaped prism (12 sides); each cap is the centre square, cut into two triangles on
// its diagonal, and four arm quadrilaterals, all at different slopes.
inline Polyhedron cross_prism() {
  const std::vector<Point2> plus = {{2, 0}, {4, 0}, {4, 2}, {6, 2}, {6, 4}, {4, 4},
                                    {4, 6}, {2, 6}, {2, 4}, {0, 4}, {0, 2}, {2, 2}};
  const Facets pieces = {{11, 2, 5}, {11, 5, 8}, {0, 1, 2, 11}, {2, 3, 4, 5}, {5, 6, 7, 8}, {8, 9, 10, 11}};
  // Centre corners at 3 and 4 alternately; each arm is the plane through its inner edge dropping by 1 outwards.
  const std::vector<std::int64_t> top = {2, 3, 4, 3, 2, 3, 2, 3, 4, 3, 2, 3};
  return folded_prism(plus, pieces, top, negated(top), "paper-b");
}

// paper-d: a ten-pointed star prism (20 sides); each cap is the inner decagon (integer points of the
// circle of radius 5) and ten spike triangles sloping down to the tips p + q of the decagon's edges pq.
inline Polyhedron star_prism() {
  const std::vector<Point2> decagon = {{5, 0},   {4, 3},   {3, 4},  {-3, 4}, {-4, 3},
                                       {-5, 0}, {-4, -3}, {-3, -4}, {3, -4}, {4, -3}};
  std::vector<Point2> star;
  std::vector<std::int64_t> top;
  Facets pieces(1);
  for (std::size_t i = 0; i < decagon.size(); ++i) {
    const Point2 &p = decagon[i], &q = decagon[(i + 1) % decagon.size()];
    star.push_back(p);
    star.push_back({p[0] + q[0], p[1] + q[1]});
    top.insert(top.end(), {3, 1});
    pieces[0].push_back(2 * i);
    pieces.push_back({2 * i, 2 * i + 1, (2 * i + 2) % (2 * decagon.size())});
  }
  return folded_prism(star, pieces, top, negated(top), "paper-d");
}

inline std::string random_hull_how(int points, unsigned seed) {
  return "hull of " + std::to_string(points) + " random integer points with 999² < x² + y² + z² ≤ 1000², seed " +
         std::to_string(seed) + " (core/random_polyhedron.h)";
}

// The integer points p with a x² + b y² + c z² <= r: hulls of these have polygons of many sizes.
inline std::vector<Vec3q> lattice_ellipsoid(std::array<std::int64_t, 3> abc, std::int64_t r) {
  std::vector<Vec3q> points;
  const auto& [a, b, c] = abc;
  for (std::int64_t x = -r; x <= r; ++x)
    for (std::int64_t y = -r; y <= r; ++y)
      for (std::int64_t z = -r; z <= r; ++z)
        if (a * x * x + b * y * y + c * z * z <= r) points.push_back(Vec3q{x, y, z});
  return points;
}

inline std::vector<Vec3q> rhombic_dodecahedron_points() {
  std::vector<Vec3q> points = signed_permutations({1, 1, 1});
  for (const Vec3q& p : signed_permutations({0, 0, 2})) points.push_back(p);
  return points;
}

inline std::vector<BundledObject> bundled_objects() {
  auto hull = [](std::vector<Vec3q> points) { return convex_hull_polyhedron(points); };
  return {
      {"paper-a-14.off", "U-shaped prism, caps folded into three quadrilaterals each", false, u_prism()},
      {"paper-b-24.off", "plus-shaped prism, caps folded into two triangles and four arms each", false,
       cross_prism()},
      {"paper-c-40.off", "hull of the integer points with x² + 2y² + 4z² ≤ 28", true,
       hull(lattice_ellipsoid({1, 2, 4}, 28))},
      {"paper-d-42.off", "ten-pointed star prism, caps a decagon and ten spike triangles each", false, star_prism()},
      {"tetrahedron.off", "hull of (1,1,1) with an even number of sign changes", true,
       hull(signed_permutations({1, 1, 1}, even_minus_signs))},
      {"cube.off", "hull of (±1,±1,±1)", true, hull(signed_permutations({1, 1, 1}))},
      {"octahedron.off", "hull of the permutations of (±1,0,0)", true, hull(signed_permutations({0, 0, 1}))},
      {"cuboctahedron.off", "hull of the permutations of (±1,±1,0)", true, hull(signed_permutations({0, 1, 1}))},
      {"truncated-tetrahedron.off", "hull of the permutations of (±1,±1,±3) with an even number of minus signs",
       true, hull(signed_permutations({1, 1, 3}, even_minus_signs))},
      {"truncated-octahedron.off", "hull of the permutations of (0,±1,±2)", true,
       hull(signed_permutations({0, 1, 2}))},
      {"rhombic-dodecahedron.off", "hull of (±1,±1,±1) and the permutations of (±2,0,0) (Catalan solid)", true,
       hull(rhombic_dodecahedron_points())},
      {"random-20.off", random_hull_how(12, 1), true, random_convex_polyhedron(1, 12)},
      {"random-42.off", random_hull_how(23, 4), true, random_convex_polyhedron(4, 23)},
      {"random-80.off", random_hull_how(42, 1), true, random_convex_polyhedron(1, 42)},
      {"random-160.off", random_hull_how(82, 1), true, random_convex_polyhedron(1, 82)},
      {"random-400.off", random_hull_how(202, 1), true, random_convex_polyhedron(1, 202)},
  };
}

// The exact OFF text of one object, as committed under data/objects/.
inline std::string off_text(const Polyhedron& p) {
  std::ostringstream out;
  write_off(out, p);
  return out.str();
}

// "8×3 6×4": how many faces of each size.
inline std::string face_sizes(const Polyhedron& p) {
  std::map<std::size_t, std::size_t> count;
  for (const Face& f : p.faces) ++count[f.vertices.size()];
  std::string text;
  for (const auto& [size, n] : count) text += (text.empty() ? "" : " ") + std::to_string(n) + "×" + std::to_string(size);
  return text;
}

// data/objects/README.md: what the objects are and a table of every one of them.
inline std::string readme_text(const std::vector<BundledObject>& objects) {
  std::ostringstream out;
  out << "# Bundled objects\n\n"
         "Generated by `apps/tools/make_objects.cpp` (definitions in `core/bundled_objects.h`); do not edit.\n"
         "Regenerate with `build/make_objects data/objects`; `tests/core/bundled_objects_test.cpp` checks that this\n"
         "reproduces every file byte for byte, and checks each object's claims below exactly.\n\n"
         "Every coordinate is an exact integer, every face a planar, strictly convex polygon (SPEC §1),\n"
         "every object a closed surface of genus 0. The `paper-*` objects stand in for the paper's Fig. 8\n"
         "(14, 24, 40 and 42 faces; its shapes are not published): three of them are not convex, so their\n"
         "caps are split into convex pieces that fold along the splitting diagonals (no two adjacent faces\n"
         "are coplanar, so merging coplanar facets leaves them unchanged). The random hulls are simplicial.\n\n"
         "No approximations: the icosahedron, the dodecahedron and the Archimedean solids not listed have\n"
         "no copy with rational coordinates (some ratio of their squared distances is irrational, e.g.\n"
         "cos 135° or cos 108° in a regular octagon or pentagon), so they are not bundled.\n"
         "`random-42.off` is the 42-face convex hull meant for the exact-graph benchmark at mu = 1/10.\n\n"
         "| file | faces | vertices | edges | convex | face sizes | how made |\n"
         "| --- | ---: | ---: | ---: | --- | --- | --- |\n";
  for (const BundledObject& o : objects)
    out << "| `" << o.file << "` | " << o.polyhedron.faces.size() << " | " << o.polyhedron.vertices.size() << " | "
        << edge_count(o.polyhedron) << " | " << (o.convex ? "yes" : "no") << " | " << face_sizes(o.polyhedron)
        << " | " << o.how << " |\n";
  return out.str();
}

}  // namespace regrasp::objects
