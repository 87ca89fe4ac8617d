#include "solve/policy_file.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string_view>
#include <system_error>

#include "io/output_file.hpp"

namespace mdptrack::solve {
namespace {

constexpr std::array<char, 8> kMagic = {'M', 'D', 'P', 'T', 'P', 'O', 'L', '\0'};
constexpr uint32_t kHeaderBytes = 216;
constexpr size_t kParamFields = model::kParamFieldCount;
constexpr size_t kSpeedHeaderBytes = 32;

static_assert(std::endian::native == std::endian::little,
              "policy files are little-endian; add byte swapping for this host");

// The model's fields in the one stored order (model::ParamFields), and back.
std::array<int32_t, kParamFields> FieldsOf(const model::ModelParams& p) {
  const int32_t* fields[kParamFields];
  model::ParamFields(p, fields);
  std::array<int32_t, kParamFields> f{};
  for (size_t i = 0; i < kParamFields; ++i) f[i] = *fields[i];
  return f;
}

model::ModelParams ParamsFromFields(const std::array<int32_t, kParamFields>& f) {
  model::ModelParams p{};
  int32_t* fields[kParamFields];
  model::ParamFields(p, fields);
  for (size_t i = 0; i < kParamFields; ++i) *fields[i] = f[i];
  return p;
}

void SetError(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
}

class Writer {
 public:
  template <typename T>
  void Put(const T& v) {
    const auto* bytes = reinterpret_cast<const uint8_t*>(&v);
    data_.insert(data_.end(), bytes, bytes + sizeof(T));
  }
  void PutBytes(const void* src, size_t n) {
    const auto* bytes = static_cast<const uint8_t*>(src);
    data_.insert(data_.end(), bytes, bytes + n);
  }
  std::vector<uint8_t>& data() { return data_; }

