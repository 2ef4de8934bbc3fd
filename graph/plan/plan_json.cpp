#include "graph/plan/plan_json.h"

#include "core/errors.h"
#include "graph/json_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <ostream>

namespace regrasp {

using nlohmann::json;

namespace {

json point_json(const Vec3q& p) { return json::array({to_string(p.x), to_string(p.y), to_string(p.z)}); }
json combo_json(const Combo& c) { return json::array({c[0], c[1], c[2], c[3]}); }

json state_json(const HandState& s) {
  json fingers = json::array();
  for (const auto& f : s.fingers)
    fingers.push_back(f ? json{{"face", f->face}, {"point", point_json(f->point)}} : json(nullptr));
  json in_use = json::array();
  for (std::size_t k : s.in_use) in_use.push_back(k + 1);
  return {{"fingers", fingers}, {"in_use", in_use}, {"x0", point_json(s.x0)}};
}

json move_json(const Move& m) {
  json j = {{"kind", to_string(m.kind)}, {"finger", m.finger + 1}, {"face", m.face}};
  if (m.from) j["from"] = point_json(*m.from);
  if (m.to) j["to"] = point_json(*m.to);
  if (m.x0) j["x0"] = point_json(*m.x0);
  return j;
}

std::string text(const Vec3q& p) {
  return "(" + to_string(p.x) + ", " + to_string(p.y) + ", " + to_string(p.z) + ")";
}

// ---------------------------------------------------------------- reading

// The plan's own types on top of the checked accessors; `faces` bounds the face ids once it is read.
struct PlanReader : JsonReader {
  using JsonReader::JsonReader;
  std::size_t faces = 0;

  std::size_t face(const json& j, const std::string& where) const {
    if (faces == 0) fail(where, "the object has no faces");
    return count_in(j, where, 0, faces - 1);
  }
  Vec3q point(const json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 3) fail(where, "expected a point [x, y, z]");
    return {rational(j[0], where + "[0]"), rational(j[1], where + "[1]"), rational(j[2], where + "[2]")};
  }
  std::optional<Vec3q> optional_point(const json& j, const char* name, const std::string& where) const {
    if (!j.contains(name)) return std::nullopt;
    return point(j.at(name), where + "." + name);
  }

  HandState state(const json& j, const std::string& where) const {
    HandState s;
    const json& fingers = member(j, "fingers", where);
    if (!fingers.is_array() || fingers.size() != kHandFingers) fail(where + ".fingers", "expected 5 fingers");
    for (std::size_t k = 0; k < kHandFingers; ++k) {
      const std::string w = where + ".fingers[" + std::to_string(k) + "]";
      if (fingers[k].is_null()) continue;
      s.fingers[k] = FingerContact{face(member(fingers[k], "face", w), w + ".face"), point(member(fingers[k], "point", w), w + ".point")};
    }
    const json& in_use = member(j, "in_use", where);
    if (!in_use.is_array() || in_use.size() != 4) fail(where + ".in_use", "expected four finger numbers");
    for (std::size_t k = 0; k < 4; ++k)
      s.in_use[k] = count_in(in_use[k], where + ".in_use[" + std::to_string(k) + "]", 1, kHandFingers) - 1;
    s.x0 = point(member(j, "x0", where), where + ".x0");
    return s;
  }

  Move move(const json& j, const std::string& where) const {
    Move m;
    const json& kind = member(j, "kind", where);
    if (kind == "place") m.kind = MoveKind::place;
    else if (kind == "lift") m.kind = MoveKind::lift;
    else if (kind == "slide") m.kind = MoveKind::slide;
    else fail(where + ".kind", "expected place, lift or slide");
    m.finger = count_in(member(j, "finger", where), where + ".finger", 1, kHandFingers) - 1;
    m.face = face(member(j, "face", where), where + ".face");
    m.from = optional_point(j, "from", where);
    m.to = optional_point(j, "to", where);
    m.x0 = optional_point(j, "x0", where);
    return m;
  }
};

}  // namespace

void write_plan(std::ostream& out, const Plan& plan) {
  json doc;
  doc["format"] = kPlanFormat;
  doc["object"] = {{"path", plan.object.path}, {"faces", plan.object.faces}, {"hash", plan.object.hash}};
  doc["mu"] = to_string(plan.mu);
  doc["graph_method"] = plan.graph_method;
  json cells = json::array();
  for (const Combo& c : plan.cells) cells.push_back(combo_json(c));
  doc["cells"] = cells;
  json states = json::array(), moves = json::array();
  for (const HandState& s : plan.states) states.push_back(state_json(s));
  for (const Move& m : plan.moves) moves.push_back(move_json(m));
  doc["states"] = states;
  doc["moves"] = moves;
  doc["stats"] = {{"states", plan.states.size()},
                  {"moves", plan.moves.size()},
                  {"places", count_moves(plan, MoveKind::place)},
                  {"lifts", count_moves(plan, MoveKind::lift)},
                  {"slides", count_moves(plan, MoveKind::slide)},
                  {"switchings", plan.cells.empty() ? 0 : plan.cells.size() - 1},
                  {"in_region_switchings", count_in_region_switchings(plan)}};
  out << doc.dump(1) << '\n';
}

