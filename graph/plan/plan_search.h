// Regrasp plan search (SPEC §6): a roadmap on a switching graph, searched with Boost.Graph's Dijkstra for
// the plan with the fewest finger moves (or the fewest switchings, then moves), turned into hand states.
//
// Roadmap nodes are concurrency points in a cell: its witness, the witness of each of its links, and the two
// nudges of each portal between two of its convex pieces (graph/plan/cell_portals.h). Two nodes of one cell are
// joined (by a finger alignment) when they lie strictly inside the same convex piece (same height signs, all
// non-zero), and a portal's nudges are joined through the face polygon between their pieces: pieces are
// joined only where they meet with room, so never across two components of a cell. A link joins its point
// in both cells (a switching: place, lift). Alignment costs are computed lazily, along candidate shortest paths
// (Lazy PRM: R. Bohlin and L. E. Kavraki, "Path planning using lazy PRM", ICRA 2000).
// Sound, not complete: papers/plans.md §4 gives the cost model and what the roadmap can miss.
#pragma once

#include "core/polyhedron.h"
#include "core/union_volume.h"
#include "graph/plan/cell_graph.h"
#include "graph/plan/cell_portals.h"
#include "graph/plan/grasp_validity.h"
#include "graph/plan/plan.h"
#include "graph/plan/plan_failure.h"
#include "graph/plan/plan_moves.h"
#include "graph/switching_graph.h"

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace regrasp {

struct PlanOptions {
  bool fewest_switchings = false;
  AlignBy align_by = AlignBy::slide;  // how aligning fingers move; the search counts its moves (plans.md §3a)
};

class PlanRoadmap {
 public:
  // Inputs: the object and a switching graph of it (any method); touching cells and links are left out.
  PlanRoadmap(const Polyhedron& polyhedron, const SwitchingGraph& graph);

  // The plan from start to goal; PlanFailure when there is none. Not thread-safe (caches alignment costs).
  Plan plan(const GraspSpec& start, const GraspSpec& goal, const PlanOptions& options = {});

  // Validates a grasp (contacts), trying the witness of its cell first; x0 on success.
  GraspValidity check(const std::array<FingerContact, 4>& contacts) const;
  // The automatic placement of a combo: x0 = the cell witness, contacts at its nearest contact points.
  std::array<FingerContact, 4> placement(const Combo& combo) const;

  // The cells of the search graph and their connected components (ids 0..).
  const std::vector<Combo>& cells() const { return cells_; }
  std::optional<std::size_t> component(const Combo& combo) const;
  std::size_t node_count() const { return boost::num_vertices(roadmap_); }
  // Portals found between pieces of the cells (two nodes each).
  std::size_t portal_count() const { return portal_count_; }

 private:
  struct Node {
    std::size_t cell = 0;         // index into cells_
    Vec3q point;
    std::optional<Combo> enter;   // link nodes: the other cell's combo
    std::uint32_t pattern = 0;    // height signs (bit i: below face i); kAlone when not alignable
  };
  struct Arc {
    bool switching = false;
    std::size_t id = 0;           // into arc_ends_ and alignment_cost_
  };
  using Roadmap = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property, Arc>;
  static constexpr std::uint32_t kAlone = 0xffffffffu;

  GraspVolumes volumes(std::size_t cell) const;
  std::uint32_t piece_pattern(std::size_t cell, const Vec3q& x) const;
  std::size_t add_node(Node node);
  // Joins a node on exactly one face plane (in the open polygon) to its nudges into the two pieces there.
  void connect_on_plane(std::size_t id);
  void add_portals(std::size_t cell, PortalFinder& finder);
  void add_arc(std::size_t from, std::size_t to, bool switching);
  std::uint64_t alignment_cost(std::size_t arc_id);
  // A lower bound of alignment_cost: each finger whose nearest contact point differs at the ends moves.
  std::uint64_t alignment_bound(std::size_t arc_id);
  // c_i(x) at a node, computed once.
  const std::array<Vec3q, 4>& node_contacts(std::size_t node);
  struct Endpoint {
    std::array<FingerContact, 4> contacts;
    Vec3q x0;
    std::size_t cell = 0;
    std::optional<std::size_t> hub;  // the node of x0's piece in its cell, when there is one
  };
  // The three steps of plan(): the endpoints, the lazy search over the roadmap, the hand states along it.
  Endpoint resolve(const GraspSpec& spec, bool is_start) const;
  // The nodes of a shortest path from `from` to the first node passing is_target, or nullopt.
  std::optional<std::vector<std::size_t>> lazy_shortest_path(std::size_t from,
                                                             const std::function<bool(std::size_t)>& is_target,
                                                             const PlanOptions& options);
  void materialise(HandRecorder& recorder, Plan& plan, const Endpoint& start, const Endpoint& goal,
                   const GraspSpec& goal_spec, const std::vector<std::size_t>& path) const;
  void append_alignment(HandRecorder& recorder, std::size_t cell, const Vec3q& p, const Vec3q& q) const;

  const Polyhedron& polyhedron_;
  Rational mu_;
  std::string method_;
  ObjectInfo object_;
  std::vector<UnionVolume> union_volumes_;
  std::vector<Combo> cells_;
  std::map<Combo, std::size_t> cell_index_;
  std::vector<std::optional<Vec3q>> witnesses_;
  std::vector<std::vector<std::size_t>> cell_nodes_;  // per cell, its nodes; the witness node first
  std::size_t portal_count_ = 0;
  std::vector<std::size_t> components_;
  std::vector<Node> nodes_;
  std::vector<std::optional<std::array<Vec3q, 4>>> node_contacts_;  // per node, when computed
  std::map<std::pair<std::size_t, std::uint32_t>, std::size_t> hubs_;  // (cell, pattern) -> node
  std::vector<std::pair<std::size_t, std::size_t>> arc_ends_;
  std::vector<std::optional<std::uint64_t>> alignment_cost_;
  static constexpr std::uint8_t kUnknownBound = 0xff;
  std::vector<std::uint8_t> alignment_bound_;  // alignment_bound per arc, kUnknownBound until computed
  Roadmap roadmap_;
};

}  // namespace regrasp
