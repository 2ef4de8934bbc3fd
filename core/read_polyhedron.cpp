#include "core/read_polyhedron.h"

#include "core/errors.h"
#include "core/read_mesh.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace regrasp {
namespace {

std::string file_contents(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path + ": cannot read file");
  return bytes;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

Polyhedron read_polyhedron(const std::string& path, const PolyhedronOptions& options) {
  const std::string ext = lower_extension(path);
  RawMesh (*reader)(std::string_view, const std::string&) = ext == ".off"   ? read_off
                                                            : ext == ".obj" ? read_obj
                                                            : ext == ".stl" ? read_stl
                                                                            : nullptr;
  if (!reader)
    throw InputError(path + ": unsupported file extension '" + ext + "' (expected .off, .obj or .stl)");
  RawMesh mesh = reader(file_contents(path), path);
  return make_polyhedron(std::move(mesh.vertices), mesh.facets, path, options);
}

}  // namespace regrasp
