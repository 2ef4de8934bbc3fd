// Options and output handling shared by the subcommands of `regrasp`.
// Output files are written atomically: a failed run leaves no partial file behind.
#pragma once

#include "core/polyhedron.h"
#include "core/rational.h"
#include "graph/switching_graph.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <iosfwd>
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

// Writes `path` through a temporary file renamed on success; "-" writes to stdout.
void write_output_file(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace regrasp::cli
