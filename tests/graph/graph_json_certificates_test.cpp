// The certificate and geometry keys of regrasp-switching-graph/1 (cells[].pieces, links[].pieces,
// cells[].geometry): exact round trips, keys only when present, and a path-naming error for bad data.
#include "core/errors.h"
#include "graph/graph_json.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <functional>
#include <sstream>

using namespace regrasp;
using nlohmann::json;

namespace {

// α = √2 (the root of x² − 2 in (1, 3/2)) and the point (α, −3, (α + 1)/2) as (2α, −6, α + 1)/2.
AlgebraicPointData sqrt2_point() {
  AlgebraicPointData p;
  p.polynomial = {Integer(-2), Integer(0), Integer(1)};
  p.lower = 1;
  p.upper = Rational(3, 2);
  p.numerators = {std::vector<Integer>{Integer(0), Integer(2)}, std::vector<Integer>{Integer(-6)},
                  std::vector<Integer>{Integer(1), Integer(1)}};
  p.denominator = {Integer(2)};
  p.decimals = {"1.414213562373095048801688724210", "-3", "1.207106781186547524400844362105"};
  return p;
}

SwitchingGraph certified_graph() {
  SwitchingGraph g;
  g.object = {"thing.off", 6, "0123456789abcdef"};
  g.mu = Rational(1, 5);
  g.method.name = "exact";
  g.combos = {{0, 1, 2, 3}, {0, 1, 2, 4}};
  Cell a;
  a.status = CellStatus::touching;
  a.components = 1;
  PieceCertificate touching{"++--", CellStatus::touching, Vec3q{0, 0, 0}, std::nullopt,
                            {Vec3q{0, 0, 1}, Vec3q{0, 0, -1}, Vec3q{}, Vec3q{}}, std::nullopt, PiecePath::fast};
  PieceCertificate tangent{"+-+-", CellStatus::touching, std::nullopt, sqrt2_point(), {},
                           std::array<std::size_t, 2>{1, 3}, PiecePath::algebraic};
  PieceCertificate empty{"----", CellStatus::empty, std::nullopt, std::nullopt,
                         {Vec3q{Rational(1, 3), 0, 0}, Vec3q{Rational(-1, 3), 0, 0}, Vec3q{}, Vec3q{}},
                         std::nullopt, PiecePath::fast};
  a.pieces = {touching, tangent, empty};
  a.geometry = CellGeometry{{sqrt2_point(), sqrt2_point()}, {"-1.5", "0", "2"}, {"1.25", "3", "4.000001"}};
  g.cells[{0, 1, 2, 3}] = a;
  Cell b;
  b.witness = Vec3q{1, 2, 3};
  b.components = 1;
  b.pieces = {PieceCertificate{"+++-", CellStatus::interior, Vec3q{1, 2, 3}, std::nullopt, {}, std::nullopt, std::nullopt}};
  g.cells[{0, 1, 2, 4}] = b;
  Link link;
  link.status = CellStatus::empty;
  link.pieces = {PieceCertificate{"+-+-+", CellStatus::empty, std::nullopt, std::nullopt,
                                  {Vec3q{1, 0, 0}, Vec3q{-1, 0, 0}, Vec3q{}, Vec3q{}, Vec3q{}}, std::nullopt, PiecePath::fast}};
  g.links[make_link_key({0, 1, 2, 3}, {0, 1, 2, 4})] = link;
  update_counts(g);
  return g;
}

SwitchingGraph read_text(const std::string& text) {
  std::istringstream in(text);
  return read_switching_graph(in, "g.json");
}

void expect_rejected(const std::string& text, const std::string& fragment) {
  try {
    read_text(text);
    ADD_FAILURE() << "accepted: " << text.substr(0, 300);
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find(fragment), std::string::npos) << "message: " << what << "\nexpected: " << fragment;
  }
}

std::string mutated(const std::function<void(json&)>& change) {
  json doc = json::parse(switching_graph_json(certified_graph()));
  change(doc);
  return doc.dump();
}

}  // namespace

TEST(GraphJsonCertificates, RoundTripIsExact) {
  SwitchingGraph g = certified_graph();
  EXPECT_EQ(read_text(switching_graph_json(g)), g);
}

