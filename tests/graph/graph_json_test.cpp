// The regrasp-switching-graph/1 JSON: exact round trips, deterministic bytes, and a clear InputError
// for every kind of malformed or mismatched document.
#include "core/errors.h"
#include "core/precondition.h"
#include "graph/graph_json.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <functional>
#include <sstream>

using namespace regrasp;
using nlohmann::json;

namespace {

Cell make_cell(CellStatus status, std::optional<Vec3q> witness, std::optional<std::size_t> components) {
  Cell c;
  c.status = status;
  c.witness = std::move(witness);
  c.components = components;
  return c;
}

Link make_link(CellStatus status, std::optional<Vec3q> witness) {
  Link l;
  l.status = status;
  l.witness = std::move(witness);
  return l;
}

SwitchingGraph example_graph() {
  SwitchingGraph g;
  g.object = {"data/objects/thing.off", 9, "sha256:0123abcd"};
  g.mu = Rational(1, 5);
  g.method.name = "sampling";
  g.method.parameters = {{"samples", std::uint64_t{20000}},
                         {"seed", std::uint64_t{18446744073709551615u}},
                         {"region", std::string("paper")},
                         {"region_min", std::vector<std::string>{"-3/2", "0", "7"}}};
  g.combos = {{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 1, 3, 8}, {5, 6, 7, 8}};
  g.cells[{0, 1, 2, 3}] = make_cell(CellStatus::interior, Vec3q{Rational(1, 3), Rational(-2), Rational(5, 7)}, 1);
  g.cells[{0, 1, 2, 4}] = make_cell(CellStatus::interior, Vec3q{Rational(-1, 1024), 0, Rational(3, 2)}, std::nullopt);
  g.cells[{5, 6, 7, 8}] = make_cell(CellStatus::touching, Vec3q{1, 1, 1}, 2);
  g.cells[{0, 1, 3, 8}] = make_cell(CellStatus::empty, std::nullopt, 0);
  g.links[make_link_key({0, 1, 2, 4}, {0, 1, 2, 3})] = make_link(CellStatus::interior, Vec3q{Rational(1, 4), 0, 0});
  g.links[make_link_key({0, 1, 2, 3}, {0, 1, 3, 8})] = make_link(CellStatus::empty, std::nullopt);
  g.stats["samples"] = 20000;
  update_counts(g);
  g.timing = {{"sampling", 0.0123456789}, {"total", 1.5}};
  return g;
}

SwitchingGraph read_text(const std::string& text, const ObjectInfo* expected = nullptr) {
  std::istringstream in(text);
  return read_switching_graph(in, "g.json", expected);
}

// Reading `text` throws an InputError naming the file and containing `fragment`.
void expect_rejected(const std::string& text, const std::string& fragment, const ObjectInfo* expected = nullptr) {
  try {
    read_text(text, expected);
    ADD_FAILURE() << "accepted: " << text.substr(0, 200);
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_EQ(what.rfind("g.json: ", 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << "message: " << what << "\nexpected: " << fragment;
  }
}

// The example document with one change made to its parsed form.
std::string mutated(const std::function<void(json&)>& change) {
  json doc = json::parse(switching_graph_json(example_graph()));
  change(doc);
  return doc.dump();
}

}  // namespace

TEST(GraphJson, RoundTripIsExact) {
  SwitchingGraph g = example_graph();
  EXPECT_EQ(read_text(switching_graph_json(g)), g);
}

TEST(GraphJson, EmptyGraphRoundTrips) {
  SwitchingGraph g;
  g.object = {"x.off", 4, "h"};
  g.mu = Rational(1, 5);
  g.method.name = "exact";
  update_counts(g);
  EXPECT_EQ(read_text(switching_graph_json(g)), g);
}

TEST(GraphJson, RationalsAreWrittenAsLowestTermsStrings) {
  std::string text = switching_graph_json(example_graph());
  EXPECT_NE(text.find("\"mu\": \"1/5\""), std::string::npos);
  EXPECT_NE(text.find("\"witness\":[\"1/3\",\"-2\",\"5/7\"]"), std::string::npos) << text;
  EXPECT_NE(text.find("\"format\": \"regrasp-switching-graph/1\""), std::string::npos);
}

TEST(GraphJson, BytesDependOnlyOnContent) {
  // The same graph assembled in another order writes the same bytes.
  SwitchingGraph a = example_graph();
  SwitchingGraph b;
  b.timing = a.timing;
  b.stats = a.stats;
  for (auto it = a.links.rbegin(); it != a.links.rend(); ++it) b.links.insert(*it);
  for (auto it = a.cells.rbegin(); it != a.cells.rend(); ++it) b.cells.insert(*it);
  b.combos = a.combos;
  for (auto it = a.method.parameters.rbegin(); it != a.method.parameters.rend(); ++it)
    b.method.parameters.insert(*it);
  b.method.name = a.method.name;
  b.mu = a.mu;
  b.object = a.object;
  EXPECT_EQ(switching_graph_json(a), switching_graph_json(b));
}

TEST(GraphJson, TopLevelKeysAreSortedAndOneCellPerLine) {
  std::string text = switching_graph_json(example_graph());
  std::vector<std::string> keys;
  std::istringstream lines(text);
  std::size_t cell_lines = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  \"", 0) == 0) keys.push_back(line.substr(3, line.find('"', 3) - 3));
    if (line.rfind("    {\"components\"", 0) == 0) ++cell_lines;
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"cells", "combos", "format", "links", "method", "mu", "object", "stats",
                                            "timing"}));
  EXPECT_EQ(cell_lines, 4u);
}

