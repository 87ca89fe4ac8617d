#pragma once

#include <filesystem>

namespace mdptrack::config {

/// The source tree this build came from; the committed configs and tables live below it,
/// so the tools find their defaults from any working directory.
std::filesystem::path SourceDir();

/// tables/configs/table_wind.json: the default config, the paper's Table I model with target
/// speeds up to 20 m/s (the airspeed + 8 m/s) for relative speeds in wind.
std::filesystem::path DefaultConfigPath();

/// tables/generated/table_wind.bin: the committed, packed default set (DefaultConfigPath()'s).
std::filesystem::path DefaultTablePath();

/// tables/configs/table1.json: the paper's Table I model, target speeds 0..12 m/s.
std::filesystem::path Table1ConfigPath();

/// tables/generated/table1.bin: the committed, packed Table I set (Table1ConfigPath()'s).
std::filesystem::path Table1TablePath();

}  // namespace mdptrack::config
