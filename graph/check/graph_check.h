// `regrasp check`: an independent verifier of a switching graph against its object, in plain rational
// (and rational-polynomial) arithmetic written from SPEC §2–§4, sharing nothing with the builders.
#pragma once
//
// Inputs: the parsed object, a parsed graph. Output: counts of what was checked, or the FIRST failure as
// one line naming it ("cells[12] [0,3,5,9]: piece +-+-: dual certificate: sum of w is not 0").
// What is demanded per method and the mathematics of every test: papers/graph-check.md.

#include "core/polyhedron.h"
#include "graph/switching_graph.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace regrasp {

struct GraphCheckOptions {
  // Every empty or touching cell and link must carry its certificates (a graph written with --certificates).
  bool require_certificates = false;
};

struct GraphCheckResult {
  std::size_t cells = 0, links = 0, certificates = 0;  // checked so far
  std::optional<std::string> failure;                  // the first failure, or none
};

GraphCheckResult check_switching_graph(const Polyhedron& polyhedron, const SwitchingGraph& graph,
                                       const GraphCheckOptions& options = {});

// The checks of one object at one mu, for single pieces and points (the graph check is made of these).
class GraphChecker {
 public:
  // One factor P_face^side of a piece; side '+' (P+, h >= 0) or '-'. A face may appear twice.
  struct Factor {
    std::size_t face;
    char side;
  };

  GraphChecker(const Polyhedron& polyhedron, const Rational& mu);
  ~GraphChecker();

  // Why the certificate does not prove its status for the piece of `factors` (whose signs must equal
  // certificate.sides), or nullopt when it does.
  std::optional<std::string> piece_failure(const std::vector<Factor>& factors,
                                           const PieceCertificate& certificate) const;
  // x strictly inside the union volume of `face` (its topological interior), or in the closed volume.
  bool strictly_inside_union(std::size_t face, const Vec3q& x) const;
  bool inside_closed_union(std::size_t face, const Vec3q& x) const;
  // Whether the four internal normals theta-positively span R^3 at mu (SPEC §2).
  bool theta_positively_spans(const Combo& combo) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace regrasp
