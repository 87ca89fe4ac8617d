#include "sim/output.hpp"

#include <cstdio>
#include <sstream>

#include "io/output_file.hpp"
#include "io/process.hpp"

namespace mdptrack::sim {
namespace {

namespace fs = std::filesystem;

std::string TrackFile(const std::string& scenario, const std::string& controller) {
  std::string s = "track_" + scenario + "_" + controller + ".csv";
  for (char& c : s) {
    if (c == ':' || c == '/') c = '_';
  }
  return s;
}

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

/// One panel: the target path, the UAV path, dots every 5 s (as in the paper's figures).
std::string Panel(const std::string& file, const std::string& title) {
  std::ostringstream os;
  os << "set title " << GnuplotQuoted(title) << "\n"
     << "plot " << GnuplotQuoted(file)
     << " using 2:3 with lines lw 2 lc rgb '#d62728' title 'target', \\\n"
     << "     '' using 6:7 with lines lw 1 lc rgb '#1f77b4' title 'UAV', \\\n"
     << "     '' every 5 using 6:7 with points pt 7 ps 0.4 lc rgb '#1f77b4' notitle, \\\n"
     << "     '' every 5 using 2:3 with points pt 7 ps 0.4 lc rgb '#d62728' notitle\n";
  return os.str();
}

bool TerminalAvailable(const fs::path& gnuplot, const char* name) {
  return io::RunProgram({gnuplot.string(), "-e", std::string("set terminal ") + name}, {}, true) ==
         0;
}

}  // namespace

std::string GnuplotQuoted(std::string_view text) {
  std::string q = "'";
  for (const char c : text) {
    if (c == '\'') {
      q += "''";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      q += ' ';
    } else {
      q += c;
    }
  }
  q += '\'';
  return q;
}

bool WriteTrackCsv(const fs::path& path, const RunResult& run, std::string* error) {
  return io::WriteFileAtomically(
      path, [&run](std::ostream& out) { return WriteTrackCsv(out, run); }, error);
}

bool WriteTrackCsv(std::ostream& out, const RunResult& run) {
  out << "t_s,target_x_m,target_y_m,obs_x_m,obs_y_m,uav_x_m,uav_y_m,uav_heading_rad,distance_m,"
         "heading_change_rad\n";
  for (const auto& s : run.steps) {
    out << Num(s.t_s) << ',' << Num(s.target_m.x) << ',' << Num(s.target_m.y) << ',';
    if (s.obs_m)
      out << Num(s.obs_m->x) << ',' << Num(s.obs_m->y);
    else
      out << ',';
    out << ',' << Num(s.uav.position_m.x) << ',' << Num(s.uav.position_m.y) << ','
        << Num(s.uav.heading_rad) << ',' << Num(s.distance_m) << ',' << Num(s.heading_change_rad)
        << '\n';
  }
  return static_cast<bool>(out);
}

WrittenOutputs WriteOutputs(const BatchResult& r, const fs::path& dir, const std::string& primary,
                            std::string* log) {
  WrittenOutputs written;
  std::string error;
  auto note = [&](const std::string& line) {
    if (log) *log += line + "\n";
  };
  if (!io::PrepareOutputFolder(dir, &error)) {
    note(error);
    written.write_failed = true;
    return written;
  }
  auto write = [&](const fs::path& path, std::string_view bytes) {
    if (!io::WriteFileAtomically(path, bytes, &error)) {
      note(error);
      written.write_failed = true;
      return false;
    }
    return true;
  };
  for (const auto& c : r.cells) {
    if (c.first_run.steps.empty()) continue;
    if (!WriteTrackCsv(dir / TrackFile(c.scenario, c.controller), c.first_run, &error)) {
      note(error);
      written.write_failed = true;
    }
  }
  {
    std::ostringstream t;
    t << "scenario,controller,rmse_mean_m,rmse_std_m,mean_distance_m,within_c_max,us_per_step,"
         "seeds\n";
    for (const auto& c : r.cells) {
      t << c.scenario << ',' << c.controller << ',' << Num(c.rmse_m.mean) << ','
        << Num(c.rmse_m.std) << ',' << Num(c.mean_distance_m.mean) << ','
        << Num(c.within_c_max.mean) << ',' << Num(c.compute_us_per_step) << ',' << c.per_seed.size()
        << '\n';
    }
    write(dir / "table2.csv", t.str());
  }
  auto have = [&](const std::string& s, const std::string& c) {
    const CellResult* cell = r.Find(s, c);
    return cell != nullptr && !cell->first_run.steps.empty();
  };
  struct Figure {
    std::string name;
    int rows;
    int cols;
    int width_px;
    int height_px;
    std::vector<std::pair<std::string, std::string>> panels;  // scenario, controller
  };
  std::vector<Figure> figures;
  figures.push_back(
      {"fig6",
       1,
       3,
       1500,
       560,
       {{"straight1.3", primary}, {"straight4.0", primary}, {"straight11.0", primary}}});
  figures.push_back({"fig7", 1, 1, 1200, 560, {{"cycloid", primary}}});
  figures.push_back({"fig8", 1, 1, 1000, 800, {{"arrowhead", primary}}});
  figures.push_back({"fig9", 1, 1, 1200, 560, {{"zigzag", primary}}});
  figures.push_back({"fig10",
                     2,
                     3,
                     1800,
                     1000,
                     {{"cycloid", "rafi"},
                      {"arrowhead", "rafi"},
                      {"zigzag", "rafi"},
                      {"cycloid", "heuristic"},
                      {"arrowhead", "heuristic"},
                      {"zigzag", "heuristic"}}});
  const std::optional<fs::path> gnuplot = io::FindProgram("gnuplot");
  const std::string terminal =
      gnuplot && TerminalAvailable(*gnuplot, "pngcairo") ? "pngcairo" : "png";
  if (!gnuplot) note("gnuplot not found: wrote CSV and .gp scripts only");
  std::vector<std::string> scripts;
  for (const auto& f : figures) {
    bool all = true;
    for (const auto& [s, c] : f.panels) all = all && have(s, c);
    if (!all) continue;
    std::ostringstream gp;
    gp << "# Generated by mdptrack sim: " << f.name << "\n"
       << "set terminal " << terminal << " size " << f.width_px << "," << f.height_px << "\n"
       << "set output " << GnuplotQuoted(f.name + ".png") << "\n"
       << "set datafile separator ','\nset key top left\nset size ratio -1\n"
       << "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset grid\n";
    if (f.rows * f.cols > 1) gp << "set multiplot layout " << f.rows << "," << f.cols << "\n";
    for (const auto& [s, c] : f.panels) {
      const CellResult* cell = r.Find(s, c);
      gp << Panel(TrackFile(s, c), s + ", " + c + " (RMSE " + Num(cell->rmse_m.mean) + " m)");
    }
    if (f.rows * f.cols > 1) gp << "unset multiplot\n";
    if (write(dir / (f.name + ".gp"), gp.str())) scripts.push_back(f.name);
  }
  for (const auto& sc : r.scenarios) {
    std::ostringstream gp;
    const std::string name = "distance_" + TrackFile(sc.name, "x").substr(6);
    const std::string base = name.substr(0, name.size() - 6);  // drop "_x.csv"
    gp << "# Generated by mdptrack sim: distance over time\n"
       << "set terminal " << terminal << " size 900,420\n"
       << "set output " << GnuplotQuoted(base + ".png") << "\n"
       << "set datafile separator ','\nset key outside right\nset grid\n"
       << "set xlabel 't (s)'\nset ylabel 'UAV-target distance (m)'\n"
       << "set title " << GnuplotQuoted(sc.name) << "\nplot ";
    bool first = true;
    for (const auto& c : r.cells) {
      if (c.scenario != sc.name || c.first_run.steps.empty()) continue;
      gp << (first ? "" : ", \\\n     ") << GnuplotQuoted(TrackFile(c.scenario, c.controller))
         << " using 1:9 with lines title " << GnuplotQuoted(c.controller);
      first = false;
    }
    gp << "\n";
    if (first) continue;
    if (write(dir / (base + ".gp"), gp.str())) scripts.push_back(base);
  }
  if (!gnuplot) return written;
  for (const auto& s : scripts) {
    // gnuplot runs in `dir` (the scripts name their files relative to it), started with an
    // argument vector: no shell sees the folder or file names.
    if (io::RunProgram({gnuplot->string(), "./" + s + ".gp"}, dir, true) == 0) {
      written.pngs.push_back(dir / (s + ".png"));
    } else {
      note("gnuplot failed on " + s + ".gp");
    }
  }
  return written;
}

}  // namespace mdptrack::sim
