#include "graph/switching_graph.h"

#include "core/precondition.h"

#include <algorithm>
#include <iterator>

namespace regrasp {
namespace {

std::size_t common_faces(const Combo& a, const Combo& b) {
  std::array<std::size_t, 4> common{};
  return static_cast<std::size_t>(
      std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), common.begin()) - common.begin());
}

}  // namespace

bool shares_three_faces(const Combo& a, const Combo& b) { return common_faces(a, b) == 3; }

std::vector<std::pair<std::size_t, std::size_t>> three_face_pairs(const std::vector<Combo>& combos,
                                                                  const std::vector<bool>& keep) {
  std::map<std::array<std::size_t, 3>, std::vector<std::size_t>> by_triple;
  for (std::size_t i = 0; i < combos.size(); ++i) {
    if (!keep[i]) continue;
    for (std::size_t drop = 0; drop < 4; ++drop) {
      std::array<std::size_t, 3> t;
      for (std::size_t k = 0, j = 0; k < 4; ++k)
        if (k != drop) t[j++] = combos[i][k];
      by_triple[t].push_back(i);
    }
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& [triple, members] : by_triple)
    for (std::size_t x = 0; x < members.size(); ++x)
      for (std::size_t y = x + 1; y < members.size(); ++y) pairs.emplace_back(members[x], members[y]);
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

LinkKey make_link_key(const Combo& a, const Combo& b) {
  REGRASP_PRECONDITION(shares_three_faces(a, b), "the two combos of a link share exactly three faces");
  return a < b ? LinkKey{a, b} : LinkKey{b, a};
}

std::array<std::size_t, 5> link_faces(const LinkKey& link) {
  std::array<std::size_t, 5> faces{};
  std::set_union(link.first.begin(), link.first.end(), link.second.begin(), link.second.end(), faces.begin());
  return faces;
}

const Cell* find_cell(const SwitchingGraph& g, const Combo& combo) {
  auto it = g.cells.find(combo);
  return it == g.cells.end() ? nullptr : &it->second;
}

const Link* find_link(const SwitchingGraph& g, const Combo& a, const Combo& b) {
  auto it = g.links.find(make_link_key(a, b));
  return it == g.links.end() ? nullptr : &it->second;
}

void update_counts(SwitchingGraph& g) {
  g.stats["combos"] = g.combos.size();
  g.stats["cells"] = g.cells.size();
  g.stats["links"] = g.links.size();
  for (CellStatus s : {CellStatus::interior, CellStatus::touching, CellStatus::empty}) {
    auto has = [s](const auto& entry) { return entry.second.status == s; };
    g.stats[std::string("cells_") + to_string(s)] =
        static_cast<std::uint64_t>(std::count_if(g.cells.begin(), g.cells.end(), has));
    g.stats[std::string("links_") + to_string(s)] =
        static_cast<std::uint64_t>(std::count_if(g.links.begin(), g.links.end(), has));
  }
}

}  // namespace regrasp
