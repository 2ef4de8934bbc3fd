// Exact convex hulls, exact rigid motions and the bundled objects, checked against facts known
// independently: analytic solids, orthogonality, invariance of hulls and volumes under motions.
#include "core/bundled_objects.h"
#include "core/convex_hull.h"
#include "core/errors.h"
#include "core/make_polyhedron.h"
#include "core/object_properties.h"
#include "core/precondition.h"
#include "core/random_polyhedron.h"
#include "core/read_polyhedron.h"
#include "core/rigid_motion.h"
#include "core/volume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>

namespace regrasp {
namespace {

const Matrix3q identity{Vec3q{1, 0, 0}, Vec3q{0, 1, 0}, Vec3q{0, 0, 1}};

// Every vertex of p on the inner side of, or on, every face plane; computed here, not by the library.
bool every_vertex_inside_every_face_plane(const Polyhedron& p) {
  for (std::size_t f = 0; f < p.faces.size(); ++f)
    for (const Vec3q& v : p.vertices)
      if (dot(v - face_vertex(p, f, 0), p.faces[f].normal) < 0) return false;
  return true;
}

// The faces as sets of vertex coordinates (independent of vertex numbering and face order).
std::set<std::set<std::vector<Rational>>> face_point_sets(const Polyhedron& p) {
  std::set<std::set<std::vector<Rational>>> faces;
  for (const Face& face : p.faces) {
    std::set<std::vector<Rational>> points;
    for (std::size_t v : face.vertices) points.insert({p.vertices[v].x, p.vertices[v].y, p.vertices[v].z});
    faces.insert(points);
  }
  return faces;
}

long euler_characteristic(const Polyhedron& p) {
  return static_cast<long>(p.vertices.size()) - static_cast<long>(edge_count(p)) +
         static_cast<long>(p.faces.size());
}

bool is_primitive_integer(const Vec3q& n) {
  if (n.x.get_den() != 1 || n.y.get_den() != 1 || n.z.get_den() != 1) return false;
  Integer g;
  mpz_gcd(g.get_mpz_t(), n.x.get_num_mpz_t(), n.y.get_num_mpz_t());
  mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), n.z.get_num_mpz_t());
  return g == 1;
}

// --- rigid motions --------------------------------------------------------------------------

TEST(QuaternionRotation, QuarterTurnAboutXIsKnown) {
  // q = 1 + i is a rotation by 90 degrees about the x-axis: y -> z, z -> -y.
  const Matrix3q r = quaternion_rotation(1, 1, 0, 0);
  EXPECT_EQ(r, (Matrix3q{Vec3q{1, 0, 0}, Vec3q{0, 0, -1}, Vec3q{0, 1, 0}}));
}

TEST(QuaternionRotation, ThirdTurnAboutTheDiagonalPermutesTheAxes) {
  // q = 1 + i + j + k turns by 120 degrees about (1,1,1): x -> y -> z -> x.
  const Matrix3q r = quaternion_rotation(1, 1, 1, 1);
  EXPECT_EQ((r * Vec3q{1, 0, 0}), (Vec3q{0, 1, 0}));
  EXPECT_EQ((r * Vec3q{0, 1, 0}), (Vec3q{0, 0, 1}));
}

TEST(QuaternionRotation, RandomQuaternionsGiveExactRotations) {
  std::mt19937_64 engine(7);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE(trial);
    const Matrix3q r = random_rotation(engine, 50);
    EXPECT_EQ(r * transpose(r), identity);
    EXPECT_EQ(determinant(r), 1);
  }
}

TEST(QuaternionRotation, ZeroQuaternionIsRefused) {
  EXPECT_THROW(quaternion_rotation(0, 0, 0, 0), PreconditionError);
}

// --- convex hulls ---------------------------------------------------------------------------

