#include "graph/plan/plan_search.h"

#include "core/contact_region.h"
#include "core/face_regions.h"
#include "core/theta_spanning.h"

#include <boost/graph/connected_components.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <limits>
#include <sstream>

namespace regrasp {
namespace {

constexpr std::uint64_t kInfinite = std::numeric_limits<std::uint64_t>::max();
// --fewest-switchings: one switching outweighs any number of slides a plan can have.
constexpr std::uint64_t kSwitchingWeight = std::uint64_t{1} << 40;

std::string combo_text(const Combo& c) {
  return "{" + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) + "," +
         std::to_string(c[3]) + "}";
}

// The one face of `a` that is not in `b` (precondition: they share three faces).
std::size_t face_not_in(const Combo& a, const Combo& b) {
  for (std::size_t f : a)
    if (std::find(b.begin(), b.end(), f) == b.end()) return f;
  return a[0];
}

struct Found {
  std::size_t node;
};

}  // namespace

PlanRoadmap::PlanRoadmap(const Polyhedron& polyhedron, const SwitchingGraph& graph)
    : polyhedron_(polyhedron), mu_(graph.mu), method_(graph.method.name), object_(graph.object) {
  for (std::size_t f = 0; f < polyhedron.faces.size(); ++f) union_volumes_.emplace_back(polyhedron, f, mu_);
  const AdjacencyGraph cell_graph = adjacency_graph(graph);
  components_.assign(boost::num_vertices(cell_graph), 0);
  if (!components_.empty()) boost::connected_components(cell_graph, components_.data());
  for (std::size_t v = 0; v < boost::num_vertices(cell_graph); ++v) {
    cells_.push_back(cell_graph[v].combo);
    cell_index_.emplace(cell_graph[v].combo, v);
    witnesses_.push_back(find_cell(graph, cell_graph[v].combo)->witness);
  }
  cell_nodes_.resize(cells_.size());
  // Witness nodes first, so a cell's witness is the hub of its piece and the first of its nodes.
  for (std::size_t c = 0; c < cells_.size(); ++c)
    if (witnesses_[c]) connect_on_plane(add_node({c, *witnesses_[c], std::nullopt, piece_pattern(c, *witnesses_[c])}));
  for (auto [e, end] = boost::edges(cell_graph); e != end; ++e) {
    const LinkKey& key = cell_graph[*e].link;
    const Link* link = find_link(graph, key.first, key.second);
    if (!link->witness) continue;
    const std::size_t a = cell_index_.at(key.first), b = cell_index_.at(key.second);
    const std::size_t na = add_node({a, *link->witness, key.second, piece_pattern(a, *link->witness)});
    const std::size_t nb = add_node({b, *link->witness, key.first, piece_pattern(b, *link->witness)});
    add_arc(na, nb, true);
    add_arc(nb, na, true);
    connect_on_plane(na);
    connect_on_plane(nb);
  }
  PortalFinder finder(polyhedron, mu_);
  for (std::size_t c = 0; c < cells_.size(); ++c) add_portals(c, finder);
}

void PlanRoadmap::connect_on_plane(std::size_t id) {
  const Node node = nodes_[id];
  if (node.pattern != kAlone) return;
  const GraspVolumes v = volumes(node.cell);
  std::optional<std::size_t> slot;
  for (std::size_t i = 0; i < 4; ++i) {
    if (sgn(scaled_height(v[i]->polygon(), node.point)) != 0) continue;
    if (slot) return;  // on two planes: left alone
    slot = i;
  }
  if (!slot) return;
  const std::optional<Portal> portal = portal_at(v, *slot, node.point);
  if (!portal) return;
  const std::uint32_t bit = std::uint32_t{1} << *slot;
  for (auto [point, pattern] : {std::pair{portal->above, portal->above_pattern}, std::pair{portal->below, portal->above_pattern | bit}}) {
    const std::size_t nudge = add_node({node.cell, point, std::nullopt, pattern});
    add_arc(id, nudge, false);
    add_arc(nudge, id, false);
  }
}

void PlanRoadmap::add_portals(std::size_t cell, PortalFinder& finder) {
  const std::uint32_t one = 1;
  for (const Portal& portal : finder.portals(volumes(cell))) {
    const std::size_t above = add_node({cell, portal.above, std::nullopt, portal.above_pattern});
    const std::size_t below = add_node({cell, portal.below, std::nullopt, portal.above_pattern | (one << portal.slot)});
    add_arc(above, below, false);
    add_arc(below, above, false);
    ++portal_count_;
  }
}

GraspVolumes PlanRoadmap::volumes(std::size_t cell) const {
  const Combo& c = cells_[cell];
  return {&union_volumes_[c[0]], &union_volumes_[c[1]], &union_volumes_[c[2]], &union_volumes_[c[3]]};
}

