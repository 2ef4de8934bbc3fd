// The switching graph of SPEC §4 as plain data: combos, the focus cells keyed by combo, the links
// between cells sharing three faces, and what the run did (method, parameters, counts, timing).
#pragma once

#include "core/algebraic_point_data.h"
#include "core/combos.h"
#include "core/piece.h"
#include "core/rational.h"
#include "core/vec3.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace regrasp {

// The exact classification of a focus cell or a link (SPEC §3): that of its strongest piece.
using CellStatus = PieceStatus;

// Which object the graph belongs to: the file as named, its face count and the geometry hash.
struct ObjectInfo {
  std::string path;
  std::size_t faces = 0;
  std::string hash;
  friend bool operator==(const ObjectInfo&, const ObjectInfo&) = default;
};

// A method parameter: a count or seed, a text (names, rationals), or a list of texts (a point).
using MethodParameter = std::variant<std::uint64_t, std::string, std::vector<std::string>>;

struct MethodInfo {
  std::string name;                                   // "sampling", "exact", "faceted", ...
  std::map<std::string, MethodParameter> parameters;  // everything needed to repeat the run
  friend bool operator==(const MethodInfo&, const MethodInfo&) = default;
};

// What proves the status of one convex piece of a cell or link (SPEC §3), written with --certificates.
// `sides` has one '+' (P+, above) or '-' (P-, below) per face of the cell or link, in face order.
// interior: `point` strictly inside every factor. empty: `dual` (one w per face) with sigma < 0.
// touching: a witness in every factor (`point`, or `algebraic_point` when irrational) and a proof of no
// interior: `dual` with sigma = 0, or `tangency` (two factor indices whose boundary surfaces touch at
// algebraic_point with opposite normals). `path`: what decided it (absent in older files).
struct PieceCertificate {
  std::string sides;
  CellStatus status = CellStatus::empty;
  std::optional<Vec3q> point;
  std::optional<AlgebraicPointData> algebraic_point;
  std::vector<Vec3q> dual;
  std::optional<std::array<std::size_t, 2>> tangency;
  std::optional<PiecePath> path;
  friend bool operator==(const PieceCertificate&, const PieceCertificate&) = default;
};

// Certificates, when listed: an interior cell or link needs only its witness; an empty one lists all
// its pieces (16 or 32), each empty; a touching one lists all its pieces, one of them non-empty.
struct Cell {
  CellStatus status = CellStatus::interior;
  std::optional<Vec3q> witness;             // interior: strictly inside all four union volumes
  std::optional<std::size_t> components;    // connected components; unknown for sampling
  std::vector<PieceCertificate> pieces;     // --certificates
  std::optional<CellGeometry> geometry;     // --geometry
  friend bool operator==(const Cell&, const Cell&) = default;
};

struct Link {
  CellStatus status = CellStatus::interior;
  std::optional<Vec3q> witness;             // interior: strictly inside all five union volumes
  std::vector<PieceCertificate> pieces;     // --certificates
  friend bool operator==(const Link&, const Link&) = default;
};

// The two combos of a link, first < second (lexicographic order of face ids).
using LinkKey = std::pair<Combo, Combo>;

struct SwitchingGraph {
  ObjectInfo object;
  Rational mu;
  MethodInfo method;
  std::vector<Combo> combos;                  // every combo, sorted
  std::map<Combo, Cell> cells;                // the cells the method classified (a subset of combos)
  std::map<LinkKey, Link> links;              // the links it classified (both ends are cells)
  std::map<std::string, std::uint64_t> stats; // counts: see papers/switching-graph-format.md
  std::map<std::string, double> timing;       // seconds per stage; the only part that varies between runs
  friend bool operator==(const SwitchingGraph&, const SwitchingGraph&) = default;
};

// True iff the two combos have exactly three faces in common.
bool shares_three_faces(const Combo& a, const Combo& b);
// Every pair (i, j), i < j, of combos[i], combos[j] sharing three faces, both with keep[i], keep[j]; sorted.
// Found through the shared triples: linear in the answer, not quadratic in the combos.
std::vector<std::pair<std::size_t, std::size_t>> three_face_pairs(const std::vector<Combo>& combos,
                                                                  const std::vector<bool>& keep);
// The key of the link between a and b (in either order). Precondition: shares_three_faces(a, b).
LinkKey make_link_key(const Combo& a, const Combo& b);
// The five faces of a link, sorted.
std::array<std::size_t, 5> link_faces(const LinkKey& link);

const Cell* find_cell(const SwitchingGraph& g, const Combo& combo);
const Link* find_link(const SwitchingGraph& g, const Combo& a, const Combo& b);

// Sets the counts derived from the data: combos, cells, cells_<status>, links, links_<status>.
// Method-specific counts (samples, tests, ...) are left as they are.
void update_counts(SwitchingGraph& g);


}  // namespace regrasp