TEST(ConvexHull, CubeCornersWithPointsOnFacesEdgesAndInsideGiveTheCube) {
  std::vector<Vec3q> points = {{1, 1, 1}, {1, 0, 0}, {0, 1, 2}, {1, 2, 0}};  // inside, on faces, on an edge
  for (int i = 0; i < 8; ++i) points.push_back({Rational(2 * (i & 1)), Rational(2 * (i >> 1 & 1)), Rational(2 * (i >> 2))});
  points.push_back({2, 2, 2});  // a repeat
  const Polyhedron cube = convex_hull_polyhedron(points);
  ASSERT_EQ(cube.faces.size(), 6u);
  ASSERT_EQ(cube.vertices.size(), 8u);
  for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(cube.vertices[k], points[4 + k]);  // first-occurrence order
  std::set<std::vector<Rational>> normals;
  for (const Face& f : cube.faces) {
    EXPECT_EQ(f.vertices.size(), 4u);
    normals.insert({f.normal.x, f.normal.y, f.normal.z});
  }
  EXPECT_EQ(normals, (std::set<std::vector<Rational>>{
                         {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}));
  EXPECT_EQ(volume(cube), 8);
}

TEST(ConvexHull, RationalCoordinatesStayExact) {
  // A tetrahedron with vertices at thirds and sevenths: the hull returns them unchanged.
  const std::vector<Vec3q> points = {{Rational(1, 3), 0, 0}, {0, Rational(1, 7), 0}, {0, 0, Rational(2, 3)}, {0, 0, 0}};
  const Polyhedron t = convex_hull_polyhedron(points);
  EXPECT_EQ(t.vertices, points);
  EXPECT_EQ(volume(t), Rational(1, 3) * Rational(1, 7) * Rational(2, 3) / 6);
}

TEST(ConvexHull, FlatOrTooFewPointsAreInputErrors) {
  EXPECT_THROW(convex_hull_polyhedron({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), InputError);
  EXPECT_THROW(convex_hull_polyhedron({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {5, 7, 0}}), InputError);
  EXPECT_THROW(convex_hull_polyhedron({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}), InputError);
}

TEST(ConvexHull, RandomHullsHoldEveryInputPointAndAreSpheres) {
  for (unsigned seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937_64 engine(seed);
    // A coarse radius makes coplanar hull triangles common, so merged polygons get exercised.
    const std::vector<Vec3q> points = random_shell_points(engine, 40, 6);
    const Polyhedron hull = convex_hull_polyhedron(points);
    EXPECT_EQ(euler_characteristic(hull), 2);
    EXPECT_TRUE(every_vertex_inside_every_face_plane(hull));
    for (const Vec3q& p : points)
      for (std::size_t f = 0; f < hull.faces.size(); ++f)
        EXPECT_GE(dot(p - face_vertex(hull, f, 0), hull.faces[f].normal), 0);
    for (const Vec3q& v : hull.vertices) EXPECT_NE(std::find(points.begin(), points.end(), v), points.end());
  }
}

TEST(ConvexHull, CommutesWithRigidMotions) {
  std::mt19937_64 engine(11);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(trial);
    const std::vector<Vec3q> points = random_shell_points(engine, 30, 8);
    const RigidMotion motion = random_rigid_motion(engine);
    std::vector<Vec3q> moved_points;
    for (const Vec3q& p : points) moved_points.push_back(apply(motion, p));
    EXPECT_EQ(face_point_sets(convex_hull_polyhedron(moved_points)),
              face_point_sets(moved(convex_hull_polyhedron(points), motion)));
  }
}

TEST(RandomConvexPolyhedron, SameSeedSameObject) {
  EXPECT_EQ(random_convex_polyhedron(5, 30).vertices, random_convex_polyhedron(5, 30).vertices);
  EXPECT_NE(random_convex_polyhedron(5, 30).vertices, random_convex_polyhedron(6, 30).vertices);
}

TEST(RandomConvexPolyhedron, UniformIntegerCoversItsRangeOnly) {
  std::mt19937_64 engine(3);
  std::set<std::int64_t> seen;
  for (int i = 0; i < 2000; ++i) seen.insert(uniform_integer(engine, -3, 4));
  EXPECT_EQ(seen, (std::set<std::int64_t>{-3, -2, -1, 0, 1, 2, 3, 4}));
}

// --- moving polyhedra -----------------------------------------------------------------------

void expect_moved_consistently(const Polyhedron& p, const RigidMotion& motion) {
  const Polyhedron q = moved(p, motion);
  ASSERT_EQ(q.faces.size(), p.faces.size());
  EXPECT_EQ(volume(q), volume(p));
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    SCOPED_TRACE(f);
    const Vec3q rotated = motion.rotation * p.faces[f].normal;
    EXPECT_EQ(cross(q.faces[f].normal, rotated), (Vec3q{0, 0, 0}));
    EXPECT_GT(dot(q.faces[f].normal, rotated), 0);
    EXPECT_TRUE(is_primitive_integer(q.faces[f].normal));
    EXPECT_EQ(q.faces[f].source_facets, p.faces[f].source_facets);
  }
}

