#include "graph/graph_json.h"

#include "core/errors.h"
#include "core/precondition.h"
#include "graph/json_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <ostream>
#include <set>
#include <sstream>

namespace regrasp {

using nlohmann::json;

namespace {

// ---------------------------------------------------------------- writing

json combo_json(const Combo& c) { return json::array({c[0], c[1], c[2], c[3]}); }

json witness_json(const std::optional<Vec3q>& w) {
  if (!w) return nullptr;
  return json::array({to_string(w->x), to_string(w->y), to_string(w->z)});
}

json integers_json(const std::vector<Integer>& coefficients) {
  json a = json::array();
  for (const Integer& c : coefficients) a.push_back(c.get_str());
  return a;
}

json algebraic_point_json(const AlgebraicPointData& p) {
  return {{"polynomial", integers_json(p.polynomial)},
          {"lower", to_string(p.lower)},
          {"upper", to_string(p.upper)},
          {"numerators", json::array({integers_json(p.numerators[0]), integers_json(p.numerators[1]),
                                      integers_json(p.numerators[2])})},
          {"denominator", integers_json(p.denominator)},
          {"decimals", p.decimals}};
}

// Only what the piece carries: absent optionals and empty lists leave their keys out.
json piece_json(const PieceCertificate& piece) {
  json j = {{"sides", piece.sides}, {"status", to_string(piece.status)}};
  if (piece.point) j["point"] = witness_json(piece.point);
  if (piece.algebraic_point) j["algebraic_point"] = algebraic_point_json(*piece.algebraic_point);
  if (!piece.dual.empty()) {
    json& dual = j["dual"] = json::array();
    for (const Vec3q& w : piece.dual) dual.push_back(witness_json(w));
  }
  if (piece.tangency) j["tangency"] = json::array({(*piece.tangency)[0], (*piece.tangency)[1]});
  if (piece.path) j["path"] = *piece.path == PiecePath::fast ? "fast" : "algebraic";
  return j;
}

json pieces_json(const std::vector<PieceCertificate>& pieces) {
  json a = json::array();
  for (const PieceCertificate& piece : pieces) a.push_back(piece_json(piece));
  return a;
}

json geometry_json(const CellGeometry& geometry) {
  json vertices = json::array();
  for (const AlgebraicPointData& v : geometry.vertices) vertices.push_back(algebraic_point_json(v));
  return {{"vertices", vertices},
          {"box_min", geometry.box_min},
          {"box_max", geometry.box_max},
          {"box_tight", geometry.box_tight}};
}

json parameter_json(const MethodParameter& p) {
  return std::visit([](const auto& value) { return json(value); }, p);
}

json cell_json(const Combo& combo, const Cell& cell) {
  json components = cell.components ? json(*cell.components) : json(nullptr);
  json c = {{"faces", combo_json(combo)},
            {"status", to_string(cell.status)},
            {"components", components},
            {"witness", witness_json(cell.witness)}};
  if (!cell.pieces.empty()) c["pieces"] = pieces_json(cell.pieces);
  if (cell.geometry) c["geometry"] = geometry_json(*cell.geometry);
  return c;
}

json link_json(const LinkKey& key, const Link& link) {
  json l = {{"cells", json::array({combo_json(key.first), combo_json(key.second)})},
            {"status", to_string(link.status)},
            {"witness", witness_json(link.witness)}};
  if (!link.pieces.empty()) l["pieces"] = pieces_json(link.pieces);
  return l;
}

std::string compact(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

// One top-level key and its value; a non-empty object or array has one member per line.
void write_member(std::ostream& out, const char* key, const json& value, bool last) {
  out << "  " << compact(key) << ": ";
  if ((value.is_object() || value.is_array()) && !value.empty()) {
    out << (value.is_object() ? "{\n" : "[\n");
    std::size_t i = 0;
    for (auto e = value.begin(); e != value.end(); ++e, ++i) {
      out << "    ";
      if (value.is_object()) out << compact(e.key()) << ": ";
      out << compact(e.value()) << (i + 1 < value.size() ? ",\n" : "\n");
    }
    out << "  " << (value.is_object() ? "}" : "]");
  } else {
    out << compact(value);
  }
  out << (last ? "\n" : ",\n");
}

}  // namespace

// The layout: top-level keys in sorted order, one per line; the members of second-level objects and
// arrays one per line, each printed compactly (a cell or a link is one line, so files diff well and stay
// small). The keys sort as cells, combos, format, links, method, mu, object, stats, timing: cells come
// first and links before the counts, which is what lets a build hand them over as it decides them.
SwitchingGraphWriter::SwitchingGraphWriter(std::ostream& out) : out_(out) { out_ << "{\n"; }

void SwitchingGraphWriter::element(const std::string& text) {
  out_ << (elements_ == 0 ? "[\n    " : ",\n    ") << text;
  ++elements_;
}

void SwitchingGraphWriter::open(const char* key) { out_ << "  " << compact(key) << ": "; }

void SwitchingGraphWriter::close_array(bool last) {
  out_ << (elements_ == 0 ? "[]" : "\n  ]") << (last ? "\n" : ",\n");
  elements_ = 0;
}

void SwitchingGraphWriter::cell(const Combo& combo, const Cell& cell) {
  REGRASP_PRECONDITION(stage_ == Stage::cells, "cells come first");
  if (elements_ == 0) open("cells");
  element(compact(cell_json(combo, cell)));
}

void SwitchingGraphWriter::combos(const std::vector<Combo>& combos) {
  REGRASP_PRECONDITION(stage_ == Stage::cells, "combos follow the cells, once");
  if (elements_ == 0) open("cells");
  close_array(false);
  open("combos");
  for (const Combo& c : combos) element(compact(combo_json(c)));
  close_array(false);
  write_member(out_, "format", kSwitchingGraphFormat, false);
  stage_ = Stage::links;
}

void SwitchingGraphWriter::link(const LinkKey& key, const Link& link) {
  REGRASP_PRECONDITION(stage_ == Stage::links, "links follow the combos");
  if (elements_ == 0) open("links");
  element(compact(link_json(key, link)));
}

void SwitchingGraphWriter::finish(const SwitchingGraph& g) {
  REGRASP_PRECONDITION(stage_ == Stage::links, "finish follows the combos");
  if (elements_ == 0) open("links");
  close_array(false);
  json parameters = json::object();
  for (const auto& [key, value] : g.method.parameters) parameters[key] = parameter_json(value);
  write_member(out_, "method", {{"name", g.method.name}, {"parameters", parameters}}, false);
  write_member(out_, "mu", to_string(g.mu), false);
  write_member(out_, "object", {{"path", g.object.path}, {"faces", g.object.faces}, {"hash", g.object.hash}}, false);
  write_member(out_, "stats", json(g.stats), false);
  write_member(out_, "timing", json(g.timing), true);
  out_ << "}\n";
  stage_ = Stage::done;
}

namespace {

// ---------------------------------------------------------------- reading

// The format's own types on top of the checked accessors.
class GraphReader : public JsonReader {
 public:
  using JsonReader::JsonReader;

