#pragma once
/// CSV tracks, the summary CSV and gnuplot figures (the paper's Figs. 6-10) of a batch.

#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "sim/batch.hpp"

namespace mdptrack::sim {

/// Writes the per-step CSV of one run: t_s,target_x_m,target_y_m,obs_x_m,obs_y_m,uav_x_m,
/// uav_y_m,uav_heading_rad,distance_m,heading_change_rad,wind_x_m_s,wind_y_m_s (obs empty on a
/// dropout; the wind is the true wind at t_s, 0 in still air).
[[nodiscard]] bool WriteTrackCsv(std::ostream& out, const RunResult& run);

/// WriteTrackCsv into the file `path`, whole or not at all (io::WriteFileAtomically).
[[nodiscard]] bool WriteTrackCsv(const std::filesystem::path& path, const RunResult& run,
                                 std::string* error);

/// `text` as a gnuplot single-quoted string: quotes doubled, control characters as spaces, so
/// a scenario, controller or file name cannot end the string or the line it is written in.
[[nodiscard]] std::string GnuplotQuoted(std::string_view text);

/// What WriteOutputs wrote.
struct WrittenOutputs {
  std::vector<std::filesystem::path> pngs;  ///< PNGs gnuplot drew.
  bool write_failed = false;  ///< A CSV or script could not be written (the log says which).
};

/// Writes track_<scenario>_<controller>.csv for every cell's first run, table2.csv, and the
/// gnuplot scripts; runs gnuplot (pngcairo, else png) when it is installed. Track figures lay
/// their panels out in rows at equal aspect (one scale for x and y in each panel), with the
/// title and key above each plot area, and in wind an arrow along the run's mean wind. Figures:
/// fig6.png (straight targets, `primary`), fig7/8/9.png (cycloid, arrowhead, zigzag with
/// `primary`), fig10.png (rafi and heuristic on the three paths), distance_<scenario>.png
/// (distance over time, every controller). Figures whose scenarios were not run are skipped.
/// Every file is written whole or not at all; gnuplot is started without a shell, in `dir`.
/// `log` gets one line per problem (a missing gnuplot or a failed plot is not a write failure).
[[nodiscard]] WrittenOutputs WriteOutputs(const BatchResult& result,
                                          const std::filesystem::path& dir,
                                          const std::string& primary, std::string* log);

}  // namespace mdptrack::sim
