// Every file of the malformed corpus (tests/data/malformed, listed in EXPECTED.txt with the reason
// it must be refused) throws an InputError naming the file and that reason, on one line.
#include "core/errors.h"
#include "core/read_polyhedron.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace regrasp {
namespace {

const std::string corpus = REGRASP_SOURCE_DIR "/tests/data/malformed/";

struct MalformedFile {
  std::string name;
  std::string reason;  // a substring the message must contain
  friend void PrintTo(const MalformedFile& f, std::ostream* os) { *os << f.name; }
};

std::vector<MalformedFile> manifest() {
  std::vector<MalformedFile> files;
  std::ifstream in(corpus + "EXPECTED.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    files.push_back({line.substr(0, tab), tab == std::string::npos ? "" : line.substr(tab + 1)});
  }
  return files;
}

// The message of the InputError that reading `path` throws, or "" if it reads without error.
std::string error_of(const std::string& path, const PolyhedronOptions& options = {}) {
  try {
    read_polyhedron(path, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MalformedCorpus, ManifestListsEveryFileAndOnlyExistingOnes) {
  const auto files = manifest();
  EXPECT_GE(files.size(), 25u);
  std::set<std::string> listed;
  for (const auto& f : files) {
    EXPECT_FALSE(f.reason.empty()) << f.name;
    EXPECT_TRUE(listed.insert(f.name).second) << f.name << " listed twice";
    EXPECT_TRUE(std::filesystem::is_regular_file(corpus + f.name)) << f.name;
  }
  for (const auto& entry : std::filesystem::directory_iterator(corpus)) {
    const std::string name = entry.path().filename().string();
    if (name == "EXPECTED.txt" || entry.path().extension() == ".py") continue;
    EXPECT_TRUE(listed.count(name)) << name << " is in the corpus but not in EXPECTED.txt";
  }
}

class MalformedFileTest : public testing::TestWithParam<MalformedFile> {};

TEST_P(MalformedFileTest, IsRefusedWithItsReason) {
  const std::string path = corpus + GetParam().name;
  for (bool merge : {false, true}) {
    SCOPED_TRACE(merge ? "merge_coplanar" : "as is");
    const std::string message = error_of(path, {.merge_coplanar = merge});
    ASSERT_FALSE(message.empty()) << "accepted";
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(GetParam().reason), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

std::string test_name(const testing::TestParamInfo<MalformedFile>& info) {
  std::string name = info.param.name;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedFileTest, testing::ValuesIn(manifest()), test_name);

TEST(MalformedInput, MissingFileIsNamed) {
  const std::string path = corpus + "no_such_file.off";
  EXPECT_EQ(error_of(path), path + ": cannot open file (No such file or directory)");
}

TEST(MalformedInput, DirectoryIsRefused) {
  const std::string dir = testing::TempDir() + "/regrasp_dir.off";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(error_of(dir), dir + ": is a directory, not a file");
}

TEST(MalformedInput, ExtensionIsCaseInsensitiveAndRequired) {
  // A directory of this process's own: ctest runs test programs in parallel.
  const std::string dir = testing::TempDir() + "/regrasp_ext_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/regrasp_upper.OFF") << "OFF\n0 0 0\n";
  EXPECT_EQ(error_of(dir + "/regrasp_upper.OFF"), dir + "/regrasp_upper.OFF: empty object (no faces)");
  std::ofstream(dir + "/regrasp_no_extension") << "OFF\n0 0 0\n";
  EXPECT_NE(error_of(dir + "/regrasp_no_extension").find("unsupported file extension ''"), std::string::npos);
}

}  // namespace
}  // namespace regrasp
