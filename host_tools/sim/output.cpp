#include "sim/output.hpp"

#include <algorithm>
#include <cmath>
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

/// One panel of a track figure: its data, its extent (padded) and its title.
struct PanelView {
  std::string file;
  std::string title;
  double x0_m = 0.0, x1_m = 1.0, y0_m = 0.0, y1_m = 1.0;
  Vec2 wind_m_s;  ///< Mean true wind of the run (zero: still air, no arrow).
  [[nodiscard]] double Aspect() const { return (x1_m - x0_m) / (y1_m - y0_m); }
};

PanelView ViewOf(const std::string& file, const std::string& title, const RunResult& run) {
  PanelView v;
  v.file = file;
  v.title = title;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  Vec2 wind{};
  for (const auto& s : run.steps) {
    for (const Vec2 p : {s.target_m, s.uav.position_m}) {
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y);
      y1 = std::max(y1, p.y);
    }
    wind = wind + s.wind_m_s;
  }
  if (!run.steps.empty()) wind = (1.0 / static_cast<double>(run.steps.size())) * wind;
  // A margin of 4% of the larger side and at least 100 m per side, so no path touches the
  // frame and a nearly straight track still has a visible height.
  const double pad = std::max(0.04 * std::max(x1 - x0, y1 - y0), 20.0);
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const double hx = std::max(0.5 * (x1 - x0) + pad, 100.0);
  const double hy = std::max(0.5 * (y1 - y0) + pad, 100.0);
  v.x0_m = cx - hx;
  v.x1_m = cx + hx;
  v.y0_m = cy - hy;
  v.y1_m = cy + hy;
  v.wind_m_s = Norm(wind) > 1e-9 ? wind : Vec2{};
  return v;
}

/// Where a panel's plot area sits on the page, in pixels from the top left.
struct PanelBox {
  double left_px, top_px, width_px, height_px;
};

struct PageLayout {
  int width_px = 0;
  int height_px = 0;
  std::vector<PanelBox> boxes;
};

// Page margins around each plot area: tic labels and the axis label on the left and below;
// the title and the key above, outside the data.
constexpr double kLeftPx = 78.0, kRightPx = 24.0, kTopPx = 52.0, kBottomPx = 50.0;
constexpr double kMaxPlotHeightPx = 620.0;  // a single tall panel (arrowhead) stays on a page
constexpr double kMinRowHeightPx = 300.0;   // below this a row takes no further panel

/// Rows of panels with one metre per pixel scale inside each panel (equal aspect): a row's
/// panels share its height, their widths follow their aspects and fill the page width; a
/// panel joins the current row while the row stays at least kMinRowHeightPx tall. Each row
/// is centred.
PageLayout LayOut(const std::vector<PanelView>& views, int page_width_px) {
  PageLayout page;
  page.width_px = page_width_px;
  const double usable_px = page_width_px;
  auto row_height = [&](const std::vector<size_t>& row) {
    double aspect_sum = 0.0;
    for (const size_t i : row) aspect_sum += views[i].Aspect();
    const double plot_px = usable_px - static_cast<double>(row.size()) * (kLeftPx + kRightPx);
    return std::min(plot_px / aspect_sum, kMaxPlotHeightPx);
  };
  std::vector<std::vector<size_t>> rows;
  for (size_t i = 0; i < views.size(); ++i) {
    if (!rows.empty()) {
      std::vector<size_t> wider = rows.back();
      wider.push_back(i);
      if (row_height(wider) >= kMinRowHeightPx) {
        rows.back() = std::move(wider);
        continue;
      }
    }
    rows.push_back({i});
  }
  page.boxes.resize(views.size());
  double top_px = 0.0;
  for (const auto& row : rows) {
    const double h = std::floor(row_height(row));
    double total_px = 0.0;
    for (const size_t i : row) total_px += kLeftPx + kRightPx + std::floor(views[i].Aspect() * h);
    double left_px = std::floor(0.5 * (usable_px - total_px));
    for (const size_t i : row) {
      const double w = std::floor(views[i].Aspect() * h);
      page.boxes[i] = {left_px + kLeftPx, top_px + kTopPx, w, h};
      left_px += kLeftPx + w + kRightPx;
    }
    top_px += kTopPx + h + kBottomPx;
  }
  page.height_px = static_cast<int>(top_px);
  return page;
}

