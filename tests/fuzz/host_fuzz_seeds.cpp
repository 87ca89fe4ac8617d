// Writes the seed corpora of the host-tool fuzzers: argv[1] gets a small valid `.policy` file
// and its truncations, argv[2] a few CSV tracks (valid, with a header and comments, and broken).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "pack/synthetic_policy.hpp"
#include "solve/policy_file.hpp"

namespace {

bool WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return static_cast<bool>(out);
}

mdptrack::solve::PolicySet SmallSet() {
  const mdptrack::model::ModelParams p = mdptrack::pack::SmallTestParams();
  mdptrack::solve::PolicySet set;
  set.params = p;
  set.model_hash = mdptrack::model::ModelHash(p);
  const size_t n = mdptrack::model::StatesPerSpeed(p);
  for (int32_t i = 0; i < p.target_speed_count; ++i) {
    mdptrack::solve::SpeedSolution s;
    s.target_speed_mm_s = p.target_speed_mm_s[i];
    for (size_t k = 0; k < n; ++k) {
      s.action.push_back(static_cast<int8_t>(static_cast<int32_t>(k % 5) - 2));
      s.value.push_back(static_cast<double>(k));
    }
    set.speeds.push_back(std::move(s));
  }
  return set;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: host_fuzz_seeds <policy seed dir> <track seed dir>\n");
    return 2;
  }
  const std::filesystem::path policy_dir = argv[1];
  const std::filesystem::path track_dir = argv[2];
  std::filesystem::create_directories(policy_dir);
  std::filesystem::create_directories(track_dir);
  std::string error;
  if (!mdptrack::solve::WritePolicyFile(policy_dir / "small.policy", SmallSet(), &error)) {
    std::fprintf(stderr, "host_fuzz_seeds: %s\n", error.c_str());
    return 1;
  }
  std::ifstream in(policy_dir / "small.policy", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bool ok = true;
  for (const size_t n : {size_t{0}, size_t{100}, size_t{215}, size_t{216}, bytes.size() - 1}) {
    ok = ok &&
         WriteText(policy_dir / ("trunc_" + std::to_string(n) + ".policy"), bytes.substr(0, n));
  }
  std::string track = "t,x,y\n# a comment\n";
  for (int i = 0; i <= 20; ++i) track += std::to_string(i) + "," + std::to_string(3 * i) + ",1.5\n";
  ok = ok && WriteText(track_dir / "valid.csv", track) &&
       WriteText(track_dir / "gap.csv", "0,0,0\n1,1,0\n3,2,0\n") &&
       WriteText(track_dir / "fields.csv", "0,0\n1,1,1,1\n") &&
       WriteText(track_dir / "huge.csv", "0,1e8,0\n1,nan,0\n");
  return ok ? 0 : 1;
}