std::uint32_t PlanRoadmap::piece_pattern(std::size_t cell, const Vec3q& x) const {
  return strict_piece_pattern(volumes(cell), x).value_or(kAlone);
}

std::size_t PlanRoadmap::add_node(Node node) {
  const std::size_t id = boost::add_vertex(roadmap_);
  nodes_.push_back(node);
  node_contacts_.emplace_back();
  cell_nodes_[node.cell].push_back(id);
  if (node.pattern != kAlone) {
    auto [hub, fresh] = hubs_.emplace(std::pair{node.cell, node.pattern}, id);
    if (!fresh) {
      add_arc(id, hub->second, false);
      add_arc(hub->second, id, false);
    }
  }
  return id;
}

void PlanRoadmap::add_arc(std::size_t from, std::size_t to, bool switching) {
  boost::add_edge(from, to, Arc{switching, arc_ends_.size()}, roadmap_);
  arc_ends_.emplace_back(from, to);
  alignment_cost_.emplace_back();
  alignment_bound_.push_back(kUnknownBound);
}

std::uint64_t PlanRoadmap::alignment_cost(std::size_t arc_id) {
  std::optional<std::uint64_t>& cost = alignment_cost_[arc_id];
  if (!cost) {
    const Node& from = nodes_[arc_ends_[arc_id].first];
    const Node& to = nodes_[arc_ends_[arc_id].second];
    const GraspVolumes v = volumes(from.cell);
    auto slides = alignment_slides(v, node_contacts(arc_ends_[arc_id].first), from.point, to.point);
    cost = slides ? slides->size() : kInfinite;
  }
  return *cost;
}

const std::array<Vec3q, 4>& PlanRoadmap::node_contacts(std::size_t node) {
  std::optional<std::array<Vec3q, 4>>& c = node_contacts_[node];
  if (!c) c = nearest_contacts(volumes(nodes_[node].cell), nodes_[node].point);
  return *c;
}

std::uint64_t PlanRoadmap::alignment_bound(std::size_t arc_id) {
  std::uint8_t& bound = alignment_bound_[arc_id];
  if (bound != kUnknownBound) return bound;
  const auto [from, to] = arc_ends_[arc_id];
  const std::array<Vec3q, 4>& a = node_contacts(from);
  const std::array<Vec3q, 4>& b = node_contacts(to);
  std::uint64_t moving = 0;
  for (std::size_t i = 0; i < 4; ++i) moving += !(a[i] == b[i]);
  bound = static_cast<std::uint8_t>(moving);
  return moving;
}

std::optional<std::size_t> PlanRoadmap::component(const Combo& combo) const {
  auto it = cell_index_.find(combo);
  if (it == cell_index_.end()) return std::nullopt;
  return components_[it->second];
}

GraspValidity PlanRoadmap::check(const std::array<FingerContact, 4>& contacts) const {
  Combo faces{contacts[0].face, contacts[1].face, contacts[2].face, contacts[3].face};
  std::sort(faces.begin(), faces.end());
  // The cell's nodes as candidates (the witness first): an x0 at a node starts or ends the search there.
  std::vector<Vec3q> candidates;
  if (auto it = cell_index_.find(faces); it != cell_index_.end())
    for (std::size_t id : cell_nodes_[it->second]) candidates.push_back(nodes_[id].point);
  return check_grasp(polyhedron_, mu_, contacts, candidates);
}

std::array<FingerContact, 4> PlanRoadmap::placement(const Combo& combo) const {
  const std::size_t cell = cell_index_.at(combo);
  const std::array<Vec3q, 4> c = nearest_contacts(volumes(cell), *witnesses_[cell]);
  return {FingerContact{combo[0], c[0]}, FingerContact{combo[1], c[1]}, FingerContact{combo[2], c[2]},
          FingerContact{combo[3], c[3]}};
}

