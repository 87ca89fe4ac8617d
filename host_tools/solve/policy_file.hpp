#pragma once
/// The solver's output: every target speed's policy and value, in one versioned binary file.
///
/// File layout (version 1, all integers little-endian, doubles IEEE-754 binary64 LE):
///   offset 0   char[8]  magic "MDPTPOL\0"
///          8   u32      version = 1
///         12   u32      header bytes (= 216 for version 1: everything up to the first speed)
///         16   i32[45]  model::ModelParams, fields in declaration order (13 scalars, then
///                       the 32 target_speed_mm_s slots)
///        196   u64      model::ModelHash(params)
///        204   u32      speed count (= params.target_speed_count)
///        208   u64      states per speed N (= model::StatesPerSpeed(params))
///   then per speed, in params.target_speed_mm_s order:
///              i32      target_speed_mm_s
///              i32      evaluation_sweeps
///              i32      improvement_steps
///              i32      reserved (0)
///              f64      solve_seconds
///              f64      bellman_residual
///              i8[N]    action per state (model::StateIndex order), -(A-1)/2..+(A-1)/2
///              f64[N]   value V(s) per state
///   trailer    u32      CRC-32 (IEEE 802.3, reflected, init and xorout 0xFFFFFFFF) of every
///                       byte before it.
/// Everything but solve_seconds is deterministic: the same config gives the same policies and
/// values to the bit, on any thread count.
/// ReadPolicyFile checks magic, version, header size, params (model::Validate), hash, counts,
/// the exact file size, action ranges, finite values and the CRC, and reports the first
/// failure in *error. It never crashes or over-allocates on a bad file: the size implied by
/// the header is compared with the real file size before anything large is read.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"

namespace mdptrack::solve {

inline constexpr uint32_t kPolicyFileVersion = 1;

/// The solution for one target speed.
struct SpeedSolution {
  int32_t target_speed_mm_s = 0;
  /// Per state (flat index model::StateIndex): action in -(A-1)/2..+(A-1)/2 heading steps.
  std::vector<int8_t> action;
  /// Per state: V(s) in metres of discounted reward (r = C_max - |q|).
  std::vector<double> value;
  int32_t evaluation_sweeps = 0;  ///< Total policy-evaluation sweeps (eq. 9) used.
  int32_t improvement_steps = 0;  ///< Greedy improvement passes (eq. 10) used.
  double solve_seconds = 0.0;     ///< Wall time of this speed's solve.
  /// max_s |max_a Q(s, a) - V(s)| of the final value, in metres.
  double bellman_residual = 0.0;
};

/// A solved model: parameters, their hash and one solution per target speed.
struct PolicySet {
  model::ModelParams params{};
  uint64_t model_hash = 0;  ///< model::ModelHash(params).
  std::vector<SpeedSolution> speeds;
};

/// Writes `set` to `path`, whole or not at all (a temporary file renamed into place; a file
/// already at `path` survives a failed write). Refuses (returns false, sets *error) if the set is
/// inconsistent: invalid params, wrong hash, speed count or order, vector sizes, actions out
/// of range, non-finite values; or on any I/O error. error may be null.
[[nodiscard]] bool WritePolicyFile(const std::filesystem::path& path, const PolicySet& set,
                                   std::string* error);

/// Reads and fully validates a policy file (see the layout above). nullopt and *error on any
/// problem; error may be null.
/// The same checks and parse on a policy file's bytes already in memory (`name` prefixes every
/// error): what ReadPolicyFile does after reading, and what the fuzz target feeds.
[[nodiscard]] std::optional<PolicySet> ParsePolicyBytes(std::span<const uint8_t> data,
                                                        const std::string& name,
                                                        std::string* error);

[[nodiscard]] std::optional<PolicySet> ReadPolicyFile(const std::filesystem::path& path,
                                                      std::string* error);

/// CRC-32 (IEEE) as used by the trailer; `crc` chains calls (start with 0).
[[nodiscard]] uint32_t Crc32(const uint8_t* data, size_t size, uint32_t crc);

}  // namespace mdptrack::solve
