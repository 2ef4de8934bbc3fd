// The command-line contract of `regrasp plan` and `regrasp verify-plan`: a plan file, its text, its pictures,
// its verification; errors on one line with exit status 1 naming the failing condition.
#include "tests/run_command.h"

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

}  // namespace
}  // namespace regrasp::testing
