#include "config/default_paths.hpp"

namespace mdptrack::config {

std::filesystem::path SourceDir() { return std::filesystem::path(MDPTRACK_SOURCE_DIR); }

std::filesystem::path DefaultConfigPath() {
  return SourceDir() / "tables" / "configs" / "table_wind.json";
}

std::filesystem::path DefaultTablePath() {
  return SourceDir() / "tables" / "generated" / "table_wind.bin";
}

std::filesystem::path Table1ConfigPath() {
  return SourceDir() / "tables" / "configs" / "table1.json";
}

std::filesystem::path Table1TablePath() {
  return SourceDir() / "tables" / "generated" / "table1.bin";
}

}  // namespace mdptrack::config
