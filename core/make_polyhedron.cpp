#include "core/make_polyhedron.h"

#include "core/errors.h"
#include "core/face_crossing.h"
#include "core/face_geometry.h"
#include "core/merge_coplanar_facets.h"
#include "core/point_order.h"

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <map>
#include <utility>

namespace regrasp {
namespace {

using Facets = std::vector<std::vector<std::size_t>>;

class Complaint {
 public:
  explicit Complaint(const std::string& source) : source_(source) {}
  [[noreturn]] void about_object(const std::string& reason) const { throw InputError(source_ + ": " + reason); }
  [[noreturn]] void about_face(std::size_t f, const std::string& reason) const {
    std::string where = "face ";
    where += std::to_string(f);
    about_object(where + ": " + reason);
  }

 private:
  const std::string& source_;
};

std::string point_text(const Vec3q& p) {
  std::string text = "(";
  text += to_string(p.x) + ", " + to_string(p.y) + ", " + to_string(p.z) + ")";
  return text;
}

std::string edge_text(std::size_t a, std::size_t b) {
  return "edge " + std::to_string(a) + "-" + std::to_string(b);
}

void check_vertex_lists(const Facets& facets, std::size_t vertex_count, const Complaint& complain) {
  if (facets.empty()) complain.about_object("empty object (no faces)");
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const auto& vs = facets[f];
    if (vs.size() < 3) complain.about_face(f, "fewer than 3 vertices (" + std::to_string(vs.size()) + ")");
    for (std::size_t v : vs)
      if (v >= vertex_count)
        complain.about_face(f, "vertex index " + std::to_string(v) + " out of range (the object has " +
                                   std::to_string(vertex_count) + " vertices)");
    std::vector<std::size_t> sorted = vs;
    std::sort(sorted.begin(), sorted.end());
    if (auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end())
      complain.about_face(f, "vertex " + std::to_string(*twice) + " repeated");
  }
}

// Two vertex ids at one point would hide a pinched or open surface from the edge checks.
void check_distinct_points(const std::vector<Vec3q>& vertices, const Facets& facets, const Complaint& complain) {
  std::map<Vec3q, std::size_t, PointLess> id_at;
  std::vector<bool> used(vertices.size(), false);
  for (const auto& vs : facets)
    for (std::size_t v : vs) used[v] = true;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if (!used[v]) continue;
    auto [it, fresh] = id_at.try_emplace(vertices[v], v);
    if (!fresh)
      complain.about_object("vertices " + std::to_string(it->second) + " and " + std::to_string(v) +
                            " are the same point " + point_text(vertices[v]));
  }
}

std::vector<Face> convex_faces(const std::vector<Vec3q>& vertices, const Facets& facets, const Complaint& complain) {
  std::vector<Face> faces;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    std::vector<Vec3q> polygon;
    for (std::size_t v : facets[f]) polygon.push_back(vertices[v]);
    if (auto defect = convex_polygon_defect(polygon, facets[f])) complain.about_face(f, *defect);
    faces.push_back({facets[f], primitive_integer_vector(-newell_normal(polygon)), {f}});
  }
  return faces;
}

// Every edge in exactly two faces, traversed once each way; no two faces folded onto each other.
void check_closed_surface(const std::vector<Face>& faces, const Complaint& complain) {
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> faces_of_edge;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& vs = faces[f].vertices;
    for (std::size_t k = 0; k < vs.size(); ++k)
      faces_of_edge[std::minmax(vs[k], vs[(k + 1) % vs.size()])].push_back(f);
  }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& vs = faces[f].vertices;
    for (std::size_t k = 0; k < vs.size(); ++k) {
      const std::size_t a = vs[k], b = vs[(k + 1) % vs.size()];
      const auto& sharing = faces_of_edge.at(std::minmax(a, b));
      if (sharing.size() == 1)
        complain.about_face(f, edge_text(a, b) + " belongs to no other face (open surface)");
      if (sharing.size() > 2)
        complain.about_face(f, edge_text(a, b) + " is shared by " + std::to_string(sharing.size()) +
                                   " faces (non-manifold edge)");
      const std::size_t g = sharing[0] == f ? sharing[1] : sharing[0];
      const auto& ws = faces[g].vertices;
      const auto at = std::find(ws.begin(), ws.end(), a) - ws.begin();
      if (ws[(at + 1) % ws.size()] == b)
        complain.about_face(std::max(f, g), edge_text(a, b) + " is traversed in the same direction by faces " +
                                                std::to_string(std::min(f, g)) + " and " +
                                                std::to_string(std::max(f, g)) + " (inconsistent orientation)");
      if (faces[f].normal == -faces[g].normal)
        complain.about_face(std::max(f, g), "folded back onto face " + std::to_string(std::min(f, g)) +
                                                " along " + edge_text(a, b) + " (zero dihedral angle)");
    }
  }
}

