// `regrasp info OBJECT`: what the tool sees in a polyhedron file, after exact validation.
#include "apps/regrasp/cli_common.h"
#include "apps/regrasp/commands.h"
#include "core/geometry_hash.h"
#include "core/object_properties.h"
#include "core/sampling_region.h"
#include "core/spanning_margin.h"

#include <iomanip>

#include <iostream>
#include <map>
#include <memory>

namespace regrasp::cli {
namespace {

struct InfoOptions {
  ObjectOptions object;
};

void run_info(const InfoOptions& options) {
  Polyhedron p = load_object(options.object);
  std::map<std::size_t, std::size_t> sizes;
  for (const Face& f : p.faces) ++sizes[f.vertices.size()];
  std::cout << "object: " << options.object.path << '\n'
            << "valid: yes (closed, consistently oriented, every face convex and planar, checked exactly)\n"
            << "faces: " << p.faces.size() << " (";
  const char* sep = "";
  for (auto [n, count] : sizes) {
    std::cout << sep << count << " with " << n << " sides";
    sep = ", ";
  }
  std::cout << ")\n"
            << "vertices: " << p.vertices.size() << "\nedges: " << edge_count(p) << '\n'
            << "convex: " << (is_convex(p) ? "yes" : "no") << '\n';
  auto [lo, hi] = bounding_box(p);
  std::cout << "bounding box: [" << to_string(lo.x) << ", " << to_string(hi.x) << "] x [" << to_string(lo.y)
            << ", " << to_string(hi.y) << "] x [" << to_string(lo.z) << ", " << to_string(hi.z) << "]\n"
            << "geometry hash: " << geometry_hash(p) << '\n';
  const std::vector<Vec3q> normals = face_normals(p);
  std::cout << "largest mu with a combo: ";
  if (auto bounds = largest_mu_bounds(normals))
    std::cout << "mu* ~ " << std::setprecision(12) << bounds->lo.get_d()
              << " (combos exist for every mu < mu*, none for mu >= mu*)\n";
  else
    std::cout << "none (no four face normals positively span R^3)\n";
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command = app.add_subcommand("info", "Faces, vertices, validation and bounding box of an object");
  add_object_options(*command, options->object);
  command->callback([options] { run_info(*options); });
}

}  // namespace regrasp::cli
