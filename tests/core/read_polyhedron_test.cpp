// Reading the valid files of tests/data/valid (known counts and exact coordinates, the same cube in
// every format), exact OFF output read back unchanged, and the geometry hash.
#include "core/geometry_hash.h"
#include "core/read_polyhedron.h"
#include "core/write_off.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace regrasp {
namespace {

const std::string valid = REGRASP_SOURCE_DIR "/tests/data/valid/";

struct KnownObject {
  const char* file;
  std::size_t vertices, faces, merged_faces;
};
const KnownObject known_objects[] = {
    {"cube.off", 8, 6, 6},           {"cube.obj", 8, 6, 6},         {"cube_triangles.stl", 8, 12, 6},
    {"cube_binary.stl", 8, 12, 6},   {"tetra_exact.off", 4, 4, 4},  {"tetra_binary.stl", 4, 4, 4},
    {"l_prism.off", 16, 14, 14},
};

TEST(ReadPolyhedron, KnownCounts) {
  for (const KnownObject& o : known_objects) {
    SCOPED_TRACE(o.file);
    Polyhedron p = read_polyhedron(valid + o.file);
    EXPECT_EQ(p.vertices.size(), o.vertices);
    EXPECT_EQ(p.faces.size(), o.faces);
    EXPECT_EQ(read_polyhedron(valid + o.file, {.merge_coplanar = true}).faces.size(), o.merged_faces);
  }
}

TEST(ReadPolyhedron, DecimalTextIsExact) {
  Polyhedron p = read_polyhedron(valid + "tetra_exact.off");
  EXPECT_EQ(p.vertices[1], (Vec3q{Rational(1, 3), 0, 0}));
  EXPECT_EQ(p.vertices[2], (Vec3q{0, Rational(1, 10), 0}));
  EXPECT_EQ(p.vertices[3], (Vec3q{Rational(-1, 4), Rational(-1, 4), 10}));
}

TEST(ReadPolyhedron, BinaryStlFloatsAreExact) {
  // The float nearest 0.1 is 13421773 / 2^27; the header begins with "solid" but the file is binary.
  Polyhedron p = read_polyhedron(valid + "tetra_binary.stl");
  const Rational tenth_f(13421773, 134217728);
  EXPECT_EQ(p.vertices[1], (Vec3q{0, tenth_f, 0}));  // welded in order of first appearance: 0, 2, 1, 3
  EXPECT_EQ(p.vertices[2], (Vec3q{tenth_f, 0, 0}));
  EXPECT_EQ(p.faces[3].normal, (Vec3q{-1, -1, -1}));
}

TEST(ReadPolyhedron, EveryCubeFileIsTheSameCube) {
  const Polyhedron off = read_polyhedron(valid + "cube.off");
  const Polyhedron obj = read_polyhedron(valid + "cube.obj");
  EXPECT_EQ(obj.vertices, off.vertices);
  for (std::size_t f = 0; f < 6; ++f) EXPECT_EQ(obj.faces[f].vertices, off.faces[f].vertices);
  for (const char* stl : {"cube_triangles.stl", "cube_binary.stl"}) {
    SCOPED_TRACE(stl);
    const Polyhedron merged = read_polyhedron(valid + stl, {.merge_coplanar = true});
    for (std::size_t f = 0; f < 6; ++f) {
      EXPECT_EQ(merged.faces[f].normal, off.faces[f].normal);
      EXPECT_EQ(merged.faces[f].source_facets, (std::vector<std::size_t>{2 * f, 2 * f + 1}));
      std::vector<Vec3q> expected, got;
      for (std::size_t v : off.faces[f].vertices) expected.push_back(off.vertices[v]);
      for (std::size_t v : merged.faces[f].vertices) got.push_back(merged.vertices[v]);
      std::sort(expected.begin(), expected.end(), [](auto& a, auto& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
      std::sort(got.begin(), got.end(), [](auto& a, auto& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
      EXPECT_EQ(got, expected);
    }
  }
}

TEST(WriteOff, NumbersAreExactText) {
  EXPECT_EQ(exact_off_number(Rational(3)), "3");
  EXPECT_EQ(exact_off_number(Rational(0)), "0");
  EXPECT_EQ(exact_off_number(Rational(-1, 8)), "-0.125");
  EXPECT_EQ(exact_off_number(Rational(1, 10)), "0.1");
  EXPECT_EQ(exact_off_number(Rational(-7, 20)), "-0.35");
  EXPECT_EQ(exact_off_number(Rational(5, 2)), "2.5");
  EXPECT_EQ(exact_off_number(Rational(1, 1024)), "0.0009765625");
  EXPECT_EQ(exact_off_number(Rational(1, 3)), "1/3");
  EXPECT_EQ(exact_off_number(Rational(-5, 6)), "-5/6");
}

Polyhedron round_trip(const Polyhedron& p) {
  // One file per process: ctest runs tests in parallel (and other checkouts may run at once).
  const std::string path = testing::TempDir() + "/regrasp_round_trip_" + std::to_string(::getpid()) + ".off";
  {
    std::ofstream out(path);
    write_off(out, p);
  }
  return read_polyhedron(path);
}

TEST(WriteOff, ReadBackUnchanged) {
  for (const KnownObject& o : known_objects)
    for (bool merge : {false, true}) {
      SCOPED_TRACE(std::string(o.file) + (merge ? " merged" : ""));
      const Polyhedron p = read_polyhedron(valid + o.file, {.merge_coplanar = merge});
      const Polyhedron q = round_trip(p);
      EXPECT_EQ(q.vertices, p.vertices);
      ASSERT_EQ(q.faces.size(), p.faces.size());
      for (std::size_t f = 0; f < p.faces.size(); ++f) {
        EXPECT_EQ(q.faces[f].vertices, p.faces[f].vertices);
        EXPECT_EQ(q.faces[f].normal, p.faces[f].normal);
      }
      EXPECT_EQ(geometry_hash(q), geometry_hash(p));
    }
}

TEST(GeometryHash, Fnv1aTestVectors) {
  // Published FNV-1a 64-bit values.
  EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a_64("foobar"), 0x85944171f73967e8ull);
}

TEST(GeometryHash, CanonicalTextOfTheParsedGeometry) {
  const Polyhedron p = read_polyhedron(valid + "tetra_exact.off");
  EXPECT_EQ(canonical_geometry_text(p),
            "v 0 0 0\nv 1/3 0 0\nv 0 1/10 0\nv -1/4 -1/4 10\nf 0 2 1\nf 0 1 3\nf 0 3 2\nf 1 2 3\n");
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a_64(canonical_geometry_text(p))));
  EXPECT_EQ(geometry_hash(p), hex);
  EXPECT_EQ(geometry_hash(read_polyhedron(valid + "cube.off")), geometry_hash(read_polyhedron(valid + "cube.obj")));
  EXPECT_NE(geometry_hash(read_polyhedron(valid + "cube.off")),
            geometry_hash(read_polyhedron(valid + "cube_binary.stl", {.merge_coplanar = true})));
}

}  // namespace
}  // namespace regrasp
