#pragma once
/// `mdptrack sim`: scenarios x controllers x seeds, the Table II analogue and the figures.

namespace CLI {
class App;
}

namespace mdptrack::sim {

/// Adds the `sim` subcommand to the CLI.
void RegisterSimCommand(CLI::App& app);

}  // namespace mdptrack::sim
