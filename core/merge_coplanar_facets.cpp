#include "core/merge_coplanar_facets.h"

#include "core/face_geometry.h"

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <map>
#include <utility>

namespace regrasp {
namespace {

using DirectedEdge = std::pair<std::size_t, std::size_t>;

struct CoplanarGroup {
  std::vector<std::size_t> members;   // facet ids, ascending
  std::vector<std::size_t> boundary;  // the union's boundary cycle, empty when the union is not a disk
  std::vector<std::size_t> polygon;   // boundary without its removable straight vertices
  bool merged = false;
};

std::map<DirectedEdge, std::size_t> face_of_directed_edge(const std::vector<Face>& facets) {
  std::map<DirectedEdge, std::size_t> owner;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const auto& vs = facets[f].vertices;
    for (std::size_t k = 0; k < vs.size(); ++k) owner[{vs[k], vs[(k + 1) % vs.size()]}] = f;
  }
  return owner;
}

std::vector<CoplanarGroup> coplanar_groups(const std::vector<Face>& facets,
                                           const std::map<DirectedEdge, std::size_t>& owner) {
  boost::disjoint_sets_with_storage<> sets(facets.size());
  for (const auto& [edge, f] : owner) {
    const std::size_t g = owner.at({edge.second, edge.first});  // exists: the surface is closed
    if (facets[f].normal == facets[g].normal) sets.union_set(f, g);
  }
  std::map<std::size_t, std::size_t> group_of_root;
  std::vector<CoplanarGroup> groups;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    auto [it, fresh] = group_of_root.try_emplace(sets.find_set(f), groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].members.push_back(f);
  }
  return groups;
}

// The boundary of the union of a group as one vertex cycle, or {} if it is not a single cycle
// (a hole, or two parts of the group touching at a vertex).
std::vector<std::size_t> boundary_cycle(const CoplanarGroup& group, const std::vector<Face>& facets,
                                        const std::map<DirectedEdge, std::size_t>& owner,
                                        const std::vector<std::size_t>& group_of_facet) {
  std::map<std::size_t, std::size_t> next;
  std::size_t start = 0;
  for (std::size_t f : group.members) {
    const auto& vs = facets[f].vertices;
    for (std::size_t k = 0; k < vs.size(); ++k) {
      const std::size_t a = vs[k], b = vs[(k + 1) % vs.size()];
      if (group_of_facet[owner.at({b, a})] == group_of_facet[f]) continue;  // an edge inside the union
      if (next.empty()) start = a;
      if (!next.emplace(a, b).second) return {};
    }
  }
  std::vector<std::size_t> cycle{start};
  for (std::size_t v = next.at(start); v != start; v = next.at(v)) {
    if (cycle.size() == next.size()) return {};
    cycle.push_back(v);
  }
  return cycle.size() == next.size() ? cycle : std::vector<std::size_t>{};
}

// Vertex v of the cycle between u and w, with the boundary running straight on through it.
bool runs_straight(const Vec3q& u, const Vec3q& v, const Vec3q& w) {
  const Vec3q in = v - u, out = w - v;
  return is_zero(cross(in, out)) && sgn(dot(in, out)) > 0;
}

// How many output faces meet at each vertex, for the current merge decisions.
std::vector<int> faces_at_vertex(std::size_t vertex_count, const std::vector<CoplanarGroup>& groups,
                                 const std::vector<Face>& facets) {
  std::vector<int> count(vertex_count, 0);
  for (const CoplanarGroup& group : groups) {
    if (group.merged) {
      for (std::size_t v : group.boundary) ++count[v];
    } else {
      for (std::size_t f : group.members)
        for (std::size_t v : facets[f].vertices) ++count[v];
    }
  }
  return count;
}

// Drops the straight boundary vertices met by two faces only (both faces then run straight there),
// and keeps the merge only if what remains is strictly convex. Returns whether the decision changed.
bool settle_merge(CoplanarGroup& group, const std::vector<Vec3q>& vertices, const std::vector<int>& count) {
  const auto& cycle = group.boundary;
  const std::size_t m = cycle.size();
  group.polygon.clear();
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t v = cycle[k];
    if (count[v] == 2 && runs_straight(vertices[cycle[(k + m - 1) % m]], vertices[v], vertices[cycle[(k + 1) % m]]))
      continue;
    group.polygon.push_back(v);
  }
  std::vector<Vec3q> points;
  for (std::size_t v : group.polygon) points.push_back(vertices[v]);
  if (group.polygon.size() >= 3 && !convex_polygon_defect(points, group.polygon)) return false;
  group.merged = false;
  return true;
}

}  // namespace

std::vector<Face> merge_coplanar_facets(const std::vector<Vec3q>& vertices, const std::vector<Face>& facets) {
  const auto owner = face_of_directed_edge(facets);
  std::vector<CoplanarGroup> groups = coplanar_groups(facets, owner);
  std::vector<std::size_t> group_of_facet(facets.size());
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t f : groups[g].members) group_of_facet[f] = g;
  for (CoplanarGroup& group : groups) {
    if (group.members.size() < 2) continue;
    group.boundary = boundary_cycle(group, facets, owner, group_of_facet);
    group.merged = !group.boundary.empty();
  }
  // Undoing a merge adds faces around its vertices, which can make a straight vertex of a
  // neighbouring merge irremovable; repeat until no decision changes (each round undoes one or more).
  for (bool changed = true; changed;) {
    changed = false;
    const std::vector<int> count = faces_at_vertex(vertices.size(), groups, facets);
    for (CoplanarGroup& group : groups)
      if (group.merged && settle_merge(group, vertices, count)) changed = true;
  }
  std::vector<Face> faces;
  for (const CoplanarGroup& group : groups) {
    if (group.merged)
      faces.push_back({group.polygon, facets[group.members.front()].normal, group.members});
    else
      for (std::size_t f : group.members) faces.push_back(facets[f]);
  }
  std::sort(faces.begin(), faces.end(),
            [](const Face& a, const Face& b) { return a.source_facets.front() < b.source_facets.front(); });
  return faces;
}

}  // namespace regrasp
