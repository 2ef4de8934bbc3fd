#include "graph/report/graph_comparison.h"

#include "core/errors.h"
#include "core/precondition.h"

namespace regrasp {
namespace {

// What a graph says of one element: interior, not interior (listed or implied touching/empty), or nothing.
enum class Verdict { interior, not_interior, unknown };

Verdict verdict(const Cell* cell) {
  if (!cell) return Verdict::unknown;
  return cell->status == CellStatus::interior ? Verdict::interior : Verdict::not_interior;
}

Verdict verdict(const SwitchingGraph& g, const LinkKey& key) {
  if (const Link* link = find_link(g, key.first, key.second))
    return link->status == CellStatus::interior ? Verdict::interior : Verdict::not_interior;
  // The link's region lies in each cell: a cell without interior rules the link out.
  for (const Combo& end : {key.first, key.second})
    if (verdict(find_cell(g, end)) == Verdict::not_interior) return Verdict::not_interior;
  return Verdict::unknown;
}

// Counts over one kind of element; `say(g, key)` is a graph's verdict on the element `key`.
template <class Map, class Say>
ElementCounts count(const SwitchingGraph& reference, const Map& reference_map, const SwitchingGraph& other,
                    const Map& other_map, Say say) {
  ElementCounts c;
  for (const auto& [key, element] : reference_map) {
    if (element.status != CellStatus::interior) continue;
    ++c.reference;
    if (say(other, key) == Verdict::interior) ++c.found;
    else ++c.missing;
  }
  for (const auto& [key, element] : other_map) {
    if (element.status != CellStatus::interior) continue;
    ++c.other;
    switch (say(reference, key)) {
      case Verdict::interior: break;  // counted as found above
      case Verdict::not_interior: ++c.spurious; break;
      case Verdict::unknown: ++c.unconfirmed; break;
    }
  }
  return c;
}

std::optional<double> ratio(std::size_t numerator, std::size_t denominator) {
  if (denominator == 0) return std::nullopt;
  return static_cast<double>(numerator) / static_cast<double>(denominator);
}

std::string parameter_text(const MethodParameter& p) {
  if (const auto* n = std::get_if<std::uint64_t>(&p)) return std::to_string(*n);
  if (const auto* s = std::get_if<std::string>(&p)) return *s;
  return "point";
}

}  // namespace

std::optional<double> precision(const ElementCounts& c) { return ratio(c.found, c.found + c.spurious); }
std::optional<double> recall(const ElementCounts& c) { return ratio(c.found, c.reference); }

void require_comparable(const SwitchingGraph& reference, const std::string& reference_name,
                        const SwitchingGraph& other, const std::string& other_name) {
  const std::string prefix = other_name + ": cannot compare with " + reference_name + ": ";
  if (other.object.faces != reference.object.faces || other.object.hash != reference.object.hash)
    throw InputError(prefix + "another object (" + std::to_string(other.object.faces) + " faces, hash " +
                     other.object.hash + " against " + std::to_string(reference.object.faces) + " faces, hash " +
                     reference.object.hash + ")");
  if (other.mu != reference.mu)
    throw InputError(prefix + "another friction (mu = " + to_string(other.mu) + " against mu = " +
                     to_string(reference.mu) + ")");
  if (other.combos != reference.combos)
    throw InputError(prefix + "the combos differ (" + std::to_string(other.combos.size()) + " against " +
                     std::to_string(reference.combos.size()) + ")");
}

GraphComparison compare_graphs(const SwitchingGraph& reference, const SwitchingGraph& other) {
  REGRASP_PRECONDITION(other.object.faces == reference.object.faces && other.object.hash == reference.object.hash &&
                           other.mu == reference.mu && other.combos == reference.combos,
                       "require_comparable holds (same object, mu and combos)");
  GraphComparison result;
  result.cells = count(reference, reference.cells, other, other.cells,
                       [](const SwitchingGraph& g, const Combo& combo) { return verdict(find_cell(g, combo)); });
  result.links = count(reference, reference.links, other, other.links,
                       [](const SwitchingGraph& g, const LinkKey& key) { return verdict(g, key); });
  return result;
}

std::string describe_method(const MethodInfo& method) {
  const auto get = [&](const char* name) -> std::string {
    auto it = method.parameters.find(name);
    return it == method.parameters.end() ? std::string() : parameter_text(it->second);
  };
  if (method.name == "faceted") return "faceted m=" + get("facets") + " " + get("side");
  if (method.name == "sampling") return "sampling N=" + get("samples") + " seed " + get("seed");
  return method.name;
}

}  // namespace regrasp
