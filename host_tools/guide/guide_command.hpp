#pragma once
/// `mdptrack guide`: the streaming interface (protocol.hpp, README.md).

namespace CLI {
class App;
}

namespace mdptrack::guide {

/// Adds the `guide` subcommand to the CLI.
void RegisterGuideCommand(CLI::App& app);

}  // namespace mdptrack::guide
