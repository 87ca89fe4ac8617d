// Writes the seed corpus of the table fuzzers into the directory argv[1]: the committed Table I
// table (argv[2]), a small synthetic table, its truncations and single-byte corruptions.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "pack/synthetic_policy.hpp"

namespace {

bool Write(const std::string& path, const std::vector<uint8_t>& bytes, size_t n) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(n));
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: table_fuzz_seeds <out dir> <table1.bin>\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::ifstream in(argv[2], std::ios::binary);
  const std::vector<uint8_t> table1((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
  const std::vector<uint8_t> small =
      mdptrack::pack::SyntheticTableBlob(mdptrack::pack::SmallTestParams(), 7);
  bool ok = Write(dir + "/table1.bin", table1, table1.size()) &&
            Write(dir + "/small.bin", small, small.size());
  for (const size_t n : {size_t{0}, size_t{16}, size_t{287}, size_t{288}, size_t{300},
                         small.size() / 2, small.size() - 1}) {
    ok = ok && Write(dir + "/small_trunc_" + std::to_string(n) + ".bin", small, n);
  }
  for (const size_t at : {size_t{0}, size_t{20}, size_t{300}, small.size() - 5}) {
    std::vector<uint8_t> bad = small;
    bad[at] = static_cast<uint8_t>(bad[at] ^ 0x5A);
    ok = ok && Write(dir + "/small_flip_" + std::to_string(at) + ".bin", bad, bad.size());
  }
  return ok ? 0 : 1;
}
