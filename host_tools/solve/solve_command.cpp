#include "solve/solve_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "config/default_paths.hpp"
#include "config/model_config.hpp"
#include "io/output_file.hpp"
#include "solve/policy_file.hpp"
#include "solve/solver.hpp"

namespace mdptrack::solve {
namespace {

struct SolveArgs {
  std::string config_path = config::DefaultConfigPath().string();
  std::string out_path;
  int32_t threads = 0;
  /// Refuse a model whose solve would need more bytes than this; 0 = the machine's physical
  /// memory.
  uint64_t max_memory_bytes = 0;
  bool model_hash_only = false;
};

/// The machine's physical memory in bytes (sysconf), or 0 when it cannot be told.
uint64_t PhysicalMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_bytes = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_bytes <= 0) return 0;
  return static_cast<uint64_t>(pages) * static_cast<uint64_t>(page_bytes);
}

double Gib(uint64_t bytes) { return static_cast<double>(bytes) / static_cast<double>(1ULL << 30); }

void DrawProgress(int32_t done, int32_t total) {
  constexpr int32_t kWidth = 30;
  const int32_t filled = total > 0 ? done * kWidth / total : kWidth;
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(kWidth - filled), '.');
  std::fprintf(stderr, "\rsolve [%s] %d/%d speeds", bar.c_str(), done, total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

int RunSolve(const SolveArgs& args) {
  std::string error;
  if (args.model_hash_only) {
    // Loads and validates the config only: what a build checks to reuse a policy it has.
    const auto params = config::LoadModelConfig(args.config_path, &error);
    if (!params) {
      std::fprintf(stderr, "mdptrack solve: %s\n", error.c_str());
      return 2;
    }
    std::printf("0x%016" PRIx64 "\n", model::ModelHash(*params));
    return io::FlushStandardOutput("mdptrack solve") ? 0 : 1;
  }
  if (args.out_path.empty()) {
    std::fprintf(stderr, "mdptrack solve: --out is required\n");
    return 2;
  }
  // The output is checked before the solve: the same file as the config, or a folder that
  // does not exist or cannot be written, is refused at once.
  std::vector<io::NamedPath> inputs;
  inputs.push_back({"--config", args.config_path});
  std::vector<io::NamedPath> outputs;
  outputs.push_back({"--out", args.out_path});
  if (!io::CheckDistinctOutputs(inputs, outputs, &error) ||
      !io::CheckWritableFile(args.out_path, &error)) {
    std::fprintf(stderr, "mdptrack solve: %s\n", error.c_str());
    return 2;
  }
  const auto params = config::LoadModelConfig(args.config_path, &error);
  if (!params) {
    std::fprintf(stderr, "mdptrack solve: %s\n", error.c_str());
    return 2;
  }
  // The cost is estimated from the model before anything is allocated: a model that would
  // not fit is refused at once instead of failing (or swapping) hours later.
  const uint64_t limit_bytes =
      args.max_memory_bytes != 0 ? args.max_memory_bytes : PhysicalMemoryBytes();
  const uint64_t need_bytes = EstimateSolveMemoryBytes(*params, args.threads);
  if (limit_bytes != 0 && need_bytes > limit_bytes) {
    std::fprintf(stderr,
                 "mdptrack solve: %s needs about %.2f GiB (%d speeds x %" PRIu64
                 " states), above the memory limit of %.2f GiB (%s); use a coarser grid, fewer "
                 "headings or speeds, or --max-memory\n",
                 args.config_path.c_str(), Gib(need_bytes), params->target_speed_count,
                 static_cast<uint64_t>(model::StatesPerSpeed(*params)), Gib(limit_bytes),
                 args.max_memory_bytes != 0 ? "--max-memory" : "this machine's memory");
    return 2;
  }
  SolveOptions options;
  options.threads = args.threads;
  if (isatty(STDERR_FILENO) != 0) {
    options.progress = DrawProgress;
    DrawProgress(0, params->target_speed_count);
  }
  const auto start = std::chrono::steady_clock::now();
  const auto set = SolveAll(*params, options, &error);
  if (!set) {
    std::fprintf(stderr, "mdptrack solve: %s\n", error.c_str());
    return 1;
  }
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WritePolicyFile(args.out_path, *set, &error)) {
    std::fprintf(stderr, "mdptrack solve: %s\n", error.c_str());
    return 1;
  }
  for (const SpeedSolution& s : set->speeds) {
    std::printf("speed %6.2f m/s: %7.3f s, %4d sweeps, %3d improvement steps, residual %.2e m\n",
                static_cast<double>(s.target_speed_mm_s) * 1e-3, s.solve_seconds,
                s.evaluation_sweeps, s.improvement_steps, s.bellman_residual);
  }
  std::printf("wrote %s: %d speeds x %zu states, model hash 0x%016" PRIx64 ", %.3f s\n",
              args.out_path.c_str(), params->target_speed_count, model::StatesPerSpeed(*params),
              set->model_hash, total_s);
  return io::FlushStandardOutput("mdptrack solve") ? 0 : 1;
}

}  // namespace

void RegisterSolveCommand(CLI::App& app) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* cmd = app.add_subcommand(
      "solve", "Solve the grid MDP for every target speed and write a .policy file");
  cmd->add_option("--config", args->config_path, "Model config JSON (tables/configs/...)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out_path, "Output policy file (required unless --model-hash)");
  cmd->add_flag("--model-hash", args->model_hash_only,
                "Print the config's model hash (0x + 16 hex digits) and solve nothing");
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 64));
  cmd->add_option("--max-memory", args->max_memory_bytes,
                  "Refuse a model whose solve needs more memory than this (bytes, or with a "
                  "K/M/G suffix, powers of 1024; default: the machine's memory)")
      ->transform(CLI::AsSizeValue(false));
  cmd->callback([args] {
    const int rc = RunSolve(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace mdptrack::solve
