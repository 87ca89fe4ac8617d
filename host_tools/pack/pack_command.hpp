#pragma once
/// `mdptrack pack`: policy file -> packed table (.bin), generated C++ (.cpp + .hpp) and
/// generated C (.c + .h, accessors mdptrack_<stem>_data/size).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"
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

/// Whether the lib/ Tracker can fly a packed table in every controller mode `mdptrack guide`
/// and the firmware offer (lookup and online): empty when it can, else the reason (the mode
/// and the Tracker's InitStatusName, e.g. a heading count that does not divide 256, or more
/// than 100 m flown per step, refused by the online refiner).
[[nodiscard]] std::string UnservableReason(std::span<const uint8_t> blob,
                                           const model::ModelParams& params);

enum class PackFilesStatus {
  kOk = 0,
  kRefused,      ///< The encoder, the verification or UnservableReason refused the set.
  kWriteFailed,  ///< An output could not be written.
};

/// Packs `set`, verifies every state through lib/table, checks that lookup and online can fly
/// it (UnservableReason), and only then writes the requested files. *error says why on
/// anything but kOk.
[[nodiscard]] PackFilesStatus PackToFiles(const solve::PolicySet& set,
                                          const PackFilesRequest& request,
                                          std::vector<uint8_t>* blob, std::string* error);

}  // namespace mdptrack::pack
