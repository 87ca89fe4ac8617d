#include "pack/generated_cpp.hpp"

#include <CppUTest/TestHarness.h>

#include <string>
#include <vector>

#include "pack/encoder.hpp"
#include "pack/synthetic_policy.hpp"

namespace mdptrack::pack {
namespace {

std::vector<uint8_t> SmallBlob() {
  const model::ModelParams p = SmallTestParams();
  std::vector<SpeedActions> set;
  for (int32_t s = 0; s < p.target_speed_count; ++s) set.push_back(SyntheticSpeedActions(p, s, 4));
  return EncodeTable(p, set).blob;
}

GeneratedNames Names() {
  GeneratedNames n;
  n.stem = "small";
  n.function = FunctionNameForStem(n.stem);
  n.command = "mdptrack pack --policy small.policy --config small.json";
  n.config = "small.json";
  return n;
}

// The array initialiser of a generated source holds every byte of `blob`, in order, and
// nothing after it.
void CheckEveryByteInOrder(const std::string& source, const std::vector<uint8_t>& blob) {
  size_t at = source.find("= {\n");
  CHECK(at != std::string::npos);
  for (const uint8_t b : blob) {
    at = source.find("0x", at);
    CHECK(at != std::string::npos);
    LONGS_EQUAL(b, std::stoi(source.substr(at + 2, 2), nullptr, 16));
    at += 4;
  }
  CHECK_EQUAL(std::string::npos, source.find("0x", at));
}

}  // namespace

TEST_GROUP(GeneratedCpp){};

TEST(GeneratedCpp, FunctionNamesFollowTheStem) {
  STRCMP_EQUAL("Table1Blob", FunctionNameForStem("table1").c_str());
  STRCMP_EQUAL("FineGrid6mBlob", FunctionNameForStem("fine_grid-6m").c_str());
}

TEST(GeneratedCpp, FirstLineIsTheNoticeWithCommandConfigAndHash) {
  const std::vector<uint8_t> blob = SmallBlob();
  const std::string cpp = GenerateTableCpp(blob, Names());
  CHECK_EQUAL(0U, cpp.find("// GENERATED FILE, DO NOT EDIT. Made by `mdptrack pack --policy"));
  CHECK(cpp.find("small.json") < cpp.find('\n', cpp.find('\n') + 1));
  char hash[32];
  std::snprintf(hash, sizeof hash, "0x%016llx",
                static_cast<unsigned long long>(model::ModelHash(SmallTestParams())));
  CHECK(cpp.find(hash) != std::string::npos);
  CHECK(cpp.find("__attribute__((section(\".tables\"), aligned(16))) const uint8_t") !=
        std::string::npos);
  CHECK(cpp.find("std::span<const uint8_t> SmallBlob()") != std::string::npos);
}

TEST(GeneratedCpp, ArrayHoldsEveryByteInOrder) {
  const std::vector<uint8_t> blob = SmallBlob();
  const std::string cpp = GenerateTableCpp(blob, Names());
  CheckEveryByteInOrder(cpp, blob);
}

TEST(GeneratedCpp, OutputIsDeterministic) {
  const std::vector<uint8_t> blob = SmallBlob();
  STRCMP_EQUAL(GenerateTableCpp(blob, Names()).c_str(),
               GenerateTableCpp(SmallBlob(), Names()).c_str());
  const std::string hpp = GenerateTableHpp(Names());
  CHECK(hpp.find("[[nodiscard]] std::span<const uint8_t> SmallBlob();") != std::string::npos);
}

TEST_GROUP(GeneratedC){};

// The C form: the same notice and bytes, the blob in its own .tables.<stem> section with the
// generated alignment, and the two accessors declared and defined with C linkage.
TEST(GeneratedC, SourceAndHeaderCarryTheBlobAndTheAccessors) {
  const std::vector<uint8_t> blob = SmallBlob();
  const std::string c = GenerateTableC(blob, Names());
  CHECK_EQUAL(0U, c.find("// GENERATED FILE, DO NOT EDIT. Made by `mdptrack pack --policy"));
  CHECK(c.find("#include \"small.h\"") != std::string::npos);
  CHECK(c.find("__attribute__((section(\".tables.small\"), aligned(16), used)) static const "
               "uint8_t kBlob[" +
               std::to_string(blob.size()) + "]") != std::string::npos);
  CHECK(c.find("const uint8_t* mdptrack_small_data(void) { return kBlob; }") != std::string::npos);
  CHECK(c.find("size_t mdptrack_small_size(void) { return sizeof kBlob; }") != std::string::npos);
  CheckEveryByteInOrder(c, blob);  // as in the C++ form
  const std::string h = GenerateTableH(Names());
  CHECK(h.find("#ifndef MDPTRACK_TABLES_SMALL_H_") != std::string::npos);
  CHECK(h.find("extern \"C\" {") != std::string::npos);
  CHECK(h.find("const uint8_t* mdptrack_small_data(void);") != std::string::npos);
  CHECK(h.find("size_t mdptrack_small_size(void);") != std::string::npos);
  STRCMP_EQUAL(c.c_str(), GenerateTableC(SmallBlob(), Names()).c_str());
}

TEST(GeneratedC, OnlyCNamesNameATable) {
  for (const char* good : {"a", "table1", "fast_uav", "x_2"}) CHECK(IsCTableName(good));
  for (const char* bad : {"", "1table", "_t", "Table", "fast-uav", "a b", "a.b"}) {
    CHECK_FALSE(IsCTableName(bad));
  }
  CHECK(IsCTableName(std::string(64, 'a')));
  CHECK_FALSE(IsCTableName(std::string(65, 'a')));
}

}  // namespace mdptrack::pack