PlanRoadmap::Endpoint PlanRoadmap::resolve(const GraspSpec& spec, bool is_start) const {
  using Kind = PlanFailure::Kind;
  const Kind invalid = is_start ? Kind::invalid_start : Kind::invalid_goal;
  const std::string what = is_start ? "start" : "goal";
  Endpoint end;
  if (spec.combo) {
    const Combo& c = *spec.combo;
    for (std::size_t f : c)
      if (f >= polyhedron_.faces.size())
        throw PlanFailure(invalid, what + ": face " + std::to_string(f) + " does not exist (the object has " +
                                       std::to_string(polyhedron_.faces.size()) + " faces)");
    if (std::adjacent_find(c.begin(), c.end()) != c.end())
      throw PlanFailure(invalid, what + ": combo " + combo_text(c) + " repeats a face");
    std::array<Vec3q, 4> normals{polyhedron_.faces[c[0]].normal, polyhedron_.faces[c[1]].normal,
                                 polyhedron_.faces[c[2]].normal, polyhedron_.faces[c[3]].normal};
    if (!theta_positively_spans(normals, mu_)) {
      PlanFailure failure(invalid, what + ": not theta-spanning: " + combo_text(c) + " is not a combo at mu = " + to_string(mu_));
      failure.defect = GraspDefect::not_theta_spanning;
      throw failure;
    }
    auto it = cell_index_.find(c);
    if (it == cell_index_.end() || !witnesses_[it->second])
      throw PlanFailure(Kind::unreachable, what + ": combo " + combo_text(c) + " is not an interior cell of this graph (" +
                                               method_ + ")");
    end.cell = it->second;
    end.x0 = *witnesses_[end.cell];
    end.contacts = placement(c);
  } else {
    const GraspValidity check_result = check(*spec.contacts);
    if (check_result.defect != GraspDefect::none) {
      PlanFailure failure(invalid, what + ": " + to_string(check_result.defect) + ": " + check_result.message);
      failure.defect = check_result.defect;
      throw failure;
    }
    end.contacts = *spec.contacts;
    end.x0 = *check_result.x0;
    Combo faces{end.contacts[0].face, end.contacts[1].face, end.contacts[2].face, end.contacts[3].face};
    std::sort(faces.begin(), faces.end());
    auto it = cell_index_.find(faces);
    if (it == cell_index_.end())
      throw PlanFailure(Kind::unreachable, what + ": the grasp is valid but its cell " + combo_text(faces) +
                                               " is not an interior cell of this graph (" + method_ + ")");
    end.cell = it->second;
  }
  // A node at x0 (the witness of a combo, a node chosen as x0 of contacts), else the hub of x0's piece.
  for (std::size_t id : cell_nodes_[end.cell])
    if (nodes_[id].point == end.x0) {
      end.hub = id;
      return end;
    }
  const std::uint32_t pattern = piece_pattern(end.cell, end.x0);
  if (auto hub = hubs_.find({end.cell, pattern}); pattern != kAlone && hub != hubs_.end()) end.hub = hub->second;
  return end;
}

void PlanRoadmap::append_alignment(HandRecorder& recorder, std::size_t cell, const Vec3q& p, const Vec3q& q) const {
  if (p == q) return;
  const GraspVolumes v = volumes(cell);
  std::array<Vec3q, 4> positions;
  for (std::size_t i = 0; i < 4; ++i) positions[i] = recorder.current().fingers[recorder.finger_on(cells_[cell][i])]->point;
  auto slides = alignment_slides(v, positions, p, q);
  if (!slides) throw std::logic_error("plan: an alignment the search accepted failed");
  for (const Slide& s : *slides) recorder.reposition(recorder.finger_on(cells_[cell][s.slot]), s.to, s.x0);
}

