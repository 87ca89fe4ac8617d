#pragma once

#include <filesystem>

namespace mdptrack::config {

/// The source tree this build came from; the committed configs and tables live below it,
/// so the tools find their defaults from any working directory.
std::filesystem::path SourceDir();

/// tables/configs/table1.json: the paper's Table I model, the default config.
std::filesystem::path DefaultConfigPath();

/// tables/generated/table1.bin: the committed, packed Table I policy set.
std::filesystem::path DefaultTablePath();

}  // namespace mdptrack::config