// The layout of papers/switching-graph-format.md, printed here independently from a parsed document:
// top-level keys one per line, each member of a second-level object or array on a line of its own,
// compact. The writer, which never holds the document, must produce exactly these bytes.
std::string documented_layout(const nlohmann::json& doc) {
  auto compact = [](const nlohmann::json& j) { return j.dump(); };
  std::string out = "{\n";
  std::size_t k = 0;
  for (auto it = doc.begin(); it != doc.end(); ++it, ++k) {
    out += "  " + compact(it.key()) + ": ";
    const nlohmann::json& v = it.value();
    if ((v.is_object() || v.is_array()) && !v.empty()) {
      out += v.is_object() ? "{\n" : "[\n";
      std::size_t i = 0;
      for (auto e = v.begin(); e != v.end(); ++e, ++i)
        out += "    " + (v.is_object() ? compact(e.key()) + ": " : std::string()) + compact(e.value()) +
               (i + 1 < v.size() ? ",\n" : "\n");
      out += v.is_object() ? "  }" : "  ]";
    } else {
      out += compact(v);
    }
    out += k + 1 < doc.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

TEST(GraphJson, StreamedBytesFollowTheDocumentedLayout) {
  SwitchingGraph empty = example_graph();
  empty.cells.clear();
  empty.links.clear();
  empty.combos.clear();
  update_counts(empty);
  for (const SwitchingGraph& g : {example_graph(), empty}) {
    std::ostringstream streamed;
    SwitchingGraphWriter writer(streamed);
    for (const auto& [combo, cell] : g.cells) writer.cell(combo, cell);
    writer.combos(g.combos);
    for (const auto& [key, link] : g.links) writer.link(key, link);
    writer.finish(g);
    EXPECT_EQ(streamed.str(), documented_layout(nlohmann::json::parse(streamed.str())));
    EXPECT_EQ(streamed.str(), switching_graph_json(g));
    EXPECT_EQ(read_text(streamed.str()), g);
  }
}

TEST(GraphJson, StreamedPartsMustComeInTheFormatsOrder) {
  const SwitchingGraph g = example_graph();
  std::ostringstream out;
  SwitchingGraphWriter writer(out);
  EXPECT_THROW(writer.link(g.links.begin()->first, g.links.begin()->second), PreconditionError);
  writer.combos(g.combos);
  EXPECT_THROW(writer.cell(g.cells.begin()->first, g.cells.begin()->second), PreconditionError);
  EXPECT_THROW(writer.combos(g.combos), PreconditionError);
  writer.finish(g);
  EXPECT_THROW(writer.finish(g), PreconditionError);
}

TEST(GraphJson, MatchingObjectIsAccepted) {
  ObjectInfo expected{"elsewhere/thing.off", 9, "sha256:0123abcd"};  // the path may differ
  EXPECT_EQ(read_text(switching_graph_json(example_graph()), &expected), example_graph());
}

TEST(GraphJsonRejects, AnotherObject) {
  std::string text = switching_graph_json(example_graph());
  ObjectInfo other_hash{"thing.off", 9, "sha256:ffff"};
  expect_rejected(text, "does not match", &other_hash);
  ObjectInfo other_faces{"thing.off", 10, "sha256:0123abcd"};
  expect_rejected(text, "object.faces", &other_faces);
}

TEST(GraphJsonRejects, MalformedJson) {
  std::string text = switching_graph_json(example_graph());
  expect_rejected(text.substr(0, text.size() / 2), "not valid JSON");
  expect_rejected("", "not valid JSON");
  expect_rejected("[1, 2", "not valid JSON");
  expect_rejected("[]", "expected a JSON object");
}

TEST(GraphJsonRejects, UnknownFormat) {
  expect_rejected(mutated([](json& d) { d["format"] = "regrasp-switching-graph/2"; }), "unknown format");
  expect_rejected(mutated([](json& d) { d["format"] = 1; }), "format: expected a string");
}

TEST(GraphJsonRejects, EveryMissingKey) {
  for (const char* key : {"format", "object", "mu", "method", "combos", "cells", "links", "stats", "timing"}) {
    SCOPED_TRACE(key);
    expect_rejected(mutated([key](json& d) { d.erase(key); }), std::string("missing key '") + key + "'");
  }
  for (const char* key : {"path", "faces", "hash"}) {
    SCOPED_TRACE(key);
    expect_rejected(mutated([key](json& d) { d["object"].erase(key); }), std::string("missing key '") + key + "'");
  }
  for (const char* key : {"faces", "status", "components", "witness"}) {
    SCOPED_TRACE(key);
    expect_rejected(mutated([key](json& d) { d["cells"][1].erase(key); }), "cells[1]: missing key");
  }
  for (const char* key : {"cells", "status", "witness"}) {
    SCOPED_TRACE(key);
    expect_rejected(mutated([key](json& d) { d["links"][0].erase(key); }), "links[0]: missing key");
  }
  expect_rejected(mutated([](json& d) { d["method"].erase("name"); }), "method: missing key 'name'");
  expect_rejected(mutated([](json& d) { d["method"].erase("parameters"); }), "missing key 'parameters'");
}

TEST(GraphJsonRejects, WrongTypes) {
  expect_rejected(mutated([](json& d) { d["mu"] = 0.2; }), "mu: expected a string");
  expect_rejected(mutated([](json& d) { d["object"]["faces"] = "9"; }), "object.faces: expected a non-negative");
  expect_rejected(mutated([](json& d) { d["object"] = "thing.off"; }), "object: expected an object");
  expect_rejected(mutated([](json& d) { d["combos"] = json::object(); }), "combos: expected an array");
  expect_rejected(mutated([](json& d) { d["cells"][0]["components"] = -1; }), "components: expected a non-negative");
  expect_rejected(mutated([](json& d) { d["cells"][0]["witness"] = json::array({"1", "2"}); }), "three rational");
  expect_rejected(mutated([](json& d) { d["cells"][0]["witness"][2] = 5; }), "witness[2]: expected a string");
  expect_rejected(mutated([](json& d) { d["stats"]["samples"] = 1.5; }), "stats.samples");
  expect_rejected(mutated([](json& d) { d["timing"]["total"] = "1 s"; }), "timing.total");
  expect_rejected(mutated([](json& d) { d["method"]["parameters"]["seed"] = -1; }), "method.parameters.seed");
  expect_rejected(mutated([](json& d) { d["cells"][0]["status"] = "inside"; }), "unknown status 'inside'");
  expect_rejected(mutated([](json& d) { d["links"][0]["cells"] = json::array({d["combos"][0]}); }), "two combos");
}

TEST(GraphJsonRejects, BadRationals) {
  for (const char* bad : {"1/0", "abc", "", "1/2/3", "0x10", "nan", "1,5"}) {
    SCOPED_TRACE(bad);
    expect_rejected(mutated([bad](json& d) { d["cells"][0]["witness"][1] = bad; }), "is not an exact rational");
    expect_rejected(mutated([bad](json& d) { d["mu"] = bad; }), "mu: ");
  }
  expect_rejected(mutated([](json& d) { d["mu"] = "0"; }), "mu: must be positive");
  expect_rejected(mutated([](json& d) { d["mu"] = "-1/5"; }), "mu: must be positive");
}

TEST(GraphJsonRejects, FaceIds) {
  expect_rejected(mutated([](json& d) { d["combos"][3][3] = 9; }), "face id 9 out of range");
  expect_rejected(mutated([](json& d) { d["combos"][0][0] = -1; }), "combos[0][0]: expected a non-negative");
  expect_rejected(mutated([](json& d) { d["combos"][3] = json::array({5, 7, 6, 8}); }), "strictly increasing");
  expect_rejected(mutated([](json& d) { d["combos"][3] = json::array({5, 6, 6, 8}); }), "strictly increasing");
  expect_rejected(mutated([](json& d) { d["combos"][3] = json::array({5, 6, 7}); }), "four face ids");
  expect_rejected(mutated([](json& d) { d["object"]["faces"] = 8; }), "out of range (the object has 8 faces)");
}

TEST(GraphJsonRejects, InconsistentStructure) {
  expect_rejected(mutated([](json& d) { std::swap(d["combos"][0], d["combos"][1]); }), "sorted and distinct");
  expect_rejected(mutated([](json& d) { d["combos"][1] = d["combos"][0]; }), "sorted and distinct");
  expect_rejected(mutated([](json& d) { d["cells"][0]["faces"] = json::array({1, 2, 3, 4}); }),
                  "not one of the combos");
  expect_rejected(mutated([](json& d) { d["cells"].push_back(d["cells"][0]); }), "appears twice");
  expect_rejected(mutated([](json& d) { d["links"].push_back(d["links"][0]); }), "appears twice");
  // 0123 and 5678 share no face; 0124 and 0138 share two.
  expect_rejected(mutated([](json& d) { d["links"][0]["cells"][1] = json::array({5, 6, 7, 8}); }),
                  "share exactly three faces");
  expect_rejected(mutated([](json& d) {
                    d["links"][0]["cells"] = json::array({json::array({0, 1, 2, 4}), json::array({0, 1, 3, 8})});
                  }),
                  "share exactly three faces");
  // 0123 and 1238 share three faces, but 1238 is not a cell (not even a combo).
  expect_rejected(mutated([](json& d) { d["links"][0]["cells"][1] = json::array({1, 2, 3, 8}); }),
                  "both ends must be cells");
  expect_rejected(mutated([](json& d) { d["stats"]["cells"] = 5; }), "stats.cells: 5 but the file lists 4");
}