TEST(GraphJsonCertificates, WrittenAsDocumented) {
  json doc = json::parse(switching_graph_json(certified_graph()));
  const json& piece = doc["cells"][0]["pieces"][1];
  EXPECT_EQ(piece["sides"], "+-+-");
  EXPECT_EQ(piece["tangency"], json::array({1, 3}));
  EXPECT_EQ(piece["algebraic_point"]["polynomial"], json::array({"-2", "0", "1"}));
  EXPECT_EQ(piece["algebraic_point"]["upper"], "3/2");
  EXPECT_EQ(piece["algebraic_point"]["numerators"][1], json::array({"-6"}));
  EXPECT_FALSE(piece.contains("point"));
  EXPECT_FALSE(piece.contains("dual"));
  EXPECT_EQ(doc["cells"][0]["pieces"][0]["dual"][1], json::array({"0", "0", "-1"}));
  EXPECT_EQ(doc["cells"][0]["geometry"]["box_max"], json::array({"1.25", "3", "4.000001"}));
  EXPECT_EQ(doc["cells"][0]["geometry"]["vertices"].size(), 2u);
  // An empty path leaves its key out; a cell without geometry has no geometry key.
  EXPECT_FALSE(doc["cells"][1]["pieces"][0].contains("path"));
  EXPECT_FALSE(doc["cells"][1].contains("geometry"));
  EXPECT_EQ(doc["links"][0]["pieces"][0]["sides"], "+-+-+");
}

TEST(GraphJsonCertificates, FilesWithoutCertificatesKeepTheirBytes) {
  // The exact text of a graph without certificates, as written before the certificate keys existed.
  SwitchingGraph g;
  g.object = {"a.off", 4, "00000000000000ff"};
  g.mu = Rational(1, 5);
  g.method.name = "sampling";
  g.combos = {{0, 1, 2, 3}};
  g.cells[{0, 1, 2, 3}].witness = Vec3q{Rational(1, 2), 0, -1};
  update_counts(g);
  g.timing = {{"total", 0.5}};
  EXPECT_EQ(switching_graph_json(g),
            "{\n"
            "  \"cells\": [\n"
            "    {\"components\":null,\"faces\":[0,1,2,3],\"status\":\"interior\",\"witness\":[\"1/2\",\"0\",\"-1\"]}\n"
            "  ],\n"
            "  \"combos\": [\n"
            "    [0,1,2,3]\n"
            "  ],\n"
            "  \"format\": \"regrasp-switching-graph/1\",\n"
            "  \"links\": [],\n"
            "  \"method\": {\n"
            "    \"name\": \"sampling\",\n"
            "    \"parameters\": {}\n"
            "  },\n"
            "  \"mu\": \"1/5\",\n"
            "  \"object\": {\n"
            "    \"faces\": 4,\n"
            "    \"hash\": \"00000000000000ff\",\n"
            "    \"path\": \"a.off\"\n"
            "  },\n"
            "  \"stats\": {\n"
            "    \"cells\": 1,\n"
            "    \"cells_empty\": 0,\n"
            "    \"cells_interior\": 1,\n"
            "    \"cells_touching\": 0,\n"
            "    \"combos\": 1,\n"
            "    \"links\": 0,\n"
            "    \"links_empty\": 0,\n"
            "    \"links_interior\": 0,\n"
            "    \"links_touching\": 0\n"
            "  },\n"
            "  \"timing\": {\n"
            "    \"total\": 0.5\n"
            "  }\n"
            "}\n");
}

TEST(GraphJsonCertificatesRejects, Sides) {
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][0]["sides"] = "++-"; }),
                  "cells[0].pieces[0].sides: '++-' is not 4 signs");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][0]["sides"] = "++-0"; }), "is not 4 signs");
  expect_rejected(mutated([](json& d) { d["links"][0]["pieces"][0]["sides"] = "++--"; }),
                  "links[0].pieces[0].sides: '++--' is not 5 signs");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][2]["sides"] = "++--"; }),
                  "cells[0].pieces[2].sides: the piece ++-- appears twice");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][0].erase("sides"); }),
                  "cells[0].pieces[0]: missing key 'sides'");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][0].erase("status"); }), "missing key 'status'");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"] = json::array(); }),
                  "cells[0].pieces: an empty list is written as no key");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][0] = "++--"; }),
                  "cells[0].pieces[0]: expected an object");
}

