// Writes the bundled objects (core/bundled_objects.h) as exact OFF files and their README
// table into a directory, by default data/objects. The output is deterministic, byte for byte.
#include "core/bundled_objects.h"
#include "core/errors.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw regrasp::OutputError(path.string() + ": cannot write");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes the bundled objects as exact OFF files plus README.md."};
  std::string directory = "data/objects";
  app.add_option("directory", directory, "output directory (created if missing)");
  CLI11_PARSE(app, argc, argv);
  try {
    std::filesystem::create_directories(directory);
    const auto objects = regrasp::objects::bundled_objects();
    for (const auto& object : objects)
      write_file(std::filesystem::path(directory) / object.file, regrasp::objects::off_text(object.polyhedron));
    write_file(std::filesystem::path(directory) / "README.md", regrasp::objects::readme_text(objects));
    std::cout << "wrote " << objects.size() << " objects to " << directory << "\n";
  } catch (const std::exception& e) {
    std::cerr << "make_objects: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
