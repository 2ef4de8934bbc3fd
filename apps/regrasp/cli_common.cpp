#include "apps/regrasp/cli_common.h"

#include "core/errors.h"
#include "core/geometry_hash.h"
#include "core/read_polyhedron.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace regrasp::cli {

void add_object_options(CLI::App& command, ObjectOptions& options) {
  command.add_option("object", options.path, "Polyhedron file (.off, .obj, .stl)")->required();
  command.add_flag("--merge-coplanar", options.merge_coplanar,
                   "Merge edge-adjacent coplanar facets into one convex face");
}

Polyhedron load_object(const ObjectOptions& options) {
  return read_polyhedron(options.path, PolyhedronOptions{options.merge_coplanar});
}

ObjectInfo describe_object(const std::string& path, const Polyhedron& p) {
  return {path, p.faces.size(), geometry_hash(p)};
}

void add_mu_option(CLI::App& command, std::string& text) {
  command.add_option("--mu", text, "Friction coefficient mu = tan(theta), an exact rational (1/5, 0.2)")
      ->capture_default_str();
}

void add_threads_option(CLI::App& command, unsigned& threads, const std::string& help) {
  command.add_option("--threads", threads, help)->check(CLI::Range(0u, 4096u))->capture_default_str();
}

ThreadLimit::ThreadLimit(unsigned threads) {
  if (threads > 0) control_.emplace(tbb::global_control::max_allowed_parallelism, threads);
}

Rational parse_mu(const std::string& text) {
  std::optional<Rational> mu = parse_rational(text);
  if (!mu) throw InputError("--mu: '" + text + "' is not a number (write an exact rational such as 1/5 or 0.2)");
  if (*mu <= 0) throw InputError("--mu: " + text + " must be positive");
  return *mu;
}

void write_output_file(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (path == "-") {
    write(std::cout);
    std::cout.flush();
    return;
  }
  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path temp = target;
  temp += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary);
    if (!out) throw OutputError(path + ": cannot write output file");
    try {
      write(out);
    } catch (...) {
      out.close();
      fs::remove(temp);
      throw;
    }
    out.close();
    if (!out) {
      fs::remove(temp);
      throw OutputError(path + ": write failed");
    }
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp);
    throw OutputError(path + ": cannot write output file (" + ec.message() + ")");
  }
}

}  // namespace regrasp::cli