TEST(GraphJsonCertificatesRejects, PointsDualsAndTangencies) {
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][0]["point"] = nullptr; }),
                  "cells[0].pieces[0].point: expected an array");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][0]["point"][2] = "1/0"; }),
                  "cells[0].pieces[0].point[2]: '1/0' is not an exact rational");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][0]["dual"].erase(3); }),
                  "cells[0].pieces[0].dual: expected one vector per face (4)");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][0]["dual"][1][0] = 0; }),
                  "cells[0].pieces[0].dual[1][0]: expected a string");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][1]["tangency"][1] = 4; }),
                  "cells[0].pieces[1].tangency[1]: factor 4 out of range");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][1]["tangency"] = json::array({2, 2}); }),
                  "tangency: the two factors must differ");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][1]["tangency"] = json::array({2}); }),
                  "tangency: expected two factor indices");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][1]["path"] = "slow"; }),
                  "cells[0].pieces[1].path: unknown path 'slow'");
}

TEST(GraphJsonCertificatesRejects, AlgebraicPoints) {
  const std::string at = "cells[0].pieces[1].algebraic_point";
  for (const char* key : {"polynomial", "lower", "upper", "numerators", "denominator", "decimals"}) {
    SCOPED_TRACE(key);
    expect_rejected(mutated([key](json& d) { d["cells"][0]["pieces"][1]["algebraic_point"].erase(key); }),
                    at + ": missing key '" + key + "'");
  }
  for (const char* bad : {"1.0", "+2", "2/1", "", "-", "0x3", "1e3"}) {
    SCOPED_TRACE(bad);
    expect_rejected(mutated([bad](json& d) { d["cells"][0]["pieces"][1]["algebraic_point"]["polynomial"][1] = bad; }),
                    at + ".polynomial[1]: '" + bad + "' is not a decimal integer");
  }
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][1]["algebraic_point"]["polynomial"][0] = -2; }),
                  at + ".polynomial[0]: expected a string");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][1]["algebraic_point"]["polynomial"][2] = "0"; }),
                  at + ".polynomial: expected degree at least 1");
  expect_rejected(
      mutated([](json& d) { d["cells"][0]["pieces"][1]["algebraic_point"]["polynomial"] = json::array({"5"}); }),
      at + ".polynomial: expected degree at least 1");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][1]["algebraic_point"]["lower"] = "x"; }),
                  at + ".lower: 'x' is not an exact rational");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][1]["algebraic_point"]["numerators"].erase(0); }),
                  at + ".numerators: expected three polynomials");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][1]["algebraic_point"]["numerators"][2][0] = "a"; }),
                  at + ".numerators[2][0]: 'a' is not a decimal integer");
  expect_rejected(
      mutated([](json& d) { d["cells"][0]["pieces"][1]["algebraic_point"]["denominator"] = json::array(); }),
      at + ".denominator: expected at least one coefficient");
  expect_rejected(mutated([](json& d) { d["cells"][0]["pieces"][1]["algebraic_point"]["decimals"][0] = "about 1"; }),
                  at + ".decimals[0]: 'about 1' is not a decimal number");
}

TEST(GraphJsonCertificatesRejects, Geometry) {
  expect_rejected(mutated([](json& d) { d["cells"][0]["geometry"] = json::array(); }),
                  "cells[0].geometry: expected an object");
  expect_rejected(mutated([](json& d) { d["cells"][0]["geometry"].erase("vertices"); }),
                  "cells[0].geometry: missing key 'vertices'");
  expect_rejected(mutated([](json& d) { d["cells"][0]["geometry"]["vertices"][1]["upper"] = 2; }),
                  "cells[0].geometry.vertices[1].upper: expected a string");
  expect_rejected(mutated([](json& d) { d["cells"][0]["geometry"]["box_min"].erase(2); }),
                  "cells[0].geometry.box_min: expected three decimal strings");
  expect_rejected(mutated([](json& d) { d["cells"][0]["geometry"]["box_max"][1] = "3.0.0"; }),
                  "cells[0].geometry.box_max[1]: '3.0.0' is not a decimal number");
}