std::optional<std::vector<std::size_t>> PlanRoadmap::lazy_shortest_path(std::size_t from,
                                                                       const std::function<bool(std::size_t)>& is_target,
                                                                       const PlanOptions& options) {
  // Lazy shortest path (as in Bohlin and Kavraki's Lazy PRM): an alignment whose cost is not known yet weighs
  // a lower bound of it (alignment_bound); the shortest path under these weights has its unknown alignments
  // computed, and the search repeats until its path uses known costs only. Every weight is at most the true
  // cost, so that path is shortest for the true costs too (papers/plans.md §4).
  const std::size_t n = boost::num_vertices(roadmap_);
  std::vector<std::size_t> predecessor(n);
  std::vector<Roadmap::edge_descriptor> arc_into(n);
  std::vector<std::uint64_t> distance(n);
  const std::uint64_t per_reposition = moves_per_reposition(options.align_by);
  auto weight = boost::make_function_property_map<Roadmap::edge_descriptor, std::uint64_t>(
      [this, &options, per_reposition](const Roadmap::edge_descriptor& e) -> std::uint64_t {
        const Arc& arc = roadmap_[e];
        if (arc.switching) return 2 + (options.fewest_switchings ? kSwitchingWeight : 0);
        const std::optional<std::uint64_t>& known = alignment_cost_[arc.id];
        const std::uint64_t repositionings = known ? *known : alignment_bound(arc.id);
        return repositionings == kInfinite ? kInfinite : repositionings * per_reposition;
      });
  struct Visitor : boost::default_dijkstra_visitor {
    std::function<bool(std::size_t)> target;
    std::vector<Roadmap::edge_descriptor>* arc_into = nullptr;
    void examine_vertex(std::size_t v, const Roadmap&) const {
      if (target(v)) throw Found{v};
    }
    void edge_relaxed(const Roadmap::edge_descriptor& e, const Roadmap& g) const { (*arc_into)[boost::target(e, g)] = e; }
  } visitor;
  visitor.target = is_target;
  visitor.arc_into = &arc_into;
  std::optional<std::size_t> reached;
  for (bool settled = false; !settled;) {
    reached.reset();
    std::fill(distance.begin(), distance.end(), kInfinite);
    try {
      boost::dijkstra_shortest_paths(
          roadmap_, from,
          boost::predecessor_map(predecessor.data())
              .distance_map(distance.data())
              .weight_map(weight)
              .distance_inf(kInfinite)
              .distance_zero(std::uint64_t{0})
              .visitor(visitor));
    } catch (const Found& found) {
      reached = found.node;
    }
    if (!reached || distance[*reached] == kInfinite) break;
    settled = true;
    for (std::size_t v = *reached; v != from; v = predecessor[v]) {
      const Arc& arc = roadmap_[arc_into[v]];
      if (!arc.switching && !alignment_cost_[arc.id]) {
        alignment_cost(arc.id);
        settled = false;
      }
    }
  }
  if (!reached || distance[*reached] == kInfinite) return std::nullopt;
  std::vector<std::size_t> path{*reached};
  while (path.back() != from) path.push_back(predecessor[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

void PlanRoadmap::materialise(HandRecorder& recorder, Plan& plan, const Endpoint& start, const Endpoint& goal,
                              const GraspSpec& goal_spec, const std::vector<std::size_t>& path) const {
  append_alignment(recorder, start.cell, start.x0, nodes_[path.front()].point);
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Node& u = nodes_[path[k]];
    const Node& v = nodes_[path[k + 1]];
    if (u.cell == v.cell) {
      append_alignment(recorder, u.cell, u.point, v.point);
      continue;
    }
    const std::size_t leave = face_not_in(cells_[u.cell], cells_[v.cell]);
    const std::size_t enter = face_not_in(cells_[v.cell], cells_[u.cell]);
    recorder.switch_faces(leave, enter, nearest_contact_point(union_volumes_[enter], v.point), v.point);
    plan.cells.push_back(cells_[v.cell]);
  }
  if (goal_spec.contacts) {
    append_alignment(recorder, goal.cell, nodes_[path.back()].point, goal.x0);
    for (const FingerContact& c : goal.contacts) {
      const std::size_t finger = recorder.finger_on(c.face);
      if (!(recorder.current().fingers[finger]->point == c.point)) recorder.reposition(finger, c.point, goal.x0);
    }
  }
}

Plan PlanRoadmap::plan(const GraspSpec& start_spec, const GraspSpec& goal_spec, const PlanOptions& options) {
  using Kind = PlanFailure::Kind;
  const Endpoint start = resolve(start_spec, true);
  const Endpoint goal = resolve(goal_spec, false);

  Plan plan;
  plan.object = object_;
  plan.mu = mu_;
  plan.graph_method = method_;
  HandRecorder recorder(plan, options.align_by);
  recorder.start(start.contacts, start.x0);
  plan.cells.push_back(cells_[start.cell]);
  // Fingers to their nearest contact points of x0 (the roadmap's convention at every node).
  const std::array<Vec3q, 4> c0 = nearest_contacts(volumes(start.cell), start.x0);
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t finger = recorder.finger_on(cells_[start.cell][i]);
    if (!(recorder.current().fingers[finger]->point == c0[i])) recorder.reposition(finger, c0[i], start.x0);
  }
  if (goal_spec.combo && goal.cell == start.cell) return plan;

  auto unreachable = [&](const std::string& why) {
    std::ostringstream message;
    message << "goal unreachable: " << why << "; start cell " << combo_text(cells_[start.cell]) << " is in component "
            << components_[start.cell] << ", goal cell " << combo_text(cells_[goal.cell]) << " in component "
            << components_[goal.cell] << " of the switching graph";
    PlanFailure failure(Kind::unreachable, message.str());
    failure.start_component = components_[start.cell];
    failure.goal_component = components_[goal.cell];
    return failure;
  };
  if (!start.hub || !goal.hub)
    throw unreachable(std::string("the ") + (start.hub ? "goal" : "start") +
                      " concurrency point lies in a convex piece of its cell with no roadmap node (no witness, link "
                      "witness or portal found there)");

  const std::optional<std::vector<std::size_t>> path = lazy_shortest_path(
      *start.hub, [&](std::size_t v) { return goal_spec.combo ? nodes_[v].cell == goal.cell : v == *goal.hub; },
      options);
  if (!path) {
    const bool same = components_[start.cell] == components_[goal.cell];
    throw unreachable(same ? "no path of alignments (inside pieces and through the portals found between "
                             "them) and switchings joins them; the roadmap is sound, not complete (papers/plans.md §4)"
                           : "start and goal lie in different components");
  }
  materialise(recorder, plan, start, goal, goal_spec, *path);
  return plan;
}

}  // namespace regrasp
