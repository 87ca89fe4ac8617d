// Benchmark of the offline solver: the Table I set (13 speeds) and one 6 m-grid speed.
// Prints per-speed figures and the headline keys solve_table1_total_s and
// solve_6m_grid_per_speed_s. Optional argument: worker threads (default: all cores).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "mdptrack/model/model_params.hpp"
#include "solve/solver.hpp"

namespace {

using mdptrack::model::ModelParams;
using mdptrack::solve::SolveOptions;

double LoadAverage() {
  double load = -1.0;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
    std::fclose(f);
  }
  return load;
}

}  // namespace

int main(int argc, char** argv) {
  SolveOptions options;
  if (argc > 1) options.threads = std::atoi(argv[1]);
  std::printf("load_average_1min_before: %.2f\n", LoadAverage());

  const ModelParams table1 = mdptrack::model::Table1Params();
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  std::string error;
  const auto set = mdptrack::solve::SolveAll(table1, options, &error);
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!set) {
    std::fprintf(stderr, "solve_bench: %s\n", error.c_str());
    return 1;
  }
  for (const auto& s : set->speeds) {
    std::printf("speed %5.1f m/s: %6.3f s, %4d sweeps, %3d improvement steps, residual %.2e m\n",
                static_cast<double>(s.target_speed_mm_s) * 1e-3, s.solve_seconds,
                s.evaluation_sweeps, s.improvement_steps, s.bellman_residual);
  }
  // CPU seconds of all threads: a load-independent figure (others may share the cores).
  std::printf("solve_table1_cpu_s: %.3f\n",
              static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
  std::printf("solve_table1_total_s: %.3f\n", total_s);

  // 6 m cells over the same 700 m extent: 117 x 117 vertices x 64 headings.
  ModelParams fine = table1;
  fine.cell_mm = 6000;
  fine.grid_vertices_x = 117;
  fine.grid_vertices_y = 117;
  fine.target_speed_count = 1;
  for (int32_t& v : fine.target_speed_mm_s) v = 0;
  fine.target_speed_mm_s[0] = 6000;
  const auto fine_solution = mdptrack::solve::SolveSpeed(fine, 6000, options, &error);
  if (!fine_solution) {
    std::fprintf(stderr, "solve_bench: %s\n", error.c_str());
    return 1;
  }
  std::printf(
      "6 m grid, speed 6.0 m/s: %zu states, %d sweeps, %d improvement steps, "
      "residual %.2e m\n",
      fine_solution->value.size(), fine_solution->evaluation_sweeps,
      fine_solution->improvement_steps, fine_solution->bellman_residual);
  std::printf("solve_6m_grid_per_speed_s: %.3f\n", fine_solution->solve_seconds);
  std::printf("load_average_1min_after: %.2f\n", LoadAverage());
  return 0;
}
