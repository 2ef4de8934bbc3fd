// The subcommands of the `regrasp` tool: each file of apps/regrasp/ adds one to the app.
// A command throws InputError for bad input; main() prints it on one line and exits 1.
#pragma once

#include <CLI/CLI.hpp>

namespace regrasp::cli {


}  // namespace regrasp::cli
