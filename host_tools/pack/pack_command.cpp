#include "pack/pack_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string_view>
#include <vector>

#include "config/default_paths.hpp"
#include "config/model_config.hpp"
#include "io/output_file.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "mdptrack/tracker/tracker.hpp"
#include "pack/generated_cpp.hpp"

namespace mdptrack::pack {
namespace {

bool WriteFile(const std::filesystem::path& path, const void* data, size_t size,
               std::string* error) {
  return io::WriteFileAtomically(path, std::string_view(static_cast<const char*>(data), size),
                                 error);
}

/// The header written beside --out-cpp.
std::filesystem::path HeaderPathOf(std::filesystem::path cpp) {
  cpp.replace_extension(".hpp");
  return cpp;
}

/// The header written beside --out-c.
std::filesystem::path CHeaderPathOf(std::filesystem::path c) {
  c.replace_extension(".h");
  return c;
}

// A path as written in generated notices: relative to the source tree when inside it.
std::string SourceRelative(const std::filesystem::path& path) {
  std::error_code ec;
  const auto abs = std::filesystem::weakly_canonical(path, ec);
  const auto src = std::filesystem::weakly_canonical(config::SourceDir(), ec);
  const auto rel = abs.lexically_relative(src);
  if (!rel.empty() && rel.native().rfind("..", 0) != 0) return rel.generic_string();
  return path.filename().generic_string();
}

struct PackArgs {
  std::string policy;
  std::string out_bin;
  std::string out_cpp;
  std::string out_c;
  std::string config;
};

/// Refuses, before any work, an output that is an input or another output, or that cannot be
/// written.
bool CheckOutputs(const PackArgs& a, std::string* error) {
  std::vector<io::NamedPath> outputs;
  if (!a.out_bin.empty()) outputs.push_back({"--out-bin", a.out_bin});
  if (!a.out_cpp.empty()) {
    outputs.push_back({"--out-cpp", a.out_cpp});
    outputs.push_back({"--out-cpp's header", HeaderPathOf(a.out_cpp)});
  }
  if (!a.out_c.empty()) {
    const std::string stem = std::filesystem::path(a.out_c).stem().string();
    if (!IsCTableName(stem)) {
      *error = "--out-c " + a.out_c + ": the file name '" + stem +
               "' is not a C table name (1 to 64 of a-z, 0-9, _, starting with a letter)";
      return false;
    }
    outputs.push_back({"--out-c", a.out_c});
    outputs.push_back({"--out-c's header", CHeaderPathOf(a.out_c)});
  }
  std::vector<io::NamedPath> inputs;
  inputs.push_back({"--policy", a.policy});
  if (!a.config.empty()) inputs.push_back({"--config", a.config});
  if (!io::CheckDistinctOutputs(inputs, outputs, error)) return false;
  for (const io::NamedPath& o : outputs) {
    if (!io::CheckWritableFile(o.path, error)) return false;
  }
  return true;
}

int RunPack(const PackArgs& a) {
  std::string error;
  if (!CheckOutputs(a, &error)) {
    std::fprintf(stderr, "mdptrack pack: %s\n", error.c_str());
    return 2;
  }
  const auto set = solve::ReadPolicyFile(a.policy, &error);
  if (!set) {
    std::fprintf(stderr, "mdptrack pack: %s\n", error.c_str());
    return 2;
  }
  if (!a.config.empty()) {
    const auto params = config::LoadModelConfig(a.config, &error);
    if (!params) {
      std::fprintf(stderr, "mdptrack pack: %s\n", error.c_str());
      return 2;
    }
    if (model::ModelHash(*params) != set->model_hash) {
      std::fprintf(stderr, "mdptrack pack: %s was solved for another model than %s\n",
                   a.policy.c_str(), a.config.c_str());
      return 2;
    }
  }
  PackFilesRequest request;
  request.out_bin = a.out_bin;
  request.out_cpp = a.out_cpp;
  request.out_c = a.out_c;
  request.policy_name = std::filesystem::path(a.policy).filename().generic_string();
  request.config_name = a.config.empty() ? std::string("(none)") : SourceRelative(a.config);
  std::vector<uint8_t> blob;
  const PackFilesStatus packed = PackToFiles(*set, request, &blob, &error);
  if (packed != PackFilesStatus::kOk) {
    std::fprintf(stderr, "mdptrack pack: %s\n", error.c_str());
    return packed == PackFilesStatus::kRefused ? 2 : 1;
  }
  std::printf("packed %zu speeds into %zu bytes, every state verified\n", set->speeds.size(),
              blob.size());
  return io::FlushStandardOutput("mdptrack pack") ? 0 : 1;
}

}  // namespace

std::vector<SpeedActions> ActionsOf(const solve::PolicySet& set) {
  std::vector<SpeedActions> out;
  out.reserve(set.speeds.size());
  for (const auto& s : set.speeds) out.push_back(s.action);
  return out;
}

std::string UnservableReason(std::span<const uint8_t> blob, const model::ModelParams& params) {
  table::TableView view;
  const table::TableStatus load = table::Load(blob, model::ModelHash(params), &view);
  if (load != table::TableStatus::kOk) {
    return std::string("the table does not load: ") + table::StatusName(load);
  }
  // The Tracker is a few KB: on the heap, not on the command's stack.
  auto tracker = std::make_unique<tracker::Tracker>();
  const struct {
    tracker::ControllerMode mode;
    const char* name;
  } modes[] = {{tracker::ControllerMode::kLookup, "lookup"},
               {tracker::ControllerMode::kOnline, "online"}};
  for (const auto& m : modes) {
    tracker::TrackerConfig config = tracker::DefaultConfig(params);
    config.mode = m.mode;
    const tracker::InitStatus init = tracker->Init(view, config);
    if (init != tracker::InitStatus::kOk) {
      return std::string("the ") + m.name + " controller cannot fly this airframe (" +
             tracker::InitStatusName(init) + ")";
    }
  }
  return {};
}

PackFilesStatus PackToFiles(const solve::PolicySet& set, const PackFilesRequest& r,
                            std::vector<uint8_t>* blob, std::string* error) {
  const std::vector<SpeedActions> actions = ActionsOf(set);
  PackResult packed = EncodeTable(set.params, actions);
  if (packed.status != PackStatus::kOk) {
    *error = std::string("encoder refused the policy: ") + PackStatusName(packed.status) + ": " +
             packed.message;
    return PackFilesStatus::kRefused;
  }
  const VerifyResult v = VerifyTable(packed.blob, set.params, actions);
  if (!v.Ok()) {
    *error = std::string("verification failed: load ") + table::StatusName(v.load_status) + ", " +
             std::to_string(v.mismatches) + " mismatching states";
    return PackFilesStatus::kRefused;
  }
  const std::string unservable = UnservableReason(packed.blob, set.params);
  if (!unservable.empty()) {
    *error = unservable + "; nothing written";
    return PackFilesStatus::kRefused;
  }
  if (!r.out_bin.empty() && !WriteFile(r.out_bin, packed.blob.data(), packed.blob.size(), error)) {
    return PackFilesStatus::kWriteFailed;
  }
  if (!r.out_cpp.empty()) {
    GeneratedNames names;
    names.stem = r.out_cpp.stem().string();
    names.function = FunctionNameForStem(names.stem);
    names.config = r.config_name;
    names.command = "mdptrack pack --policy " + r.policy_name + " --config " + r.config_name;
    const std::string cpp = GenerateTableCpp(packed.blob, names);
    const std::string hpp = GenerateTableHpp(names);
    const auto hpp_path = HeaderPathOf(r.out_cpp);
    if (!WriteFile(r.out_cpp, cpp.data(), cpp.size(), error) ||
        !WriteFile(hpp_path, hpp.data(), hpp.size(), error)) {
      return PackFilesStatus::kWriteFailed;
    }
  }
  if (!r.out_c.empty()) {
    GeneratedNames names;
    names.stem = r.out_c.stem().string();
    names.config = r.config_name;
    names.command = "mdptrack pack --policy " + r.policy_name + " --config " + r.config_name;
    if (!IsCTableName(names.stem)) {
      *error = "--out-c: '" + names.stem + "' is not a C table name";
      return PackFilesStatus::kRefused;
    }
    const std::string c = GenerateTableC(packed.blob, names);
    const std::string h = GenerateTableH(names);
    if (!WriteFile(r.out_c, c.data(), c.size(), error) ||
        !WriteFile(CHeaderPathOf(r.out_c), h.data(), h.size(), error)) {
      return PackFilesStatus::kWriteFailed;
    }
  }
  *blob = std::move(packed.blob);
  return PackFilesStatus::kOk;
}

void RegisterPackCommand(CLI::App& app) {
  auto args = std::make_shared<PackArgs>();
  CLI::App* cmd = app.add_subcommand(
      "pack", "Pack a solved policy set into the flash table format (.bin and generated C++)");
  cmd->add_option("--policy", args->policy, "Policy file written by `mdptrack solve`")->required();
  cmd->add_option("--out-bin", args->out_bin, "Packed table binary to write");
  cmd->add_option("--out-cpp", args->out_cpp,
                  "Generated C++ array to write (its .hpp is written beside it)");
  cmd->add_option("--out-c", args->out_c,
                  "Generated C array to write, with accessors mdptrack_<stem>_data/size (its .h "
                  "is written beside it)");
  cmd->add_option("--config", args->config,
                  "Model config the policy was solved from (checked against its model hash, "
                  "recorded in the generated notice)");
  cmd->callback([args]() {
    const int rc = RunPack(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace mdptrack::pack
