#pragma once
/// CSV tracks, the summary CSV and gnuplot figures (the paper's Figs. 6-10) of a batch.

#include <filesystem>
#include <string>
#include <vector>

#include "sim/batch.hpp"

namespace mdptrack::sim {

/// Writes the per-step CSV of one run: t_s,target_x_m,target_y_m,obs_x_m,obs_y_m,uav_x_m,
/// uav_y_m,uav_heading_rad,distance_m,heading_change_rad (obs empty on a dropout).
[[nodiscard]] bool WriteTrackCsv(const std::filesystem::path& path, const RunResult& run);

/// Writes track_<scenario>_<controller>.csv for every cell's first run, table2.csv, and the
/// gnuplot scripts; runs gnuplot (pngcairo, else png) when it is installed. Figures:
/// fig6.png (straight targets, `primary`), fig7/8/9.png (cycloid, arrowhead, zigzag with
/// `primary`), fig10.png (rafi and heuristic on the three paths), distance_<scenario>.png
/// (distance over time, every controller). Figures whose scenarios were not run are skipped.
/// Returns a list of the written PNG paths; `log` gets one line per problem.
std::vector<std::filesystem::path> WriteOutputs(const BatchResult& result,
                                                const std::filesystem::path& dir,
                                                const std::string& primary, std::string* log);

}  // namespace mdptrack::sim
