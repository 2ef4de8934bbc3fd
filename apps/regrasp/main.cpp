// regrasp: exact switching graphs and regrasp plans for a five-fingered hand (see README.md).
// Exit status: 0 success, 1 bad input (InputError), no plan (PlanFailure) or an output that cannot be
// written (OutputError), 2 bad usage, 3 internal error (a broken precondition, or a DecisionFailure: core/errors.h).
#include "apps/regrasp/commands.h"
#include "core/errors.h"
#include "graph/plan/plan_failure.h"

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"regrasp: exact switching graphs and regrasp plans for a five-fingered hand"};
  app.require_subcommand(1);
  regrasp::cli::add_info_command(app);
  regrasp::cli::add_combos_command(app);
  regrasp::cli::add_graph_command(app);
  regrasp::cli::add_compare_command(app);
  regrasp::cli::add_check_command(app);
  regrasp::cli::add_study_command(app);
  regrasp::cli::add_plan_command(app);
  regrasp::cli::add_verify_plan_command(app);
  // The run's answer to the user (bad input, an unwritable output, no plan): one line, exit status 1.
  const auto error = [](const std::exception& e) {
    std::cerr << "regrasp: error: " << e.what() << '\n';
    return 1;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --help-all
    // A usage error: one line, like every other error, and exit status 2.
    std::cerr << "regrasp: error: " << e.what() << " (see regrasp --help)\n";
    return 2;
  } catch (const regrasp::InputError& e) {
    return error(e);
  } catch (const regrasp::OutputError& e) {
    return error(e);
  } catch (const regrasp::PlanFailure& e) {
    return error(e);
  } catch (const std::exception& e) {
    std::cerr << "regrasp: internal error: " << e.what() << '\n';
    return 3;
  }
  return 0;
}
