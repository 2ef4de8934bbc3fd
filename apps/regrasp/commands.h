// The subcommands of the `regrasp` tool: each file of apps/regrasp/ adds one to the app.
// A command throws InputError for bad input; main() prints it on one line and exits 1.
#pragma once

#include <CLI/CLI.hpp>

namespace regrasp::cli {

void add_info_command(CLI::App& app);
void add_combos_command(CLI::App& app);
// regrasp graph OBJECT --method sampling ... -o graph.json (graph_command.cpp)
void add_graph_command(CLI::App& app);
// regrasp compare REF.json OTHER.json... [--report DIR] (compare_command.cpp)
void add_compare_command(CLI::App& app);
// regrasp check OBJECT graph.json: the independent verifier (check_command.cpp)
void add_check_command(CLI::App& app);
// regrasp study OBJECT... --mu 1/5 -o DIR (study_command.cpp)
void add_study_command(CLI::App& app);
// regrasp plan OBJECT ... (plan_command.cpp) and regrasp verify-plan OBJECT plan.json (verify_plan_command.cpp)
void add_plan_command(CLI::App& app);
void add_verify_plan_command(CLI::App& app);

}  // namespace regrasp::cli