  std::optional<Vec3q> witness(const json& v, const std::string& where) const {
    if (v.is_null()) return std::nullopt;
    if (!v.is_array() || v.size() != 3) fail(where, "expected null or an array of three rational strings");
    return Vec3q{rational(v[0], where + "[0]"), rational(v[1], where + "[1]"), rational(v[2], where + "[2]")};
  }

  Combo combo(const json& v, std::size_t faces, const std::string& where) const {
    if (!v.is_array() || v.size() != 4) fail(where, "expected four face ids");
    Combo c{};
    for (std::size_t i = 0; i < 4; ++i) {
      std::uint64_t id = count(v[i], where + "[" + std::to_string(i) + "]");
      if (id >= faces)
        fail(where, "face id " + std::to_string(id) + " out of range (the object has " + std::to_string(faces) +
                        " faces)");
      c[i] = static_cast<std::size_t>(id);
    }
    if (!std::is_sorted(c.begin(), c.end()) || std::adjacent_find(c.begin(), c.end()) != c.end())
      fail(where, "face ids must be strictly increasing");
    return c;
  }

  CellStatus status(const json& v, const std::string& where) const {
    std::string t = text(v, where);
    std::optional<CellStatus> s = parse_piece_status(t);
    if (!s) fail(where, "unknown status '" + t + "' (expected interior, touching or empty)");
    return *s;
  }

