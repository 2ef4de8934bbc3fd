#include "graph/report/mode_agreement.h"

#include "core/union_volume.h"

#include <algorithm>
#include <optional>
#include <sstream>

namespace regrasp {
namespace {

std::string faces_text(const std::vector<std::size_t>& faces) {
  std::ostringstream s;
  s << '{';
  for (std::size_t i = 0; i < faces.size(); ++i) s << (i ? "," : "") << faces[i];
  s << '}';
  return s.str();
}

// What is wrong with the witness of an element on `faces` with `status`, in the graph named `mode`; empty
// when nothing (an interior element needs one strictly inside every union volume, a touching one's, when
// given, must lie in every union volume).
std::string witness_problem(const std::vector<UnionVolume>& volumes, const std::vector<std::size_t>& faces,
                            CellStatus status, const std::optional<Vec3q>& witness, const char* mode) {
  if (status == CellStatus::empty) return {};
  if (!witness) return status == CellStatus::interior ? std::string(mode) + " has no witness" : std::string();
  for (std::size_t f : faces) {
    const Location l = volumes[f].locate(*witness);
    if (l == Location::outside || (status == CellStatus::interior && l != Location::inside))
      return std::string(mode) + "'s witness is not " + (status == CellStatus::interior ? "strictly " : "") +
             "inside the union volume of face " + std::to_string(f);
  }
  return {};
}

}  // namespace

std::vector<std::string> mode_disagreements(const Polyhedron& polyhedron, const Rational& mu,
                                            const SwitchingGraph& fast, const SwitchingGraph& exact_only) {
  std::vector<std::string> out;
  if (fast.combos != exact_only.combos) return {"the combos differ"};
  std::vector<UnionVolume> volumes;
  for (std::size_t f = 0; f < polyhedron.faces.size(); ++f) volumes.emplace_back(polyhedron, f, mu);
  auto check_witnesses = [&](const std::string& what, const std::vector<std::size_t>& faces, CellStatus status,
                             const std::optional<Vec3q>& a, const std::optional<Vec3q>& b) {
    for (const auto& [w, mode] : {std::pair{&a, "fast"}, std::pair{&b, "exact-only"}})
      if (const std::string p = witness_problem(volumes, faces, status, *w, mode); !p.empty())
        out.push_back(what + ": " + p);
  };
  for (const auto& [combo, cell] : fast.cells) {
    const std::vector<std::size_t> faces(combo.begin(), combo.end());
    const std::string what = "cell " + faces_text(faces);
    const auto it = exact_only.cells.find(combo);
    if (it == exact_only.cells.end()) {
      out.push_back(what + ": missing in exact-only");
      continue;
    }
    const Cell& other = it->second;
    if (cell.status != other.status) {
      out.push_back(what + ": status " + to_string(cell.status) + " (fast) vs " + to_string(other.status));
      continue;
    }
    if (cell.components != other.components)
      out.push_back(what + ": components " + std::to_string(cell.components.value_or(0)) + " (fast) vs " +
                    std::to_string(other.components.value_or(0)));
    check_witnesses(what, faces, cell.status, cell.witness, other.witness);
  }
  if (fast.links.size() != exact_only.links.size())
    out.push_back("links: " + std::to_string(fast.links.size()) + " candidates (fast) vs " +
                  std::to_string(exact_only.links.size()));
  for (const auto& [key, link] : fast.links) {
    const auto five = link_faces(key);
    const std::vector<std::size_t> faces(five.begin(), five.end());
    const std::string what = "link " + faces_text(std::vector<std::size_t>(key.first.begin(), key.first.end())) +
                             "-" + faces_text(std::vector<std::size_t>(key.second.begin(), key.second.end()));
    const Link* other = find_link(exact_only, key.first, key.second);
    if (!other) {
      out.push_back(what + ": missing in exact-only");
      continue;
    }
    if (link.status != other->status) {
      out.push_back(what + ": status " + std::string(to_string(link.status)) + " (fast) vs " + to_string(other->status));
      continue;
    }
    check_witnesses(what, faces, link.status, link.witness, other->witness);
  }
  return out;
}

}  // namespace regrasp
