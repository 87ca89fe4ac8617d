#pragma once
/// `mdptrack pack`: policy file -> packed table (.bin), generated C++ (.cpp + .hpp) and
/// generated C (.c + .h, accessors mdptrack_<stem>_data/size).

#include <filesystem>
#include <string>
#include <vector>

#include "pack/encoder.hpp"
#include "solve/policy_file.hpp"

namespace CLI {
class App;
}

namespace mdptrack::pack {

/// Adds the `pack` subcommand to the CLI.
void RegisterPackCommand(CLI::App& app);

/// The actions of every speed of a solved set, in speed order.
[[nodiscard]] std::vector<SpeedActions> ActionsOf(const solve::PolicySet& set);

struct PackFilesRequest {
  std::filesystem::path out_bin;  ///< Empty: not written.
  std::filesystem::path out_cpp;  ///< Empty: not written; the .hpp goes beside it.
  std::filesystem::path out_c;    ///< Empty: not written; the .h goes beside it. Its stem
                                  ///< must be a C table name (IsCTableName).
  std::string policy_name;        ///< Recorded in the generated notice.
  std::string config_name;        ///< Recorded in the generated notice.
};

/// Packs `set`, verifies every state through lib/table, and writes the requested files.
/// Returns false with *error on any refusal or I/O error.
[[nodiscard]] bool PackToFiles(const solve::PolicySet& set, const PackFilesRequest& request,
                               std::vector<uint8_t>* blob, std::string* error);

}  // namespace mdptrack::pack