/// One panel: the target path, the UAV path, dots every 5 s (as in the paper's figures), the
/// title and the key above the plot area, and in wind an arrow along the mean wind.
std::string PanelScript(const PanelView& v, const PanelBox& b, const PageLayout& page) {
  const double w = page.width_px;
  const double h = page.height_px;
  auto sx = [&](double px) { return Num(px / w); };
  auto sy = [&](double px) { return Num(1.0 - px / h); };
  // The data range matches the box exactly at one scale for both axes (equal aspect).
  const double m_per_px = (v.x1_m - v.x0_m) / b.width_px;
  const double cy = 0.5 * (v.y0_m + v.y1_m);
  const double y0 = cy - 0.5 * b.height_px * m_per_px;
  const double y1 = cy + 0.5 * b.height_px * m_per_px;
  std::ostringstream os;
  os << "set lmargin at screen " << sx(b.left_px) << "\n"
     << "set rmargin at screen " << sx(b.left_px + b.width_px) << "\n"
     << "set tmargin at screen " << sy(b.top_px) << "\n"
     << "set bmargin at screen " << sy(b.top_px + b.height_px) << "\n"
     << "set xrange [" << Num(v.x0_m) << ":" << Num(v.x1_m) << "]\n"
     << "set yrange [" << Num(y0) << ":" << Num(y1) << "]\n"
     << "set xlabel 'x (m)' offset 0,0.5\nset ylabel 'y (m)' offset 1,0\nunset title\n"
     << "set label 1 " << GnuplotQuoted(v.title) << " at screen " << sx(b.left_px) << ", screen "
     << sy(b.top_px - 30.0) << " left front\n"
     << "set key at screen " << sx(b.left_px + b.width_px) << ", screen " << sy(b.top_px - 4.0)
     << " right bottom horizontal samplen 2 noopaque nobox\n";
  os << "unset arrow\n";
  const double wind_m_s = Norm(v.wind_m_s);
  if (wind_m_s > 0.0) {
    // 40 px long, in the plot's top right corner, drawn in metres so its direction is true;
    // its label to its left.
    const double len_m = 40.0 * m_per_px;
    const Vec2 d = (len_m / wind_m_s) * v.wind_m_s;
    const double cx = v.x1_m - 32.0 * m_per_px;
    const double cyw = y1 - 32.0 * m_per_px;
    char wind_text[64];
    std::snprintf(wind_text, sizeof wind_text, "wind %.1f m/s", wind_m_s);
    os << "set arrow 1 from " << Num(cx - 0.5 * d.x) << "," << Num(cyw - 0.5 * d.y) << " to "
       << Num(cx + 0.5 * d.x) << "," << Num(cyw + 0.5 * d.y)
       << " head filled size screen 0.012,25 lw 2 lc rgb '#2ca02c' front\n"
       << "set label 2 " << GnuplotQuoted(wind_text) << " at " << Num(cx - 26.0 * m_per_px) << ","
       << Num(cyw) << " right front tc rgb '#2ca02c'\n";
  } else {
    os << "unset label 2\n";
  }
  os << "plot " << GnuplotQuoted(v.file)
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
         "heading_change_rad,wind_x_m_s,wind_y_m_s\n";
  for (const auto& s : run.steps) {
    out << Num(s.t_s) << ',' << Num(s.target_m.x) << ',' << Num(s.target_m.y) << ',';
    if (s.obs_m)
      out << Num(s.obs_m->x) << ',' << Num(s.obs_m->y);
    else
      out << ',';
    out << ',' << Num(s.uav.position_m.x) << ',' << Num(s.uav.position_m.y) << ','
        << Num(s.uav.heading_rad) << ',' << Num(s.distance_m) << ',' << Num(s.heading_change_rad)
        << ',' << Num(s.wind_m_s.x) << ',' << Num(s.wind_m_s.y) << '\n';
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
    int width_px;
    std::vector<std::pair<std::string, std::string>> panels;  // scenario, controller
  };
  const std::vector<Figure> figures = {
      {"fig6",
       1500,
       {{"straight1.3", primary}, {"straight4.0", primary}, {"straight11.0", primary}}},
      {"fig7", 1200, {{"cycloid", primary}}},
      {"fig8", 1000, {{"arrowhead", primary}}},
      {"fig9", 1200, {{"zigzag", primary}}},
      // Paired by path, so each row holds one path's two panels when they fit side by side.
      {"fig10",
       1600,
       {{"cycloid", "rafi"},
        {"cycloid", "heuristic"},
        {"arrowhead", "rafi"},
        {"arrowhead", "heuristic"},
        {"zigzag", "rafi"},
        {"zigzag", "heuristic"}}}};
  const std::optional<fs::path> gnuplot = io::FindProgram("gnuplot");
  const std::string terminal =
      gnuplot && TerminalAvailable(*gnuplot, "pngcairo") ? "pngcairo" : "png";
  if (!gnuplot) note("gnuplot not found: wrote CSV and .gp scripts only");
  std::vector<std::string> scripts;
  for (const auto& f : figures) {
    bool all = true;
    for (const auto& [s, c] : f.panels) all = all && have(s, c);
    if (!all) continue;
    std::vector<PanelView> views;
    for (const auto& [s, c] : f.panels) {
      const CellResult* cell = r.Find(s, c);
      char rmse[32];
      std::snprintf(rmse, sizeof rmse, "%.2f", cell->rmse_m.mean);
      views.push_back(
          ViewOf(TrackFile(s, c), s + ", " + c + " (RMSE " + rmse + " m)", cell->first_run));
    }
    const PageLayout page = LayOut(views, f.width_px);
    std::ostringstream gp;
    gp << "# Generated by mdptrack sim: " << f.name << "\n"
       << "set terminal " << terminal << " size " << page.width_px << "," << page.height_px << "\n"
       << "set output " << GnuplotQuoted(f.name + ".png") << "\n"
       << "set datafile separator ','\nset grid\nset multiplot\n";
    for (size_t i = 0; i < views.size(); ++i) gp << PanelScript(views[i], page.boxes[i], page);
    gp << "unset multiplot\n";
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