  // A decimal integer string: an optional '-' and digits, nothing else (no "+1", "1.0" or "2/2").
  Integer integer(const json& v, const std::string& where) const {
    std::string t = text(v, where);
    std::size_t digits = !t.empty() && t[0] == '-' ? 1 : 0;
    if (t.size() == digits || !std::all_of(t.begin() + static_cast<std::ptrdiff_t>(digits), t.end(),
                                            [](char c) { return c >= '0' && c <= '9'; }))
      fail(where, "'" + t + "' is not a decimal integer");
    return Integer(t, 10);
  }

  // A polynomial: integer coefficients, lowest degree first ([] is the zero polynomial).
  std::vector<Integer> coefficients(const json& parent, const char* key, const std::string& where) const {
    const json& v = array(parent, key, where);
    std::vector<Integer> out;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(integer(v[i], index(path(where, key), i)));
    return out;
  }

  // Three strings that are exact decimal or rational text (approximations for people and bounds).
  std::array<std::string, 3> decimal_triple(const json& parent, const char* key, const std::string& where) const {
    const json& v = array(parent, key, where);
    std::string here = path(where, key);
    if (v.size() != 3) fail(here, "expected three decimal strings");
    std::array<std::string, 3> out;
    for (std::size_t k = 0; k < 3; ++k) {
      out[k] = text(v[k], index(here, k));
      if (!parse_rational(out[k])) fail(index(here, k), "'" + out[k] + "' is not a decimal number");
    }
    return out;
  }

  AlgebraicPointData algebraic_point(const json& v, const std::string& where) const {
    if (!v.is_object()) fail(where, "expected an object");
    AlgebraicPointData p;
    p.polynomial = coefficients(v, "polynomial", where);
    if (p.polynomial.size() < 2 || p.polynomial.back() == 0)
      fail(path(where, "polynomial"), "expected degree at least 1 and a non-zero leading coefficient");
    p.lower = rational(member(v, "lower", where), path(where, "lower"));
    p.upper = rational(member(v, "upper", where), path(where, "upper"));
    const json& numerators = array(v, "numerators", where);
    if (numerators.size() != 3) fail(path(where, "numerators"), "expected three polynomials");
    for (std::size_t k = 0; k < 3; ++k) {
      std::string here = index(path(where, "numerators"), k);
      if (!numerators[k].is_array()) fail(here, "expected an array");
      for (std::size_t i = 0; i < numerators[k].size(); ++i)
        p.numerators[k].push_back(integer(numerators[k][i], index(here, i)));
    }
    p.denominator = coefficients(v, "denominator", where);
    if (p.denominator.empty()) fail(path(where, "denominator"), "expected at least one coefficient");
    p.decimals = decimal_triple(v, "decimals", where);
    return p;
  }

  // The certificates of one cell or link: `faces` factors per piece, each sign pattern at most once.
  std::vector<PieceCertificate> pieces(const json& parent, std::size_t faces, const std::string& where) const {
    std::vector<PieceCertificate> out;
    if (!parent.contains("pieces")) return out;
    const json& v = array(parent, "pieces", where);
    std::string here = path(where, "pieces");
    if (v.empty()) fail(here, "an empty list is written as no key");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(piece(v[i], faces, index(here, i), seen));
    return out;
  }

