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

// "// model hash ..., N bytes, format version V, header CRC-32 ..., payload CRC-32 ...\n".
std::string Provenance(std::span<const uint8_t> blob) {
  table::TableHeader h{};
  const bool parsed = table::ParseHeader(blob, &h);
  return "// model hash " + Hex(parsed ? h.model_hash : 0, 16) + ", " +
         std::to_string(blob.size()) + " bytes, format version " +
         std::to_string(parsed ? h.version : 0) + ", header CRC-32 " +
         Hex(parsed ? h.header_crc : 0, 8) + ", payload CRC-32 " +
         Hex(parsed ? h.payload_crc : 0, 8) + ".\n";
}

// The array initialiser's lines: 16 bytes per line, "    0x4d, 0x44, ...,\n".
std::string ArrayBody(std::span<const uint8_t> blob) {
  std::string s;
  for (size_t i = 0; i < blob.size(); i += 16) {
    s += "   ";
    for (size_t j = i; j < blob.size() && j < i + 16; ++j) {
      char buf[8];
      std::snprintf(buf, sizeof buf, " 0x%02x,", blob[j]);
      s += buf;
    }
    s += "\n";
  }
  return s;
}

std::string Upper(const std::string& text) {
  std::string out;
  for (const char c : text)
    out.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
  return out;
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
  std::string s = Notice(n) + Provenance(blob);
  s += "#include \"" + n.stem + ".hpp\"\n\n";
  s += "namespace mdptrack::tables {\nnamespace {\n\n";
  s += "__attribute__((section(\".tables\"), aligned(" + std::to_string(table::kBlobAlignBytes) +
       "))) const uint8_t kBlob[" + std::to_string(blob.size()) + "] = {\n";
  s += ArrayBody(blob);
  s += "};\n\n}  // namespace\n\n";
  s += "std::span<const uint8_t> " + n.function + "() { return {kBlob, sizeof kBlob}; }\n\n";
  s += "}  // namespace mdptrack::tables\n";
  return s;
}

std::string GenerateTableHpp(const GeneratedNames& n) {
  std::string s = Notice(n);
  s += "#pragma once\n\n#include <cstdint>\n#include <span>\n\nnamespace mdptrack::tables {\n\n";
  s += "/// The packed table blob (lib/table format), in flash section .tables, " +
       std::to_string(table::kBlobAlignBytes) + "-byte aligned.\n";
  s += "/// Load it with mdptrack::table::Load before use.\n";
  s += "[[nodiscard]] std::span<const uint8_t> " + n.function + "();\n\n";
  s += "}  // namespace mdptrack::tables\n";
  return s;
}

bool IsCTableName(const std::string& name) {
  if (name.empty() || name.size() > 64 || name[0] < 'a' || name[0] > 'z') return false;
  for (const char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

std::string GenerateTableC(std::span<const uint8_t> blob, const GeneratedNames& n) {
  std::string s = Notice(n) + Provenance(blob);
  s += "#include \"" + n.stem + ".h\"\n\n";
  s += "__attribute__((section(\".tables." + n.stem + "\"), aligned(" +
       std::to_string(table::kBlobAlignBytes) + "), used)) static const uint8_t kBlob[" +
       std::to_string(blob.size()) + "] = {\n";
  s += ArrayBody(blob);
  s += "};\n\n";
  s += "const uint8_t* mdptrack_" + n.stem + "_data(void) { return kBlob; }\n\n";
  s += "size_t mdptrack_" + n.stem + "_size(void) { return sizeof kBlob; }\n";
  return s;
}

std::string GenerateTableH(const GeneratedNames& n) {
  const std::string guard = "MDPTRACK_TABLES_" + Upper(n.stem) + "_H_";
  std::string s = Notice(n);
  s += "#ifndef " + guard + "\n#define " + guard +
       "\n\n#include <stddef.h>\n#include <stdint.h>\n\n";
  s += "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
  s += "/* The packed table blob (lib/table format), in flash section .tables." + n.stem + ", " +
       std::to_string(table::kBlobAlignBytes) + "-byte aligned; pass both to\n" +
       " * mdptrack_tracker_init. */\n";
  s += "const uint8_t* mdptrack_" + n.stem + "_data(void);\n";
  s += "size_t mdptrack_" + n.stem + "_size(void);\n\n";
  s += "#ifdef __cplusplus\n}\n#endif\n\n#endif /* " + guard + " */\n";
  return s;
}

}  // namespace mdptrack::pack
