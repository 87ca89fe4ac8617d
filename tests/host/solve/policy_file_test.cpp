// Policy file: round trip, and refusal (never a crash) of corrupted, truncated, foreign
// and inconsistent files.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "small_model.hpp"
#include "solve/policy_file.hpp"

#include <CppUTest/TestHarness.h>

using mdptrack::solve::PolicySet;
using mdptrack::solve::ReadPolicyFile;
using mdptrack::solve::WritePolicyFile;

namespace {

// A consistent set with deterministic synthetic contents (no solve needed).
PolicySet SyntheticSet() {
  PolicySet set;
  set.params = mdptrack::solve::testing::SmallParams();
  set.model_hash = mdptrack::model::ModelHash(set.params);
  const size_t n = mdptrack::model::StatesPerSpeed(set.params);
  for (int32_t i = 0; i < set.params.target_speed_count; ++i) {
    mdptrack::solve::SpeedSolution s;
    s.target_speed_mm_s = set.params.target_speed_mm_s[i];
    for (size_t k = 0; k < n; ++k) {
      s.action.push_back(
          static_cast<int8_t>(static_cast<int32_t>((k * 7 + static_cast<size_t>(i)) % 5) - 2));
      s.value.push_back(static_cast<double>(k) * 0.37 - 100.0 * i);
    }
    s.evaluation_sweeps = 100 + i;
    s.improvement_steps = 10 + i;
    s.solve_seconds = 0.25 * i;
    s.bellman_residual = 1e-9 * i;
    set.speeds.push_back(std::move(s));
  }
  return set;
}

std::filesystem::path TempPath(const char* name) {
  return std::filesystem::temp_directory_path() /
         (std::string("mdptrack_policy_test_") + name + ".policy");
}

std::vector<char> ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::filesystem::path& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Expects ReadPolicyFile to refuse `bytes` with an error mentioning `needle`.
void ExpectRefused(const std::vector<char>& bytes, const char* needle) {
  const std::filesystem::path path = TempPath("bad");
  WriteBytes(path, bytes);
  std::string error;
  CHECK_FALSE(ReadPolicyFile(path, &error).has_value());
  CHECK_TRUE_TEXT(error.find(needle) != std::string::npos, error.c_str());
  std::filesystem::remove(path);
}

}  // namespace

TEST_GROUP(PolicyFile) {
  std::filesystem::path path = TempPath("good");
  void teardown() override { std::filesystem::remove(path); }
};

TEST(PolicyFile, RoundTripIsExact) {
  const PolicySet set = SyntheticSet();
  std::string error;
  CHECK_TRUE_TEXT(WritePolicyFile(path, set, &error), error.c_str());
  const auto back = ReadPolicyFile(path, &error);
  CHECK_TRUE_TEXT(back.has_value(), error.c_str());
  CHECK(back->model_hash == set.model_hash);
  CHECK(mdptrack::model::ModelHash(back->params) == set.model_hash);
  LONGS_EQUAL(set.speeds.size(), back->speeds.size());
  for (size_t i = 0; i < set.speeds.size(); ++i) {
    const auto& a = set.speeds[i];
    const auto& b = back->speeds[i];
    LONGS_EQUAL(a.target_speed_mm_s, b.target_speed_mm_s);
    LONGS_EQUAL(a.evaluation_sweeps, b.evaluation_sweeps);
    LONGS_EQUAL(a.improvement_steps, b.improvement_steps);
    CHECK(a.solve_seconds == b.solve_seconds);
    CHECK(a.bellman_residual == b.bellman_residual);
    CHECK(a.action == b.action);
    CHECK(a.value == b.value);  // Bit-exact doubles.
  }
  // Expected size: header 216 + per speed (32 + 9 N) + CRC 4.
  const size_t n = mdptrack::model::StatesPerSpeed(set.params);
  LONGS_EQUAL(216 + 3 * (32 + 9 * n) + 4, std::filesystem::file_size(path));
}

