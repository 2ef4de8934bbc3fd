// Writes and reads a SwitchingGraph as the JSON document `regrasp-switching-graph/1` (SPEC §4;
// every key is described in papers/switching-graph-format.md). Rationals are written as "p/q" strings.
#pragma once

#include "graph/switching_graph.h"

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace regrasp {

inline constexpr const char* kSwitchingGraphFormat = "regrasp-switching-graph/1";

// Deterministic: keys and arrays sorted, one cell or link per line; equal graphs give equal bytes.
void write_switching_graph(std::ostream& out, const SwitchingGraph& g);

// The same document written piece by piece, for builds that hand each cell and link over once it is
// decided and then forget it: cell() in combo order, then combos() once, then link() in key order, then
// finish(g) with the rest (method, mu, object, stats, timing of g; its cells and links are not read).
// The bytes are write_switching_graph's for the graph so described.
class SwitchingGraphWriter {
 public:
  explicit SwitchingGraphWriter(std::ostream& out);
  void cell(const Combo& combo, const Cell& cell);
  void combos(const std::vector<Combo>& combos);
  void link(const LinkKey& key, const Link& link);
  void finish(const SwitchingGraph& g);

 private:
  enum class Stage { cells, links, done };
  void open(const char* key);
  void element(const std::string& text);
  void close_array(bool last);

  std::ostream& out_;
  Stage stage_ = Stage::cells;
  std::size_t elements_ = 0;  // of the array being written
};
std::string switching_graph_json(const SwitchingGraph& g);

// Reads and validates a document (format, keys, types, rationals, face ids, combos, consistency of the
// counts); `source` names it in messages. With `expected`, the object's face count and geometry hash
// must match it (the graph must be about this object). Throws InputError "<source>: <where>: <why>".
SwitchingGraph read_switching_graph(std::istream& in, const std::string& source,
                                    const ObjectInfo* expected = nullptr);
SwitchingGraph read_switching_graph_file(const std::string& path, const ObjectInfo* expected = nullptr);

}  // namespace regrasp