// Around each vertex the faces must form one fan (one cycle through the shared edges); two cones
// touching at their apex pass the edge checks but fail here.
void check_manifold_vertices(const std::vector<Face>& faces, std::size_t vertex_count, const Complaint& complain) {
  struct Corner {
    std::size_t prev, next;
  };
  std::vector<std::vector<Corner>> corners(vertex_count);
  for (const Face& face : faces) {
    const auto& vs = face.vertices;
    const std::size_t m = vs.size();
    for (std::size_t k = 0; k < m; ++k) corners[vs[k]].push_back({vs[(k + m - 1) % m], vs[(k + 1) % m]});
  }
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const auto& around = corners[v];
    if (around.empty()) continue;
    // The face after corner c across edge v-c.next is the corner whose prev is c.next.
    std::size_t walked = 0;
    std::size_t c = 0;
    do {
      const std::size_t next = around[c].next;
      c = std::find_if(around.begin(), around.end(), [&](const Corner& d) { return d.prev == next; }) - around.begin();
      ++walked;
    } while (c != 0);
    if (walked != around.size())
      complain.about_object("vertex " + std::to_string(v) + " is non-manifold (its faces form more than one fan)");
  }
}

void check_single_shell(const std::vector<Face>& faces, const Complaint& complain) {
  boost::disjoint_sets_with_storage<> shells(faces.size());
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> first_face_of_edge;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& vs = faces[f].vertices;
    for (std::size_t k = 0; k < vs.size(); ++k) {
      auto [it, fresh] = first_face_of_edge.try_emplace(std::minmax(vs[k], vs[(k + 1) % vs.size()]), f);
      if (!fresh) shells.union_set(it->second, f);
    }
  }
  for (std::size_t f = 1; f < faces.size(); ++f)
    if (shells.find_set(f) != shells.find_set(std::size_t{0}))
      complain.about_face(f, "not connected to face 0 (the surface has more than one shell)");
}

// 6 x the signed volume, positive iff the faces are counter-clockwise seen from outside.
Rational six_volume(const std::vector<Vec3q>& vertices, const std::vector<Face>& faces) {
  Rational sum = 0;
  for (const Face& face : faces) {
    const auto& vs = face.vertices;
    for (std::size_t k = 1; k + 1 < vs.size(); ++k)
      sum += determinant(vertices[vs[0]], vertices[vs[k]], vertices[vs[k + 1]]);
  }
  return sum;
}

// Keeps only the vertices some face uses, in their input order.
Polyhedron compact(const std::vector<Vec3q>& vertices, std::vector<Face> faces) {
  constexpr std::size_t kUnused = static_cast<std::size_t>(-1);
  std::vector<std::size_t> new_id(vertices.size(), kUnused);
  for (const Face& face : faces)
    for (std::size_t v : face.vertices) new_id[v] = 0;
  Polyhedron p;
  for (std::size_t v = 0; v < vertices.size(); ++v)
    if (new_id[v] != kUnused) {
      new_id[v] = p.vertices.size();
      p.vertices.push_back(vertices[v]);
    }
  for (Face& face : faces)
    for (std::size_t& v : face.vertices) v = new_id[v];
  p.faces = std::move(faces);
  return p;
}

}  // namespace

Polyhedron make_polyhedron(std::vector<Vec3q> vertices, const Facets& facets, const std::string& source,
                           const PolyhedronOptions& options) {
  const Complaint complain(source);
  check_vertex_lists(facets, vertices.size(), complain);
  check_distinct_points(vertices, facets, complain);
  std::vector<Face> faces = convex_faces(vertices, facets, complain);
  check_closed_surface(faces, complain);
  check_manifold_vertices(faces, vertices.size(), complain);
  check_single_shell(faces, complain);
  if (auto crossing = first_face_crossing(vertices, faces))
    complain.about_face(crossing->second, "intersects face " + std::to_string(crossing->first) +
                                              " away from their common vertices and edges (the surface meets itself)");
  if (sgn(six_volume(vertices, faces)) <= 0)
    complain.about_object("faces are oriented inward (signed volume <= 0; faces must be counter-clockwise "
                          "seen from outside)");
  if (options.merge_coplanar) faces = merge_coplanar_facets(vertices, faces);
  return compact(vertices, std::move(faces));
}

}  // namespace regrasp
