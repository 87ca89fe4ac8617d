#pragma once
/// `mdptrack solve --config FILE --out FILE.policy [--threads N]`: loads a model config
/// (host_tools/config), solves every target speed and writes the policy file
/// (policy_file.hpp). Progress on stderr when it is a terminal; a summary on stdout.

#include <CLI/CLI.hpp>

namespace mdptrack::solve {

/// Adds the `solve` subcommand to the mdptrack CLI.
void RegisterSolveCommand(CLI::App& app);

}  // namespace mdptrack::solve