  PieceCertificate piece(const json& v, std::size_t faces, const std::string& where,
                         std::set<std::string>& seen) const {
    if (!v.is_object()) fail(where, "expected an object");
    PieceCertificate p;
    p.sides = text(member(v, "sides", where), path(where, "sides"));
    if (p.sides.size() != faces ||
        !std::all_of(p.sides.begin(), p.sides.end(), [](char c) { return c == '+' || c == '-'; }))
      fail(path(where, "sides"), "'" + p.sides + "' is not " + std::to_string(faces) + " signs '+' or '-'");
    if (!seen.insert(p.sides).second) fail(path(where, "sides"), "the piece " + p.sides + " appears twice");
    p.status = status(member(v, "status", where), path(where, "status"));
    if (v.contains("point")) {
      p.point = witness(v["point"], path(where, "point"));
      if (!p.point) fail(path(where, "point"), "expected an array of three rational strings");
    }
    if (v.contains("algebraic_point"))
      p.algebraic_point = algebraic_point(v["algebraic_point"], path(where, "algebraic_point"));
    if (v.contains("dual")) {
      const json& dual = array(v, "dual", where);
      std::string here = path(where, "dual");
      if (dual.size() != faces) fail(here, "expected one vector per face (" + std::to_string(faces) + ")");
      for (std::size_t i = 0; i < dual.size(); ++i) {
        std::optional<Vec3q> w = witness(dual[i], index(here, i));
        if (!w) fail(index(here, i), "expected an array of three rational strings");
        p.dual.push_back(*w);
      }
    }
    if (v.contains("tangency")) {
      const json& t = v["tangency"];
      std::string here = path(where, "tangency");
      if (!t.is_array() || t.size() != 2) fail(here, "expected two factor indices");
      std::array<std::size_t, 2> factors{};
      for (std::size_t k = 0; k < 2; ++k) {
        std::uint64_t f = count(t[k], index(here, k));
        if (f >= faces) fail(index(here, k), "factor " + std::to_string(f) + " out of range (the piece has " +
                                                 std::to_string(faces) + ")");
        factors[k] = static_cast<std::size_t>(f);
      }
      if (factors[0] == factors[1]) fail(here, "the two factors must differ");
      p.tangency = factors;
    }
    if (v.contains("path")) {
      const std::string t = text(v["path"], path(where, "path"));
      if (t == "fast") p.path = PiecePath::fast;
      else if (t == "algebraic") p.path = PiecePath::algebraic;
      else fail(path(where, "path"), "unknown path '" + t + "' (expected fast or algebraic)");
    }
    return p;
  }

  CellGeometry geometry(const json& v, const std::string& where) const {
    if (!v.is_object()) fail(where, "expected an object");
    CellGeometry g;
    const json& vertices = array(v, "vertices", where);
    for (std::size_t i = 0; i < vertices.size(); ++i)
      g.vertices.push_back(algebraic_point(vertices[i], index(path(where, "vertices"), i)));
    g.box_min = decimal_triple(v, "box_min", where);
    g.box_max = decimal_triple(v, "box_max", where);
    if (v.contains("box_tight")) {  // absent in older files: no tightness claimed
      const json& t = v["box_tight"];
      if (!t.is_array() || t.size() != 3 || !std::all_of(t.begin(), t.end(), [](const json& b) { return b.is_boolean(); }))
        fail(path(where, "box_tight"), "expected three booleans");
      for (std::size_t k = 0; k < 3; ++k) g.box_tight[k] = t[k].get<bool>();
    }
    return g;
  }

  MethodParameter parameter(const json& v, const std::string& where) const {
    if (v.is_number_unsigned()) return v.get<std::uint64_t>();
    if (v.is_string()) return v.get<std::string>();
    if (v.is_array()) {
      std::vector<std::string> items;
      for (std::size_t i = 0; i < v.size(); ++i) items.push_back(text(v[i], where + "[" + std::to_string(i) + "]"));
      return items;
    }
    fail(where, "expected a non-negative integer, a string or an array of strings");
  }