TEST(MovedPolyhedron, KeepsFacesVolumeAndRotatesNormals) {
  std::mt19937_64 engine(13);
  for (const auto& object : objects::bundled_objects()) {
    if (object.polyhedron.faces.size() > 100) continue;  // the large hulls add time, not coverage
    SCOPED_TRACE(object.file);
    expect_moved_consistently(object.polyhedron, random_rigid_motion(engine));
  }
}

// --- bundled objects ------------------------------------------------------------------------

// The face count a file name promises: the number after its last '-' (paper-c-40.off -> 40), if any.
std::optional<std::size_t> promised_faces(const std::string& file) {
  const std::size_t dash = file.rfind('-'), dot = file.rfind('.');
  if (dash == std::string::npos || dash + 1 >= dot || !std::isdigit(static_cast<unsigned char>(file[dash + 1])))
    return std::nullopt;
  return std::stoul(file.substr(dash + 1, dot - dash - 1));
}

TEST(BundledObjects, AreClosedSpheresWithTheNamedFaceCountsAndClaimedConvexity) {
  for (const auto& object : objects::bundled_objects()) {
    SCOPED_TRACE(object.file);
    const Polyhedron& p = object.polyhedron;
    if (auto faces = promised_faces(object.file)) {
      EXPECT_EQ(p.faces.size(), *faces);
    }
    EXPECT_EQ(euler_characteristic(p), 2);
    EXPECT_EQ(every_vertex_inside_every_face_plane(p), object.convex);
    EXPECT_EQ(is_convex(p), object.convex);
    EXPECT_GT(volume(p), 0);
  }
}

TEST(BundledObjects, TheSetCoversWhatTheIssueAsks) {
  std::size_t non_convex = 0, with_polygons = 0, largest = 0;
  std::set<std::size_t> paper_faces;
  for (const auto& object : objects::bundled_objects()) {
    non_convex += !object.convex;
    with_polygons += std::any_of(object.polyhedron.faces.begin(), object.polyhedron.faces.end(),
                                 [](const Face& f) { return f.vertices.size() > 3; });
    largest = std::max(largest, object.polyhedron.faces.size());
    if (object.file.starts_with("paper-")) paper_faces.insert(object.polyhedron.faces.size());
  }
  EXPECT_EQ(paper_faces, (std::set<std::size_t>{14, 24, 40, 42}));
  EXPECT_GE(non_convex, 2u);
  EXPECT_GE(with_polygons, 2u);
  EXPECT_GE(largest, 150u);
}

// A convex object is the hull of its own vertices, face for face; a non-convex one is not.
TEST(BundledObjects, ConvexOnesAreTheHullsOfTheirVertices) {
  for (const auto& object : objects::bundled_objects()) {
    SCOPED_TRACE(object.file);
    const bool is_own_hull =
        face_point_sets(convex_hull_polyhedron(object.polyhedron.vertices)) == face_point_sets(object.polyhedron);
    EXPECT_EQ(is_own_hull, object.convex);
  }
}