TEST(PolicyFile, RefusesCorruptedTruncatedAndForeignFiles) {
  std::string error;
  CHECK(WritePolicyFile(path, SyntheticSet(), &error));
  const std::vector<char> good = ReadBytes(path);

  std::vector<char> flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
  ExpectRefused(flipped, "CRC");

  std::vector<char> crc_flipped = good;
  crc_flipped.back() = static_cast<char>(crc_flipped.back() ^ 1);
  ExpectRefused(crc_flipped, "CRC");

  ExpectRefused(std::vector<char>(good.begin(), good.end() - 1), "truncated");
  ExpectRefused(std::vector<char>(good.begin(), good.begin() + 100), "truncated");
  ExpectRefused({}, "truncated");
  std::vector<char> longer = good;
  longer.push_back(0);
  ExpectRefused(longer, "size");

  std::vector<char> magic = good;
  magic[0] = 'X';
  ExpectRefused(magic, "magic");

  std::vector<char> version = good;
  version[8] = 2;
  ExpectRefused(version, "version");

  std::vector<char> header = good;
  header[12] = 0;
  ExpectRefused(header, "header size");

  // A changed model field: params still valid but the stored hash no longer matches.
  std::vector<char> param = good;
  param[16 + 4 * 8] = static_cast<char>(param[16 + 4 * 8] + 1);  // c_max_mm low byte.
  ExpectRefused(param, "hash");

  // An invalid model field (even heading count).
  std::vector<char> heading = good;
  heading[16 + 4 * 3] = 15;
  ExpectRefused(heading, "invalid");

  // A huge state count must be refused before anything is allocated.
  std::vector<char> states = good;
  states[208 + 6] = 0x7f;
  ExpectRefused(states, "disagrees");

  CHECK_FALSE(ReadPolicyFile("/nonexistent/dir/x.policy", &error).has_value());
  CHECK(error.find("cannot") != std::string::npos);
  CHECK_FALSE(ReadPolicyFile("/nonexistent/dir/x.policy", nullptr).has_value());
}

// A header that claims the largest valid model, 1023 x 1023 vertices x 256 headings x 32
// speeds (about 77 GB of states), with a consistent hash and state count, on a file of a few
// KB: refused from the header alone as truncated, before any state is allocated (under ASan a
// whole-file allocation of that size would abort the test).
TEST(PolicyFile, AHeaderClaimingAHugeGridIsRefusedFromTheFileSize) {
  std::string error;
  CHECK(WritePolicyFile(path, SyntheticSet(), &error));
  std::vector<char> bytes = ReadBytes(path);
  mdptrack::model::ModelParams huge = mdptrack::solve::testing::SmallParams();
  huge.grid_vertices_x = mdptrack::model::kMaxGridVertices;
  huge.grid_vertices_y = mdptrack::model::kMaxGridVertices;
  huge.heading_count = mdptrack::model::kMaxHeadings;
  huge.target_speed_count = mdptrack::model::kMaxTargetSpeeds;
  for (int32_t i = 0; i < huge.target_speed_count; ++i) huge.target_speed_mm_s[i] = 500 * i;
  CHECK(mdptrack::model::Validate(huge) == mdptrack::model::ModelStatus::kOk);
  // The header: magic, version, header size, the model's fields, hash, speed count, states.
  const int32_t* fields[mdptrack::model::kParamFieldCount];
  mdptrack::model::ParamFields(huge, fields);
  size_t at = 16;
  for (const int32_t* f : fields) {
    std::memcpy(bytes.data() + at, f, 4);
    at += 4;
  }
  const uint64_t hash = mdptrack::model::ModelHash(huge);
  const auto speeds = static_cast<uint32_t>(huge.target_speed_count);
  const uint64_t states = mdptrack::model::StatesPerSpeed(huge);
  std::memcpy(bytes.data() + at, &hash, 8);
  std::memcpy(bytes.data() + at + 8, &speeds, 4);
  std::memcpy(bytes.data() + at + 12, &states, 8);
  LONGS_EQUAL(208, at + 12);  // the layout the other refusal tests patch
  ExpectRefused(bytes, "(truncated)");
  ExpectRefused(bytes, "expected");
}

TEST(PolicyFile, RefusesToWriteInconsistentSets) {
  std::string error;
  PolicySet set = SyntheticSet();
  set.model_hash ^= 1;
  CHECK_FALSE(WritePolicyFile(path, set, &error));
  CHECK(error.find("hash") != std::string::npos);

  set = SyntheticSet();
  set.speeds.pop_back();
  CHECK_FALSE(WritePolicyFile(path, set, &error));

  set = SyntheticSet();
  set.speeds[1].action[5] = 3;  // Beyond +-(A-1)/2.
  CHECK_FALSE(WritePolicyFile(path, set, &error));
  CHECK(error.find("action") != std::string::npos);

  set = SyntheticSet();
  set.speeds[0].value[3] = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(WritePolicyFile(path, set, &error));

  set = SyntheticSet();
  set.speeds[2].target_speed_mm_s = 12000;
  CHECK_FALSE(WritePolicyFile(path, set, &error));

  set = SyntheticSet();
  set.speeds[0].value.pop_back();
  CHECK_FALSE(WritePolicyFile(path, set, &error));

  CHECK_FALSE(WritePolicyFile("/nonexistent/dir/x.policy", SyntheticSet(), &error));
  CHECK(error.find("cannot open") != std::string::npos);
}
