// The command-line contract of `regrasp plan` and `regrasp verify-plan`: a plan file, its text, its pictures,
// its verification; errors on one line with exit status 1 naming the failing condition.
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace regrasp::testing {
namespace {

class PlanCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch_directory("plan");
    object_ = source_path("data/objects/paper-b-24.off");
    const CommandResult g = run_regrasp("graph '" + object_ + "' --mu 1/5 --method sampling -o '" + path("g.json") + "' --quiet");
    ASSERT_EQ(g.exit_code, 0) << g.err;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string plan_args(const std::string& start, const std::string& goal) const {
    return "plan '" + object_ + "' --mu 1/5 --graph '" + path("g.json") + "' --start '" + start + "' --goal '" + goal + "'";
  }
  std::filesystem::path dir_;
  std::string object_;
};

TEST_F(PlanCommand, PlanTextPicturesAndVerification) {
  const CommandResult r = run_regrasp(plan_args("0,7,16,22", "0,11,16,21") + " -o '" + path("plan.json") +
                                      "' --text --pictures '" + path("pictures") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("move 0: place finger 5 on F"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("switchings"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(path("pictures/index.html")));
  EXPECT_TRUE(std::filesystem::exists(path("pictures/state-000.svg")));
  EXPECT_NE(read_text_file(path("pictures/state-000.svg")).find("<polygon"), std::string::npos);
  const CommandResult v = run_regrasp("verify-plan '" + object_ + "' '" + path("plan.json") + "'");
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("plan verified"), std::string::npos) << v.out;
}

TEST_F(PlanCommand, MethodInProcess) {
  const CommandResult r = run_regrasp("plan '" + object_ + "' --mu 1/5 --method sampling --start 0,7,16,22 --goal 0,11,16,21 -o -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"format\": \"regrasp-plan/1\""), std::string::npos);
}

TEST_F(PlanCommand, InvalidStartNamesTheCondition) {
  const CommandResult r = run_regrasp(plan_args("0,1,2,3", "0,11,16,21"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not theta-spanning"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const CommandResult off = run_regrasp(plan_args("0:100,0,0 7:2,4,0 16:4,5,2 22:4,5,-2", "0,11,16,21"));
  EXPECT_EQ(off.exit_code, 1);
  EXPECT_NE(off.err.find("contact outside its face"), std::string::npos) << off.err;
}

TEST_F(PlanCommand, CorruptedPlanIsRejected) {
  ASSERT_EQ(run_regrasp(plan_args("0,7,16,22", "0,11,16,21") + " -o '" + path("plan.json") + "'").exit_code, 0);
  std::string text = read_text_file(path("plan.json"));
  // Free finger 5 in the first state is given a contact: the first move then changes nothing it claims.
  const std::size_t first_null = text.find("null");
  ASSERT_NE(first_null, std::string::npos);
  text.replace(first_null, 4, "{\"face\": 0, \"point\": [\"1000\", \"0\", \"0\"]}");
  std::ofstream(path("bad.json")) << text;
  const CommandResult v = run_regrasp("verify-plan '" + object_ + "' '" + path("bad.json") + "'");
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_NE(v.out.find("plan REJECTED"), std::string::npos) << v.out;
  EXPECT_NE(v.err.find("state 0: finger 5 on F0: contact not on its face"), std::string::npos) << v.err;
}

// --align-by switch: aligning fingers move by switchings within their regions (a place beside the finger,
// then its lift), never by a slide; the file counts them apart from the switchings between cells.
TEST_F(PlanCommand, AlignBySwitchingWithinRegions) {
  const CommandResult r = run_regrasp(plan_args("0,7,16,22", "0,11,16,21") + " --align-by switch --text -o '" +
                                      path("plan.json") + "' --pictures '" + path("pictures") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(switching within its region)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(": slide finger"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find(", 0 slides)"), std::string::npos) << r.err;
  const std::string file = read_text_file(path("plan.json"));
  EXPECT_NE(file.find("\"slides\": 0"), std::string::npos);
  EXPECT_NE(file.find("\"in_region_switchings\": "), std::string::npos);
  EXPECT_EQ(file.find("\"in_region_switchings\": 0"), std::string::npos) << "no switching within a region";
  std::size_t captioned = 0;
  for (const auto& entry : std::filesystem::directory_iterator(path("pictures")))
    captioned += entry.path().extension() == ".svg" &&
                 read_text_file(entry.path()).find("(in-region switching with finger") != std::string::npos;
  EXPECT_GT(captioned, 0u) << "no picture captions a switching within a region";
  const CommandResult v = run_regrasp("verify-plan '" + object_ + "' '" + path("plan.json") + "' --quiet");
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("plan verified"), std::string::npos) << v.out;
  // The default plan of the same query slides instead, and says it has no switching within a region.
  const CommandResult d = run_regrasp(plan_args("0,7,16,22", "0,11,16,21") + " -o -");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(d.out.find("\"in_region_switchings\": 0"), std::string::npos);
  EXPECT_EQ(d.out.find("\"slides\": 0"), std::string::npos);
}

TEST_F(PlanCommand, AlignByErrors) {
  const CommandResult r = run_regrasp(plan_args("0,7,16,22", "0,11,16,21") + " --align-by roll");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--align-by"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("roll"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("{slide,switch}"), std::string::npos) << r.err;  // the choices by name
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  // The option changes the moves, not the checks: an invalid start is still named.
  const CommandResult bad = run_regrasp(plan_args("0,1,2,3", "0,11,16,21") + " --align-by switch");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("not theta-spanning"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace regrasp::testing
