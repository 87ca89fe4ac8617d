#include "pack/generated_cpp.hpp"

#include <cctype>
#include <cinttypes>
#include <cstdio>

#include "mdptrack/table/table_format.hpp"

namespace mdptrack::pack {
namespace {

std::string Hex(uint64_t v, int digits) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%0*" PRIx64, digits, v);
  return buf;
}

std::string Notice(const GeneratedNames& n) {
  return "// GENERATED FILE, DO NOT EDIT. Made by `" + n.command + "`\n" + "// from config " +
         n.config + " (packed table format of lib/table).\n";
}

}  // namespace

std::string FunctionNameForStem(const std::string& stem) {
  std::string out;
  bool upper = true;
  for (const char c : stem) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0) {
      upper = true;
      continue;
    }
    out.push_back(upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c);
    upper = false;
  }
  return out + "Blob";
}

std::string GenerateTableCpp(std::span<const uint8_t> blob, const GeneratedNames& n) {
  table::TableHeader h{};
  const bool parsed = table::ParseHeader(blob, &h);
  std::string s = Notice(n);
  s += "// model hash " + Hex(parsed ? h.model_hash : 0, 16) + ", " + std::to_string(blob.size()) +
       " bytes, format version " + std::to_string(parsed ? h.version : 0) + ", header CRC-32 " +
       Hex(parsed ? h.header_crc : 0, 8) + ", payload CRC-32 " +
       Hex(parsed ? h.payload_crc : 0, 8) + ".\n";
  s += "#include \"" + n.stem + ".hpp\"\n\n";
  s += "namespace mdptrack::tables {\nnamespace {\n\n";
  s += "__attribute__((section(\".tables\"), aligned(16))) const uint8_t kBlob[" +
       std::to_string(blob.size()) + "] = {\n";
  for (size_t i = 0; i < blob.size(); i += 16) {
    s += "   ";
    for (size_t j = i; j < blob.size() && j < i + 16; ++j) {
      char buf[8];
      std::snprintf(buf, sizeof buf, " 0x%02x,", blob[j]);
      s += buf;
    }
    s += "\n";
  }
  s += "};\n\n}  // namespace\n\n";
  s += "std::span<const uint8_t> " + n.function + "() { return {kBlob, sizeof kBlob}; }\n\n";
  s += "}  // namespace mdptrack::tables\n";
  return s;
}

std::string GenerateTableHpp(const GeneratedNames& n) {
  std::string s = Notice(n);
  s += "#pragma once\n\n#include <cstdint>\n#include <span>\n\nnamespace mdptrack::tables {\n\n";
  s += "/// The packed table blob (lib/table format), in flash section .tables, 16-byte aligned.\n";
  s += "/// Load it with mdptrack::table::Load before use.\n";
  s += "[[nodiscard]] std::span<const uint8_t> " + n.function + "();\n\n";
  s += "}  // namespace mdptrack::tables\n";
  return s;
}

}  // namespace mdptrack::pack
