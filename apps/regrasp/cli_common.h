// Options and output handling shared by the subcommands of `regrasp`.
// Output files are written atomically: a failed run leaves no partial file behind.
#pragma once

#include "core/polyhedron.h"
#include "core/rational.h"
#include "graph/switching_graph.h"

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>

namespace regrasp::cli {

// The object argument and the options that say how to read it.
struct ObjectOptions {
  std::string path;
  bool merge_coplanar = false;
};
void add_object_options(CLI::App& command, ObjectOptions& options);
Polyhedron load_object(const ObjectOptions& options);
// The object block of an output file: the path as given, the face count, the geometry hash.
ObjectInfo describe_object(const std::string& path, const Polyhedron& p);

// --mu: an exact rational friction coefficient, 0 < mu (text like "1/5" or "0.2").
void add_mu_option(CLI::App& command, std::string& text);
Rational parse_mu(const std::string& text);

// --threads N (0: all cores, the default); `help` is the command's own wording.
void add_threads_option(CLI::App& command, unsigned& threads, const std::string& help);
// Caps TBB's worker threads at `threads` (0: no cap) for as long as it lives.
class ThreadLimit {
 public:
  explicit ThreadLimit(unsigned threads);

 private:
  std::optional<tbb::global_control> control_;
};

// An option taking one of the names in `choices`, stored as the named value; help and errors list the
// names (CLI11's CheckedTransformer would show the enum's integers as well).
template <class Value>
CLI::Option* add_choice_option(CLI::App& command, const std::string& name, Value& value,
                               const std::map<std::string, Value>& choices, const std::string& help,
                               const std::string& default_name) {
  return command
      .add_option_function<std::string>(name, [&value, choices](const std::string& s) { value = choices.at(s); }, help)
      ->check(CLI::IsMember(choices))
      ->default_str(default_name);
}

// Writes `path` through a temporary file renamed on success; "-" writes to stdout.
void write_output_file(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace regrasp::cli