void write_plan_text(std::ostream& out, const Plan& plan) {
  out << "plan for " << plan.object.path << " (" << plan.object.faces << " faces), mu = " << to_string(plan.mu)
      << ", graph " << plan.graph_method << ": " << plan.moves.size() << " moves, "
      << (plan.cells.empty() ? 0 : plan.cells.size() - 1) << " switchings between cells, "
      << count_in_region_switchings(plan) << " switchings within a region\n";
  for (std::size_t k = 0; k < plan.states.size(); ++k) {
    const HandState& s = plan.states[k];
    out << "state " << k << "  x0 " << text(s.x0) << '\n';
    for (std::size_t f = 0; f < kHandFingers; ++f) {
      out << "  finger " << f + 1 << ": ";
      if (!s.fingers[f]) out << "free";
      else out << "F" << s.fingers[f]->face << " at " << text(s.fingers[f]->point);
      if (std::find(s.in_use.begin(), s.in_use.end(), f) != s.in_use.end()) out << "  [grasp]";
      out << '\n';
    }
    if (k < plan.moves.size()) {
      const Move& m = plan.moves[k];
      out << "move " << k << ": " << to_string(m.kind) << " finger " << m.finger + 1 << " on F" << m.face;
      if (m.kind == MoveKind::slide) out << " from " << text(*m.from) << " to " << text(*m.to) << " (x0 fixed at " << text(*m.x0) << ")";
      else if (m.kind == MoveKind::place) out << " at " << text(*m.to);
      if (m.kind != MoveKind::slide)
        if (const auto other = other_finger_on(plan.states[k + 1], m.face, m.finger))
          out << (m.kind == MoveKind::place ? " beside finger " : ", finger ") << *other + 1
              << (m.kind == MoveKind::place ? " (switching within its region)" : " stays on it");
      out << '\n';
    }
  }
}

Plan read_plan(std::istream& in, const std::string& source) {
  PlanReader r(source);
  const json doc = r.parse(in);
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != kPlanFormat)
    r.fail("format", std::string("expected \"") + kPlanFormat + "\"");
  Plan plan;
  const json& object = r.member(doc, "object", "object");
  const json& faces = r.member(object, "faces", "object");
  if (!faces.is_number_unsigned()) r.fail("object.faces", "expected a face count");
  r.faces = faces.get<std::size_t>();
  const json& path = r.member(object, "path", "object"), &hash = r.member(object, "hash", "object");
  if (!path.is_string() || !hash.is_string()) r.fail("object", "path and hash must be strings");
  plan.object = {path.get<std::string>(), r.faces, hash.get<std::string>()};
  plan.mu = r.rational(r.member(doc, "mu", "mu"), "mu");
  if (plan.mu <= 0) r.fail("mu", "must be positive");
  if (doc.contains("graph_method") && doc["graph_method"].is_string()) plan.graph_method = doc["graph_method"];
  if (doc.contains("cells")) {
    const json& cells = doc["cells"];
    if (!cells.is_array()) r.fail("cells", "expected an array of face quadruples");
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const std::string w = "cells[" + std::to_string(k) + "]";
      if (!cells[k].is_array() || cells[k].size() != 4) r.fail(w, "expected four face ids");
      Combo c{};
      for (std::size_t i = 0; i < 4; ++i) c[i] = r.face(cells[k][i], w);
      plan.cells.push_back(c);
    }
  }
  const json& states = r.member(doc, "states", "states");
  const json& moves = r.member(doc, "moves", "moves");
  if (!states.is_array() || states.empty()) r.fail("states", "expected a non-empty array");
  if (!moves.is_array() || moves.size() + 1 != states.size()) r.fail("moves", "expected one move fewer than states");
  for (std::size_t k = 0; k < states.size(); ++k) plan.states.push_back(r.state(states[k], "states[" + std::to_string(k) + "]"));
  for (std::size_t k = 0; k < moves.size(); ++k) plan.moves.push_back(r.move(moves[k], "moves[" + std::to_string(k) + "]"));
  return plan;
}

Plan read_plan_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open plan file");
  return read_plan(in, path);
}

}  // namespace regrasp
