#include "quadric/certificates/touching_witness.h"

#include <algorithm>
#include <map>
#include <utility>

namespace regrasp {

bool in_every_factor(const std::vector<UnionVolume>& volumes, const std::vector<PieceFace>& piece, const Vec3q& x) {
  for (const PieceFace& p : piece)
    if (volumes[p.face].locate(x, p.side) == Location::outside) return false;
  return true;
}

std::optional<Vec3q> touching_witness(const Polyhedron& polyhedron, const std::vector<UnionVolume>& volumes,
                                      const std::vector<PieceFace>& piece, const std::vector<Vec3q>& first) {
  for (const Vec3q& x : first)
    if (in_every_factor(volumes, piece, x)) return x;
  // Vertices by the number of factors whose face has them (ties by index: deterministic).
  std::map<std::size_t, int> count;
  std::map<std::pair<std::size_t, std::size_t>, int> edges;
  for (const PieceFace& p : piece) {
    const std::vector<std::size_t>& v = polyhedron.faces[p.face].vertices;
    for (std::size_t k = 0; k < v.size(); ++k) {
      ++count[v[k]];
      ++edges[std::minmax(v[k], v[(k + 1) % v.size()])];
    }
  }
  std::vector<std::pair<int, std::size_t>> order;
  for (const auto& [vertex, c] : count) order.push_back({-c, vertex});
  std::sort(order.begin(), order.end());
  for (const auto& [c, vertex] : order)
    if (in_every_factor(volumes, piece, polyhedron.vertices[vertex])) return polyhedron.vertices[vertex];
  for (const auto& [edge, c] : edges) {
    if (c < 2) continue;
    const Vec3q mid = Rational(1, 2) * (polyhedron.vertices[edge.first] + polyhedron.vertices[edge.second]);
    if (in_every_factor(volumes, piece, mid)) return mid;
  }
  return std::nullopt;
}

}  // namespace regrasp
