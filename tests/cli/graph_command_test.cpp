// The command-line contract of `regrasp graph`: a valid, object-matching file and a one-line summary;
// the same file for one and two threads; bad options and missing input exit non-zero with no file.
#include "core/geometry_hash.h"
#include "core/read_polyhedron.h"
#include "graph/graph_json.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace regrasp::testing {
namespace {

namespace fs = std::filesystem;

// The asymmetric octagonal bipyramid of sampling_builder_test, as OFF text (decimals are exact).
const char* const bipyramid_off = R"(OFF
10 16 0
1 0 0
0.8 0.6 0
0 1 0
-0.6 0.8 0
-1 0 0
-0.8 -0.6 0
0 -1 0
0.6 -0.8 0
0 0 1
0 0 -0.75
3 0 1 8
3 1 0 9
3 1 2 8
3 2 1 9
3 2 3 8
3 3 2 9
3 3 4 8
3 4 3 9
3 4 5 8
3 5 4 9
3 5 6 8
3 6 5 9
3 6 7 8
3 7 6 9
3 7 0 8
3 0 7 9
)";

class GraphCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch_directory("graph");
    object_ = (dir_ / "bipyramid.off").string();
    std::ofstream(object_) << bipyramid_off;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string output(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
  std::string object_;
};

TEST_F(GraphCommand, WritesAGraphOfThisObject) {
  std::string out = output("g.json");
  CommandResult r = run_regrasp("graph '" + object_ + "' --mu 1/5 --samples 5000 --seed 3 --quiet -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find(" combos, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" cells, "), std::string::npos) << r.out;
  Polyhedron p = read_polyhedron(object_);
  ObjectInfo expected{object_, p.faces.size(), geometry_hash(p)};
  SwitchingGraph g = read_switching_graph_file(out, &expected);
  EXPECT_EQ(g.method.name, "sampling");
  EXPECT_EQ(g.mu, Rational(1, 5));
  EXPECT_EQ(std::get<std::uint64_t>(g.method.parameters.at("samples")), 5000u);
  EXPECT_EQ(std::get<std::uint64_t>(g.method.parameters.at("seed")), 3u);
  EXPECT_EQ(std::get<std::string>(g.method.parameters.at("region")), "paper");
  EXPECT_FALSE(g.cells.empty());
  EXPECT_NE(r.out.find(std::to_string(g.cells.size()) + " cells"), std::string::npos) << r.out;
}

TEST_F(GraphCommand, GuaranteedRegionIsRecorded) {
  std::string out = output("g.json");
  CommandResult r = run_regrasp("graph '" + object_ + "' --samples 2000 --region guaranteed --quiet -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  SwitchingGraph g = read_switching_graph_file(out);
  EXPECT_EQ(std::get<std::string>(g.method.parameters.at("region")), "guaranteed");
  EXPECT_FALSE(g.method.parameters.count("region_factor"));
}

TEST_F(GraphCommand, SameFileForOneAndTwoThreads) {
  std::string one = output("one.json"), two = output("two.json");
  std::string common = "graph '" + object_ + "' --samples 6000 --seed 8 --quiet ";
  ASSERT_EQ(run_regrasp(common + "--threads 1 -o '" + one + "'").exit_code, 0);
  ASSERT_EQ(run_regrasp(common + "--threads 2 -o '" + two + "'").exit_code, 0);
  SwitchingGraph a = read_switching_graph_file(one), b = read_switching_graph_file(two);
  a.timing.clear();
  b.timing.clear();
  EXPECT_EQ(switching_graph_json(a), switching_graph_json(b));
  // Apart from the timing block the files themselves are byte-identical.
  auto without_timing = [](std::string text) { return text.substr(0, text.find("\"timing\"")); };
  EXPECT_EQ(without_timing(read_text_file(one)), without_timing(read_text_file(two)));
}

TEST_F(GraphCommand, BadOptionsLeaveNoFile) {
  const char* bad[] = {"--samples abc", "--samples 0",      "--samples -5",       "--samples 1.5",
                       "--method nope", "--method",         "--mu 0",             "--mu x",
                       "--seed -1",     "--seed 1e3",       "--seed 18446744073709551616",
                       "--region moon", "--region-factor 0", "--region-factor -2", "--threads -1",
                       "--region guaranteed --region-factor 5"};
  for (const char* options : bad) {
    SCOPED_TRACE(options);
    std::string out = output("bad.json");
    CommandResult r = run_regrasp("graph '" + object_ + "' " + options + " -o '" + out + "'");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_FALSE(r.err.empty());
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST_F(GraphCommand, MissingObjectOrOutputIsAnError) {
  std::string out = output("g.json");
  CommandResult missing = run_regrasp("graph '" + output("nothing.off") + "' -o '" + out + "'");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nothing.off"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(out));
  CommandResult no_output = run_regrasp("graph '" + object_ + "'");
  EXPECT_NE(no_output.exit_code, 0);
  CommandResult bad_dir = run_regrasp("graph '" + object_ + "' --quiet -o '" + output("no/such/dir/g.json") + "'");
  EXPECT_EQ(bad_dir.exit_code, 1);
  EXPECT_FALSE(fs::exists(dir_ / "no"));
}

}  // namespace
}  // namespace regrasp::testing
