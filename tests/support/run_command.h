// Test helper: runs the `regrasp` binary with arguments and captures exit status, stdout and stderr.
// Used by the tests that check the command-line contract (errors on one line, no partial output).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace regrasp::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh, empty scratch directory under the system temp dir, unique per call.
inline std::filesystem::path scratch_directory(const std::string& name) {
  static int counter = 0;
  auto dir = std::filesystem::temp_directory_path() /
             ("regrasp-test-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs `REGRASP_BINARY arguments` through the shell (arguments are quoted by the caller).
inline CommandResult run_regrasp(const std::string& arguments) {
  auto dir = scratch_directory("cmd");
  std::string command = std::string("'") + REGRASP_BINARY + "' " + arguments + " >'" + (dir / "out").string() +
                        "' 2>'" + (dir / "err").string() + "' </dev/null";
  int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text_file(dir / "out");
  r.err = read_text_file(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

// The path of a file in the source tree, e.g. source_path("data/objects/cube.off").
inline std::string source_path(const std::string& relative) { return std::string(REGRASP_SOURCE_DIR) + "/" + relative; }

}  // namespace regrasp::testing