// The claim of the README: no two edge-adjacent faces are coplanar, so merging changes nothing.
TEST(BundledObjects, MergingCoplanarFacetsLeavesThemUnchanged) {
  for (const auto& object : objects::bundled_objects()) {
    SCOPED_TRACE(object.file);
    std::vector<std::vector<std::size_t>> facets;
    for (const Face& f : object.polyhedron.faces) facets.push_back(f.vertices);
    EXPECT_EQ(make_polyhedron(object.polyhedron.vertices, facets, object.file, {.merge_coplanar = true}).faces.size(),
              object.polyhedron.faces.size());
  }
}

const std::filesystem::path objects_directory = std::filesystem::path(REGRASP_SOURCE_DIR) / "data" / "objects";

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(BundledObjects, CommittedFilesAreExactlyWhatTheGeneratorWrites) {
  const auto objects = objects::bundled_objects();
  std::set<std::string> generated;
  for (const auto& object : objects) {
    SCOPED_TRACE(object.file);
    generated.insert(object.file);
    EXPECT_EQ(file_text(objects_directory / object.file), objects::off_text(object.polyhedron));
  }
  EXPECT_EQ(file_text(objects_directory / "README.md"), objects::readme_text(objects));
  std::set<std::string> committed;
  for (const auto& entry : std::filesystem::directory_iterator(objects_directory))
    if (entry.path().extension() == ".off") committed.insert(entry.path().filename().string());
  EXPECT_EQ(committed, generated);  // no stale object left behind
}

TEST(BundledObjects, FilesLoadAsTheObjectsTheyWereWrittenFrom) {
  for (const auto& object : objects::bundled_objects()) {
    SCOPED_TRACE(object.file);
    const Polyhedron loaded = read_polyhedron((objects_directory / object.file).string());
    EXPECT_EQ(loaded.vertices, object.polyhedron.vertices);
    ASSERT_EQ(loaded.faces.size(), object.polyhedron.faces.size());
    for (std::size_t f = 0; f < loaded.faces.size(); ++f) {
      EXPECT_EQ(loaded.faces[f].vertices, object.polyhedron.faces[f].vertices);
      EXPECT_EQ(loaded.faces[f].normal, object.polyhedron.faces[f].normal);
    }
  }
}

// Analytic volumes: the cube (±1)^3 is 8; the tetrahedron cuts four corners of volume 4/3 from it;
// the truncated octahedron of edge sqrt 2 has volume 8 sqrt 2 a^3 = 32; the cuboctahedron of edge
// sqrt 2 has 5 sqrt 2 / 3 a^3 = 20/3; the octahedron |x|+|y|+|z| <= 1 has 4/3; the truncated
// tetrahedron of edge 2 sqrt 2 has 23 sqrt 2 / 12 a^3 = 184/3; the rhombic dodecahedron is the cube
// (±1)^3 with six pyramids of height 1 on its faces, 8 + 6 * 4/3 = 16.
TEST(BundledObjects, RegularSolidsHaveTheirAnalyticVolumes) {
  const std::map<std::string, Rational> expected = {{"cube.off", 8},
                                                    {"tetrahedron.off", Rational(8, 3)},
                                                    {"octahedron.off", Rational(4, 3)},
                                                    {"cuboctahedron.off", Rational(20, 3)},
                                                    {"truncated-tetrahedron.off", Rational(184, 3)},
                                                    {"truncated-octahedron.off", 32},
                                                    {"rhombic-dodecahedron.off", 16}};
  std::size_t checked = 0;
  for (const auto& object : objects::bundled_objects()) {
    if (auto it = expected.find(object.file); it != expected.end()) {
      SCOPED_TRACE(object.file);
      EXPECT_EQ(volume(object.polyhedron), it->second);
      ++checked;
    }
  }
  EXPECT_EQ(checked, expected.size());
}

}  // namespace
}  // namespace regrasp