 private:
  std::vector<uint8_t> data_;
};

class Reader {
 public:
  explicit Reader(std::span<const uint8_t> data) : data_(data) {}
  template <typename T>
  bool Get(T* v) {
    if (data_.size() - pos_ < sizeof(T)) return false;
    std::memcpy(v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  bool GetBytes(void* dst, size_t n) {
    if (data_.size() - pos_ < n) return false;
    std::memcpy(dst, data_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  size_t pos() const { return pos_; }

 private:
  std::span<const uint8_t> data_;
  size_t pos_ = 0;
};

// Common consistency checks of a set, for writing and after reading.
bool CheckSet(const PolicySet& set, std::string* error) {
  const model::ModelStatus status = model::Validate(set.params);
  if (status != model::ModelStatus::kOk) {
    SetError(error, "model parameters invalid (ModelStatus " +
                        std::to_string(static_cast<int>(status)) + ")");
    return false;
  }
  if (set.model_hash != model::ModelHash(set.params)) {
    SetError(error, "model hash does not match the model parameters");
    return false;
  }
  if (set.speeds.size() != static_cast<size_t>(set.params.target_speed_count)) {
    SetError(error, "speed count " + std::to_string(set.speeds.size()) +
                        " differs from target_speed_count " +
                        std::to_string(set.params.target_speed_count));
    return false;
  }
  const size_t n = model::StatesPerSpeed(set.params);
  const int32_t half = model::MaxActionSteps(set.params);
  for (size_t i = 0; i < set.speeds.size(); ++i) {
    const SpeedSolution& s = set.speeds[i];
    const std::string where = "speed #" + std::to_string(i) + ": ";
    if (s.target_speed_mm_s != set.params.target_speed_mm_s[i]) {
      SetError(error, where + "target speed " + std::to_string(s.target_speed_mm_s) +
                          " mm/s differs from the model's " +
                          std::to_string(set.params.target_speed_mm_s[i]));
      return false;
    }
    if (s.action.size() != n || s.value.size() != n) {
      SetError(error, where + "expected " + std::to_string(n) + " actions and values");
      return false;
    }
    for (const int8_t a : s.action) {
      if (a < -half || a > half) {
        SetError(error, where + "action " + std::to_string(a) + " out of range");
        return false;
      }
    }
    for (const double v : s.value) {
      if (!std::isfinite(v)) {
        SetError(error, where + "non-finite value");
        return false;
      }
    }
  }
  return true;
}

}  // namespace

uint32_t Crc32(const uint8_t* data, size_t size, uint32_t crc) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int bit = 0; bit < 8; ++bit) c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFFU] ^ (crc >> 8);
  return ~crc;
}

bool WritePolicyFile(const std::filesystem::path& path, const PolicySet& set, std::string* error) {
  if (!CheckSet(set, error)) return false;
  const uint64_t n = model::StatesPerSpeed(set.params);
  Writer w;
  w.PutBytes(kMagic.data(), kMagic.size());
  w.Put(kPolicyFileVersion);
  w.Put(kHeaderBytes);
  for (const int32_t f : FieldsOf(set.params)) w.Put(f);
  w.Put(set.model_hash);
  w.Put(static_cast<uint32_t>(set.speeds.size()));
  w.Put(n);
  for (const SpeedSolution& s : set.speeds) {
    w.Put(s.target_speed_mm_s);
    w.Put(s.evaluation_sweeps);
    w.Put(s.improvement_steps);
    w.Put(int32_t{0});
    w.Put(s.solve_seconds);
    w.Put(s.bellman_residual);
    w.PutBytes(s.action.data(), s.action.size());
    w.PutBytes(s.value.data(), s.value.size() * sizeof(double));
  }
  w.Put(Crc32(w.data().data(), w.data().size(), 0));
  std::string why;
  if (!io::WriteFileAtomically(
          path, std::string_view(reinterpret_cast<const char*>(w.data().data()), w.data().size()),
          &why)) {
    SetError(error, why);
    return false;
  }
  return true;
}

namespace {

/// What a policy file's fixed header claims, checked against the model and the file's size.
struct PolicyHeader {
  PolicySet set;  ///< params and model_hash filled, speeds empty
  uint32_t speed_count = 0;
  uint64_t states = 0;
  uint64_t expected_bytes = 0;
};

/// Parses and checks the first kHeaderBytes of a policy file of `file_size` bytes, before
/// anything is allocated from its claims. `name` prefixes every error.
std::optional<PolicyHeader> CheckPolicyHeader(std::span<const uint8_t> header, uint64_t file_size,
                                              const std::string& name, std::string* error) {
  if (file_size < kHeaderBytes + 4 || header.size() < kHeaderBytes) {
    SetError(error, name + ": truncated header (" + std::to_string(file_size) + " bytes)");
    return std::nullopt;
  }
  Reader r(header.first(kHeaderBytes));
  std::array<char, 8> magic{};
  uint32_t version = 0;
  uint32_t header_bytes = 0;
  std::array<int32_t, kParamFields> fields{};
  PolicyHeader h;
  (void)r.GetBytes(magic.data(), magic.size());
  (void)r.Get(&version);
  (void)r.Get(&header_bytes);
  for (int32_t& f : fields) (void)r.Get(&f);
  (void)r.Get(&h.set.model_hash);
  (void)r.Get(&h.speed_count);
  (void)r.Get(&h.states);
  if (magic != kMagic) {
    SetError(error, name + ": not a policy file (bad magic)");
    return std::nullopt;
  }
  if (version != kPolicyFileVersion) {
    SetError(error, name + ": unsupported version " + std::to_string(version) +
                        " (this build reads " + std::to_string(kPolicyFileVersion) + ")");
    return std::nullopt;
  }
  if (header_bytes != kHeaderBytes) {
    SetError(error, name + ": bad header size " + std::to_string(header_bytes));
    return std::nullopt;
  }
  h.set.params = ParamsFromFields(fields);
  const model::ModelStatus status = model::Validate(h.set.params);
  if (status != model::ModelStatus::kOk) {
    SetError(error, name + ": model parameters invalid (ModelStatus " +
                        std::to_string(static_cast<int>(status)) + ")");
    return std::nullopt;
  }
  if (h.set.model_hash != model::ModelHash(h.set.params)) {
    SetError(error, name + ": model hash does not match the parameters");
    return std::nullopt;
  }
  if (h.speed_count != static_cast<uint32_t>(h.set.params.target_speed_count) ||
      h.states != model::StatesPerSpeed(h.set.params)) {
    SetError(error, name + ": speed count or state count disagrees with the model");
    return std::nullopt;
  }
  // Validated params bound states (< 2^28) and speed_count (<= 32): no overflow below.
  h.expected_bytes =
      kHeaderBytes + h.speed_count * (kSpeedHeaderBytes + h.states * (1 + sizeof(double))) + 4;
  if (file_size != h.expected_bytes) {
    SetError(error, name + ": size " + std::to_string(file_size) + " bytes, expected " +
                        std::to_string(h.expected_bytes) +
                        (file_size < h.expected_bytes ? " (truncated)" : ""));
    return std::nullopt;
  }
  return h;
}

}  // namespace

std::optional<PolicySet> ParsePolicyBytes(std::span<const uint8_t> data, const std::string& name,
                                          std::string* error) {
  std::optional<PolicyHeader> h = CheckPolicyHeader(data, data.size(), name, error);
  if (!h) return std::nullopt;
  const auto expected = static_cast<size_t>(h->expected_bytes);
  uint32_t stored_crc = 0;
  std::memcpy(&stored_crc, data.data() + expected - 4, 4);
  if (Crc32(data.data(), expected - 4, 0) != stored_crc) {
    SetError(error, name + ": CRC mismatch (file corrupted)");
    return std::nullopt;
  }
  Reader body(data.subspan(kHeaderBytes, expected - kHeaderBytes));
  PolicySet set = std::move(h->set);
  set.speeds.resize(h->speed_count);
  for (SpeedSolution& s : set.speeds) {
    int32_t reserved = 0;
    (void)body.Get(&s.target_speed_mm_s);
    (void)body.Get(&s.evaluation_sweeps);
    (void)body.Get(&s.improvement_steps);
    (void)body.Get(&reserved);
    (void)body.Get(&s.solve_seconds);
    (void)body.Get(&s.bellman_residual);
    s.action.resize(static_cast<size_t>(h->states));
    s.value.resize(static_cast<size_t>(h->states));
    (void)body.GetBytes(s.action.data(), s.action.size());
    (void)body.GetBytes(s.value.data(), s.value.size() * sizeof(double));
  }
  std::string why;
  if (!CheckSet(set, &why)) {
    SetError(error, name + ": " + why);
    return std::nullopt;
  }
  return set;
}

std::optional<PolicySet> ReadPolicyFile(const std::filesystem::path& path, std::string* error) {
  std::error_code ec;
  const uintmax_t file_size = std::filesystem::file_size(path, ec);
  if (ec) {
    SetError(error, "cannot stat " + path.string() + ": " + ec.message());
    return std::nullopt;
  }
  // The fixed header first: its claimed sizes are checked against the file's size before the
  // payload is read or anything is allocated for it.
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    SetError(error, "cannot open " + path.string());
    return std::nullopt;
  }
  std::vector<uint8_t> data(kHeaderBytes);
  if (file_size >= kHeaderBytes) {
    in.read(reinterpret_cast<char*>(data.data()), kHeaderBytes);
    if (!in) {
      SetError(error, path.string() + ": read error in header");
      return std::nullopt;
    }
  }
  const std::optional<PolicyHeader> h = CheckPolicyHeader(data, file_size, path.string(), error);
  if (!h) return std::nullopt;
  data.resize(static_cast<size_t>(h->expected_bytes));
  in.read(reinterpret_cast<char*>(data.data() + kHeaderBytes),
          static_cast<std::streamsize>(h->expected_bytes - kHeaderBytes));
  if (!in) {
    SetError(error, path.string() + ": read error");
    return std::nullopt;
  }
  return ParsePolicyBytes(data, path.string(), error);
}

}  // namespace mdptrack::solve