  SwitchingGraph graph(const json& doc, const ObjectInfo* expected) const {
    if (!doc.is_object()) fail("document", "expected a JSON object");
    std::string format = text(member(doc, "format", "document"), "format");
    if (format != kSwitchingGraphFormat)
      fail("format", "unknown format '" + format + "' (expected " + kSwitchingGraphFormat + ")");

    SwitchingGraph g;
    const json& object_json = object(doc, "object", "document");
    g.object.path = text(member(object_json, "path", "object"), "object.path");
    g.object.faces = count(member(object_json, "faces", "object"), "object.faces");
    g.object.hash = text(member(object_json, "hash", "object"), "object.hash");
    if (expected) {
      if (g.object.faces != expected->faces)
        fail("object.faces", std::to_string(g.object.faces) + " faces, but the object " + expected->path + " has " +
                                 std::to_string(expected->faces) + " (the graph belongs to another object)");
      if (g.object.hash != expected->hash)
        fail("object.hash", "geometry hash " + g.object.hash + " does not match " + expected->hash + " of " +
                                expected->path + " (the graph belongs to another object)");
    }

    g.mu = rational(member(doc, "mu", "document"), "mu");
    if (g.mu <= 0) fail("mu", "must be positive");

    const json& method = object(doc, "method", "document");
    g.method.name = text(member(method, "name", "method"), "method.name");
    const json& parameters = object(method, "parameters", "method");
    for (auto it = parameters.begin(); it != parameters.end(); ++it)
      g.method.parameters[it.key()] = parameter(it.value(), "method.parameters." + it.key());

    const json& combos = array(doc, "combos", "document");
    for (std::size_t i = 0; i < combos.size(); ++i) {
      Combo c = combo(combos[i], g.object.faces, index("combos", i));
      if (!g.combos.empty() && !(g.combos.back() < c)) fail(index("combos", i), "combos must be sorted and distinct");
      g.combos.push_back(c);
    }

    const json& cells = array(doc, "cells", "document");
    for (std::size_t i = 0; i < cells.size(); ++i) {
      std::string where = index("cells", i);
      const json& e = cells[i];
      if (!e.is_object()) fail(where, "expected an object");
      Combo c = combo(member(e, "faces", where), g.object.faces, where + ".faces");
      if (!std::binary_search(g.combos.begin(), g.combos.end(), c)) fail(where + ".faces", "not one of the combos");
      Cell cell;
      cell.status = status(member(e, "status", where), where + ".status");
      const json& components = member(e, "components", where);
      if (!components.is_null()) cell.components = count(components, where + ".components");
      cell.witness = witness(member(e, "witness", where), where + ".witness");
      cell.pieces = pieces(e, 4, where);
      if (e.contains("geometry")) cell.geometry = geometry(e["geometry"], where + ".geometry");
      if (!g.cells.emplace(c, std::move(cell)).second) fail(where, "the cell appears twice");
    }

    const json& links = array(doc, "links", "document");
    for (std::size_t i = 0; i < links.size(); ++i) {
      std::string where = index("links", i);
      const json& e = links[i];
      if (!e.is_object()) fail(where, "expected an object");
      const json& ends = member(e, "cells", where);
      if (!ends.is_array() || ends.size() != 2) fail(where + ".cells", "expected two combos");
      Combo a = combo(ends[0], g.object.faces, where + ".cells[0]");
      Combo b = combo(ends[1], g.object.faces, where + ".cells[1]");
      if (!shares_three_faces(a, b)) fail(where + ".cells", "the two combos must share exactly three faces");
      if (!g.cells.count(a) || !g.cells.count(b)) fail(where + ".cells", "both ends must be cells");
      Link link;
      link.status = status(member(e, "status", where), where + ".status");
      link.witness = witness(member(e, "witness", where), where + ".witness");
      link.pieces = pieces(e, 5, where);
      if (!g.links.emplace(make_link_key(a, b), std::move(link)).second) fail(where, "the link appears twice");
    }

    const json& stats = object(doc, "stats", "document");
    for (auto it = stats.begin(); it != stats.end(); ++it) g.stats[it.key()] = count(it.value(), "stats." + it.key());
    // The counts derived from the data must agree with it (a truncated or edited file fails here).
    SwitchingGraph derived;
    derived.combos = g.combos;
    derived.cells = g.cells;
    derived.links = g.links;
    update_counts(derived);
    for (const auto& [key, value] : derived.stats) {
      auto it = g.stats.find(key);
      if (it != g.stats.end() && it->second != value)
        fail("stats." + key, std::to_string(it->second) + " but the file lists " + std::to_string(value));
    }

    const json& timing = object(doc, "timing", "document");
    for (auto it = timing.begin(); it != timing.end(); ++it) {
      if (!it.value().is_number()) fail("timing." + it.key(), "expected a number of seconds");
      g.timing[it.key()] = it.value().get<double>();
    }
    return g;
  }
};

}  // namespace

void write_switching_graph(std::ostream& out, const SwitchingGraph& g) {
  SwitchingGraphWriter writer(out);
  for (const auto& [combo, cell] : g.cells) writer.cell(combo, cell);
  writer.combos(g.combos);
  for (const auto& [key, link] : g.links) writer.link(key, link);
  writer.finish(g);
}

std::string switching_graph_json(const SwitchingGraph& g) {
  std::ostringstream out;
  write_switching_graph(out, g);
  return out.str();
}

SwitchingGraph read_switching_graph(std::istream& in, const std::string& source, const ObjectInfo* expected) {
  GraphReader reader(source);
  return reader.graph(reader.parse(in), expected);
}

SwitchingGraph read_switching_graph_file(const std::string& path, const ObjectInfo* expected) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open switching graph file");
  return read_switching_graph(in, path, expected);
}

}  // namespace regrasp
