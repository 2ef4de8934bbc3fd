// regrasp: exact switching graphs and regrasp plans for a five-fingered hand (see README.md).
#include "apps/regrasp/commands.h"
#include "core/input_error.h"

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"regrasp: exact switching graphs and regrasp plans for a five-fingered hand"};
  app.require_subcommand(1);
  regrasp::cli::add_info_command(app);
  regrasp::cli::add_combos_command(app);
  regrasp::cli::add_graph_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const regrasp::InputError& e) {
    std::cerr << "regrasp: error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "regrasp: internal error: " << e.what() << '\n';
    return 3;
  }
  return 0;
}
