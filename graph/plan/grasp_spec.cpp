#include "graph/plan/grasp_spec.h"

#include "core/errors.h"

#include <algorithm>

namespace regrasp {
namespace {

std::vector<std::string> split(const std::string& text, const std::string& separators) {
  std::vector<std::string> parts;
  std::string current;
  for (char ch : text) {
    if (separators.find(ch) != std::string::npos) {
      if (!current.empty()) parts.push_back(current);
      current.clear();
    } else {
      current += ch;
    }
  }
  if (!current.empty()) parts.push_back(current);
  return parts;
}

std::size_t parse_face_id(const std::string& text, const std::string& what) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 9)
    throw InputError(what + ": '" + text + "' is not a face id");
  return std::stoul(text);
}

}  // namespace

GraspSpec parse_grasp_spec(const std::string& text, const std::string& what) {
  GraspSpec spec;
  if (text.find(':') == std::string::npos) {
    std::vector<std::string> ids = split(text, ", ");
    if (ids.size() != 4) throw InputError(what + ": '" + text + "' is neither a combo a,b,c,d nor four contacts F:x,y,z");
    Combo c{};
    for (std::size_t i = 0; i < 4; ++i) c[i] = parse_face_id(ids[i], what);
    std::sort(c.begin(), c.end());
    spec.combo = c;
    return spec;
  }
  std::vector<std::string> contacts = split(text, " ;");
  if (contacts.size() != 4) throw InputError(what + ": expected four contacts F:x,y,z, got " + std::to_string(contacts.size()));
  std::array<FingerContact, 4> out;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t colon = contacts[i].find(':');
    if (colon == std::string::npos) throw InputError(what + ": contact '" + contacts[i] + "' is not F:x,y,z");
    out[i].face = parse_face_id(contacts[i].substr(0, colon), what);
    std::vector<std::string> xyz = split(contacts[i].substr(colon + 1), ",");
    if (xyz.size() != 3) throw InputError(what + ": contact '" + contacts[i] + "' needs three coordinates");
    std::array<Rational, 3> c;
    for (std::size_t k = 0; k < 3; ++k) {
      std::optional<Rational> q = parse_rational(xyz[k]);
      if (!q) throw InputError(what + ": '" + xyz[k] + "' in contact '" + contacts[i] + "' is not a rational");
      c[k] = *q;
    }
    out[i].point = {c[0], c[1], c[2]};
  }
  spec.contacts = out;
  return spec;
}

}  // namespace regrasp
