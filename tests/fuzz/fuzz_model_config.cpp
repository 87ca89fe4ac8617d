// libFuzzer target: the model config loader (config/model_config) on arbitrary JSON text.
// Sub-configs named by path resolve against the committed configs folder, so references to
// real and missing files, folders and devices are all reached; every file is read bounded.
// A config either yields parameters that pass model::Validate or an error that says why.
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "config/model_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const nlohmann::json doc =
      nlohmann::json::parse(data, data + size, /*cb=*/nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return 0;
  std::string error;
  const auto params =
      mdptrack::config::ParseModelConfig(doc, MDPTRACK_FUZZ_CONFIGS_DIR, "fuzz.json", &error);
  if (params) {
    if (mdptrack::model::Validate(*params) != mdptrack::model::ModelStatus::kOk) __builtin_trap();
  } else if (error.empty()) {
    __builtin_trap();
  }
  return 0;
}
