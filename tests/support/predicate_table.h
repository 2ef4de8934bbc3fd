// Test helper: the expected-answer tables of tests/data/predicates/<name>.txt, in CGAL's data-driven
// style: one case per line, whitespace-separated tokens with the expected answer last, '#' to the end of
// a line a comment (each case says there why its answer is known).
#pragma once

#include "core/piece.h"
#include "core/rational.h"
#include "core/read_polyhedron.h"
#include "core/vec3.h"
#include "graph/check/graph_check.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace regrasp::testing {

struct TableCase {
  std::size_t line = 0;
  std::vector<std::string> tokens;
  std::string text;  // the whole line, for SCOPED_TRACE
};

inline std::vector<TableCase> read_table(const std::string& name) {
  const std::string path = std::string(REGRASP_SOURCE_DIR) + "/tests/data/predicates/" + name + ".txt";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<TableCase> cases;
  std::string text;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    std::istringstream words(text.substr(0, text.find('#')));
    TableCase c{line, {}, path + ":" + std::to_string(line) + ": " + text};
    for (std::string w; words >> w;) c.tokens.push_back(w);
    if (!c.tokens.empty()) cases.push_back(std::move(c));
  }
  return cases;
}

inline Rational rational_token(const std::string& token) {
  const std::optional<Rational> q = parse_rational(token);
  if (!q) throw std::runtime_error("not a rational: " + token);
  return *q;
}

// "x,y,z,..." as rationals.
inline std::vector<Rational> rationals_token(const std::string& token) {
  std::vector<Rational> values;
  std::istringstream parts(token);
  for (std::string part; std::getline(parts, part, ',');) values.push_back(rational_token(part));
  return values;
}

inline Vec3q vector_token(const std::string& token) {
  const std::vector<Rational> v = rationals_token(token);
  if (v.size() != 3) throw std::runtime_error("not a 3-vector: " + token);
  return {v[0], v[1], v[2]};
}

// "5-" is P_5^- (below face 5), "0+" is P_0^+.
inline bool is_factor_token(const std::string& token) {
  return token.size() >= 2 && (token.back() == '+' || token.back() == '-') &&
         token.find_first_not_of("0123456789") == token.size() - 1;
}
inline PieceFace factor_token(const std::string& token) {
  if (!is_factor_token(token)) throw std::runtime_error("not a factor: " + token);
  return {std::stoul(token.substr(0, token.size() - 1)), token.back() == '+' ? Side::above : Side::below};
}

// regrasp check's verdict (graph/check, sharing no code with quadric/) on a certificate of `status` for
// `piece`: nullopt when it proves that status.
inline std::optional<std::string> independent_piece_failure(const Polyhedron& polyhedron, const Rational& mu,
                                                            const std::vector<PieceFace>& piece, PieceStatus status,
                                                            std::optional<Vec3q> point, std::vector<Vec3q> dual) {
  std::vector<GraphChecker::Factor> factors;
  PieceCertificate certificate;
  for (const PieceFace& f : piece) {
    const char side = f.side == Side::above ? '+' : '-';
    factors.push_back({f.face, side});
    certificate.sides += side;
  }
  certificate.status = status;
  certificate.point = point;
  certificate.dual = std::move(dual);
  certificate.path = PiecePath::fast;
  return GraphChecker(polyhedron, mu).piece_failure(factors, certificate);
}

// A bundled object by its name under data/objects/, without the extension.
inline Polyhedron table_object(const std::string& name) {
  return read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name + ".off");
}

}  // namespace regrasp::testing
