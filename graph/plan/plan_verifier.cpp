#include "graph/plan/plan_verifier.h"

#include "core/geometry_hash.h"
#include "graph/plan/wrench_closure.h"
#include "quadric/faceted/faceted_pyramid.h"

#include <CGAL/CORE_Expr.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

namespace regrasp {
namespace {

using Expr = CORE::Expr;

Expr expr(const Rational& q) { return Expr(CORE::BigRat(q.get_mpq_t())); }

std::string face_name(const FingerContact& c) { return "F" + std::to_string(c.face); }
std::string finger_name(std::size_t f) { return "finger " + std::to_string(f + 1); }

// ---- Proposition 1, written from SPEC §1-§3 (not the planner's predicates)

// p lies on the face's plane and in its closed convex polygon (corners CCW seen from outside, N inward:
// p is on the inner side of every edge iff N·((v_{k+1} - v_k) x (p - v_k)) <= 0).
bool on_face(const Polyhedron& poly, const FingerContact& c) {
  const Face& face = poly.faces[c.face];
  const Vec3q& v0 = poly.vertices[face.vertices[0]];
  if (dot(c.point - v0, face.normal) != 0) return false;
  for (std::size_t k = 0; k < face.vertices.size(); ++k) {
    const Vec3q& a = poly.vertices[face.vertices[k]];
    const Vec3q& b = poly.vertices[face.vertices[(k + 1) % face.vertices.size()]];
    if (sgn(dot(face.normal, cross(b - a, c.point - a))) > 0) return false;
  }
  return true;
}

// p in R(x0): p is in the inverted friction cone at x0, i.e. the angle between x0 - p and the normal line is
// at most theta: |x0 - p|^2 |N|^2 <= (1 + mu^2) ((x0 - p)·N)^2.
bool in_region(const Polyhedron& poly, const Rational& mu, const FingerContact& c, const Vec3q& x0) {
  const Vec3q& n = poly.faces[c.face].normal;
  const Vec3q d = x0 - c.point;
  const Rational h = dot(d, n);
  return squared_length(d) * squared_length(n) <= (1 + mu * mu) * h * h;
}

double region_angle_margin(const Polyhedron& poly, const Rational& mu, const FingerContact& c, const Vec3q& x0) {
  const Vec3q& n = poly.faces[c.face].normal;
  const Vec3q d = x0 - c.point;
  const double len = std::sqrt(squared_length(d).get_d() * squared_length(n).get_d());
  const double cosine = len == 0 ? 1 : std::min(1.0, std::abs(dot(d, n).get_d()) / len);
  return std::atan(mu.get_d()) - std::acos(cosine);
}

struct Spanning {
  bool spans = false;
  double margin = 0;
};

// SPEC §2 literally: with u_i = N_i/|N_i| (exact square roots, CORE), the origin is strictly inside the
// tetrahedron conv{u_i} and its distance to every facet plane exceeds sin(theta) = mu / sqrt(1 + mu^2):
// det(b - a, c - a, -a)^2 (1 + mu^2) > mu^2 |(b - a) x (c - a)|^2.
Spanning theta_spanning(const std::array<Vec3q, 4>& normals, const Rational& mu) {
  std::array<std::array<Expr, 3>, 4> u;
  for (std::size_t i = 0; i < 4; ++i) {
    const Expr len = CORE::sqrt(expr(squared_length(normals[i])));
    u[i] = {expr(normals[i].x) / len, expr(normals[i].y) / len, expr(normals[i].z) / len};
  }
  auto sub = [](const std::array<Expr, 3>& a, const std::array<Expr, 3>& b) {
    return std::array<Expr, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  };
  auto crs = [](const std::array<Expr, 3>& a, const std::array<Expr, 3>& b) {
    return std::array<Expr, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto dt = [](const std::array<Expr, 3>& a, const std::array<Expr, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const Expr m2 = expr(mu * mu);
  const double sin_theta = mu.get_d() / std::sqrt(1 + mu.get_d() * mu.get_d());
  Spanning out{true, 1e300};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& a = u[(i + 1) % 4];
    const auto& b = u[(i + 2) % 4];
    const auto& c = u[(i + 3) % 4];
    const auto normal = crs(sub(b, a), sub(c, a));
    const Expr at_origin = -dt(normal, a);          // orientation of the origin w.r.t. facet (a, b, c)
    const Expr at_vertex = dt(normal, sub(u[i], a));  // orientation of the opposite vertex
    if (CORE::sign(at_origin) == 0 || CORE::sign(at_origin) != CORE::sign(at_vertex)) out.spans = false;
    if (CORE::sign(at_origin * at_origin * (1 + m2) - m2 * dt(normal, normal)) <= 0) out.spans = false;
    const double distance = std::abs(at_origin.doubleValue()) / std::sqrt(dt(normal, normal).doubleValue());
    out.margin = std::min(out.margin, (CORE::sign(at_origin) == CORE::sign(at_vertex) ? distance : -distance) - sin_theta);
  }
  return out;
}

// ---- the physical check

struct WrenchFrame {
  Vec3q centre;
  Rational length;  // torques are divided by it, so forces and torques have one unit
};

WrenchFrame wrench_frame(const Polyhedron& poly) {
  Vec3q lo = poly.vertices.front(), hi = lo;
  for (const Vec3q& v : poly.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  const Vec3q e = hi - lo;
  return {Rational(1, 2) * (lo + hi), std::max({e.x, e.y, e.z})};
}

// Ferrari-Canny epsilon: the largest origin-centred ball in conv(W), min over unit u of max_j u·w_j, with unit
// force directions. Estimated by the minimum over 4000 fixed pseudo-random directions refined by local search:
// an upper bound on the true value (exact only in the limit), reported, never decided on.
double ferrari_canny(const std::vector<std::array<double, 6>>& w) {
  auto support = [&](const std::array<double, 6>& u) {
    double best = -1e300;
    for (const auto& x : w) {
      double s = 0;
      for (int r = 0; r < 6; ++r) s += u[r] * x[r];
      best = std::max(best, s);
    }
    return best;
  };
  auto normalise = [](std::array<double, 6>& u) {
    double n = 0;
    for (double c : u) n += c * c;
    n = std::sqrt(n);
    for (double& c : u) c /= n;
  };
  std::mt19937 rng(12345);
  std::normal_distribution<double> gauss;
  std::array<double, 6> best_u{};
  double best = 1e300;
  for (int k = 0; k < 4000; ++k) {
    std::array<double, 6> u;
    for (double& c : u) c = gauss(rng);
    normalise(u);
    const double s = support(u);
    if (s < best) best = s, best_u = u;
  }
  for (double step = 0.2; step > 1e-4; step *= 0.7)
    for (int k = 0; k < 60; ++k) {
      std::array<double, 6> u = best_u;
      for (double& c : u) c += step * gauss(rng);
      normalise(u);
      const double s = support(u);
      if (s < best) best = s, best_u = u;
    }
  return best;
}

class Verifier {
 public:
  Verifier(const Polyhedron& poly, const Plan& plan, const VerifyOptions& options)
      : poly_(poly), plan_(plan), options_(options), frame_(wrench_frame(poly)) {}

  PlanVerdict run() {
    if (plan_.object.faces != poly_.faces.size() || plan_.object.hash != geometry_hash(poly_)) {
      error("object", "the plan is for another object (faces " + std::to_string(plan_.object.faces) + ", hash " +
                          plan_.object.hash + ")");
      return verdict_;
    }
    for (std::size_t k = 0; k < plan_.states.size(); ++k) verdict_.states.push_back(state(k));
    for (std::size_t k = 0; k < plan_.moves.size(); ++k) move(k);
    return verdict_;
  }

 private:
  void error(const std::string& where, const std::string& why) { verdict_.errors.push_back(where + ": " + why); }

  const Spanning& spanning(const HandState& s) {
    const Combo faces = grasp_faces(s);
    auto it = spanning_.find(faces);
    if (it == spanning_.end()) {
      std::array<Vec3q, 4> normals;
      for (std::size_t i = 0; i < 4; ++i) normals[i] = poly_.faces[faces[i]].normal;
      it = spanning_.emplace(faces, theta_spanning(normals, plan_.mu)).first;
    }
    return it->second;
  }

  // Proposition 1 for the grasp `in_use` of `s` at x0; errors go under `where`.
  bool proposition1(const HandState& s, const Vec3q& x0, const std::string& where, double* region_margin) {
    bool ok = true;
    std::set<std::size_t> fingers, faces;
    for (std::size_t f : s.in_use) {
      if (!fingers.insert(f).second) return error(where, finger_name(f) + " is listed twice in the grasp"), false;
      if (!s.fingers[f]) return error(where, finger_name(f) + " is in the grasp but free"), false;
      if (!faces.insert(s.fingers[f]->face).second)
        return error(where, "two fingers of the grasp on " + face_name(*s.fingers[f])), false;
    }
    double margin = 1e300;
    for (std::size_t f : s.in_use) {
      const FingerContact& c = *s.fingers[f];
      if (!on_face(poly_, c)) ok = false, error(where, finger_name(f) + " on " + face_name(c) + ": contact not on its face");
      else if (!in_region(poly_, plan_.mu, c, x0))
        ok = false, error(where, finger_name(f) + " on " + face_name(c) + ": contact outside its independent contact region R(x0)");
      margin = std::min(margin, region_angle_margin(poly_, plan_.mu, c, x0));
    }
    if (!spanning(s).spans) ok = false, error(where, "the grasp's normals do not theta-positively span R^3");
    if (region_margin) *region_margin = margin;
    return ok;
  }

  StateVerdict state(std::size_t k) {
    const HandState& s = plan_.states[k];
    StateVerdict v;
    const std::string where = "state " + std::to_string(k);
    v.proposition1 = proposition1(s, s.x0, where, &v.region_margin);
    for (std::size_t f = 0; f < kHandFingers; ++f)
      if (s.fingers[f] && !on_face(poly_, *s.fingers[f]))
        v.proposition1 = false, error(where, finger_name(f) + " on " + face_name(*s.fingers[f]) + ": contact not on its face");
    if (!v.proposition1) return v;
    v.spanning_margin = spanning(s).margin;
    if (options_.physical) physical(s, v);
    return v;
  }

  void physical(const HandState& s, StateVerdict& v) {
    std::vector<Wrench> wrenches;
    std::vector<std::array<double, 6>> unit_wrenches;
    for (std::size_t f : s.in_use) {
      const FingerContact& c = *s.fingers[f];
      const Vec3q arm = c.point - frame_.centre;
      for (const Vec3q& g : pyramid(c.face).generators) {
        const Vec3q torque = (1 / frame_.length) * cross(arm, g);
        wrenches.push_back({g.x, g.y, g.z, torque.x, torque.y, torque.z});
        const double n = std::sqrt(squared_length(g).get_d());
        unit_wrenches.push_back({g.x.get_d() / n, g.y.get_d() / n, g.z.get_d() / n, torque.x.get_d() / n,
                                 torque.y.get_d() / n, torque.z.get_d() / n});
      }
    }
    const WrenchClosure closure = wrench_closure(wrenches);
    v.pyramid_closure = closure.closure;
    v.pyramid_t = closure.positive_combination ? closure.t.get_d() : -1;
    v.quality = ferrari_canny(unit_wrenches);
  }

  const FacetedPyramid& pyramid(std::size_t face) {
    auto it = pyramids_.find(face);
    if (it == pyramids_.end())
      it = pyramids_.emplace(face, faceted_pyramid(poly_.faces[face].normal, plan_.mu, options_.pyramid_facets,
                                                   PyramidKind::inner)).first;
    return it->second;
  }

  void move(std::size_t k) {
    const HandState& a = plan_.states[k];
    const HandState& b = plan_.states[k + 1];
    const Move& m = plan_.moves[k];
    const std::string where = "move " + std::to_string(k) + " (" + to_string(m.kind) + " " + finger_name(m.finger) + ")";
    std::vector<std::size_t> changed;
    for (std::size_t f = 0; f < kHandFingers; ++f)
      if (!(a.fingers[f] == b.fingers[f])) changed.push_back(f);
    if (changed.size() != 1) {
      std::string list;
      for (std::size_t f : changed) list += (list.empty() ? "" : " and ") + std::to_string(f + 1);
      error(where, changed.empty() ? "changes no finger" : "changes fingers " + list + " (one finger per move)");
      return;
    }
    if (changed[0] != m.finger) return error(where, "changes " + finger_name(changed[0]) + ", not the move's finger");
    const auto& before = a.fingers[m.finger];
    const auto& after = b.fingers[m.finger];
    switch (m.kind) {
      case MoveKind::place:
        if (before || !after || after->face != m.face || !m.to || !(after->point == *m.to))
          error(where, "a place puts a free finger on the move's face at its point");
        return;
      case MoveKind::lift:
        if (!before || after || before->face != m.face)
          error(where, "a lift frees a finger that was on the move's face");
        return;
      case MoveKind::slide:
        break;
    }
    if (!before || !after || before->face != m.face || after->face != m.face || !m.x0 || !m.from || !m.to ||
        !(before->point == *m.from) || !(after->point == *m.to))
      return error(where, "a slide moves a finger on the move's face from its point to the next, x0 given");
    if (a.in_use != b.in_use) return error(where, "the grasp changes during a slide");
    // R(x0) = F ∩ (inverted cone at x0) is convex, so the segment lies in it iff both ends do: checking
    // Proposition 1 at x0 with the finger at each end covers every point of the slide.
    proposition1(a, *m.x0, where + " at its start", nullptr);
    proposition1(b, *m.x0, where + " at its end", nullptr);
  }

  const Polyhedron& poly_;
  const Plan& plan_;
  VerifyOptions options_;
  WrenchFrame frame_;
  PlanVerdict verdict_;
  std::map<Combo, Spanning> spanning_;
  std::map<std::size_t, FacetedPyramid> pyramids_;
};

}  // namespace

PlanVerdict verify_plan(const Polyhedron& polyhedron, const Plan& plan, const VerifyOptions& options) {
  return Verifier(polyhedron, plan, options).run();
}

bool verifier_theta_positively_spans(const std::array<Vec3q, 4>& normals, const Rational& mu) {
  return theta_spanning(normals, mu).spans;
}

}  // namespace regrasp
