#include "tools/plot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

#include "tools/atomic_file.h"
#include "tools/flight_csv.h"
#include "tools/interrupt.h"

namespace tools {
namespace {

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string templ = (std::filesystem::temp_directory_path() / "aerobullet-plot-XXXXXX").string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("cannot create a temporary directory");
    path = templ;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

void run_gnuplot(const TempDir& dir, const std::string& script, const std::string& png_path) {
  const std::filesystem::path tmp_png = dir.path / "out.png";
  const std::filesystem::path script_path = dir.path / "plot.gp";
  std::ofstream(script_path) << "set terminal pngcairo noenhanced size 1400,1000 font 'sans,10'\nset output "
                             << quoted(tmp_png.string()) << "\n" << script;
  // posix_spawnp, not std::system: system() ignores SIGINT in the caller while
  // gnuplot runs, so a Ctrl-C sent to aerobullet alone would be lost.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string err_path = (dir.path / "err").string();
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  std::string arg0 = "gnuplot", arg1 = script_path.string();
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  int wstatus = 0;
  bool ok = spawned == 0;
  if (ok) {
    while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
    }
    ok = WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0;
  }
  throw_if_interrupted("no plot written to '" + png_path + "'");  // the staged PNG goes with the TempDir
  if (!ok || !std::filesystem::exists(tmp_png)) {
    std::ifstream err(dir.path / "err");
    std::string first;
    std::getline(err, first);
    if (spawned != 0) first = std::strerror(spawned);
    throw std::runtime_error("gnuplot failed writing '" + png_path + "'" + (first.empty() ? "" : ": " + first) +
                             " (is gnuplot installed? apt-get install gnuplot-nox)");
  }
  // Written by write_file_atomically (tools/atomic_file.h), not renamed from
  // the temporary folder: a symlink stays a link, a device or FIFO is written
  // in place instead of replaced, and a temporary folder on another file
  // system needs no special case.
  std::ifstream png(tmp_png, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(png)), std::istreambuf_iterator<char>());
  if (!png.good() && !png.eof()) throw std::runtime_error("cannot read gnuplot's PNG for '" + png_path + "'");
  write_file_atomically(png_path, bytes);
}

}  // namespace

void plot_flight(const std::vector<PlotSeries>& series, const std::string& title, const std::string& png_path) {
  TempDir dir;
  std::vector<std::string> files;
  for (size_t i = 0; i < series.size(); ++i) {
    const std::string f = (dir.path / ("run" + std::to_string(i) + ".csv")).string();
    std::ofstream csv(f, std::ios::binary);
    write_flight_csv(*series[i].log, [&csv](std::string_view row) { csv << row; });  // streamed: no 190 MB string
    if (!csv.flush()) throw std::runtime_error("cannot stage the data of '" + png_path + "' in " + dir.path.string());
    files.push_back(f);
  }
  struct Panel {
    const char* title;
    const char* ylabel;
    std::vector<std::pair<std::string, std::string>> columns;  // (expression, suffix)
  };
  const std::vector<Panel> panels = {
      {"airspeed", "V [m/s]", {{"$14", ""}}},
      {"angle of attack", "alpha [deg]", {{"$15*180/pi", ""}}},
      {"pitch rate", "q [deg/s]", {{"$9*180/pi", ""}}},
      {"pitch attitude", "theta [deg]", {{"$12*180/pi", ""}}},
      {"lateral angles", "[deg]", {{"$16*180/pi", " beta"}, {"$11*180/pi", " phi"}, {"$13*180/pi", " psi"}}},
      {"altitude", "h [m]", {{"$17", ""}}},
      {"surfaces", "[deg]", {{"$18*180/pi", " de"}, {"$19*180/pi", " da"}, {"$20*180/pi", " dr"}}},
      {"thrust", "T [N]", {{"$21", ""}}},
  };
  std::ostringstream gp;
  gp << "set datafile separator ','\nset key top right font ',8'\nset grid\n"
     << "set multiplot layout 4,2 title " << quoted(title) << "\n";
  for (const Panel& p : panels) {
    gp << "set title " << quoted(p.title) << "\nset xlabel 't [s]'\nset ylabel " << quoted(p.ylabel) << "\nplot ";
    bool first = true;
    for (size_t i = 0; i < files.size(); ++i) {
      for (const auto& [expr, suffix] : p.columns) {
        gp << (first ? "" : ", ") << quoted(files[i]) << " every ::1 using 1:(" << expr << ") with lines title "
           << quoted(series[i].label + suffix);
        first = false;
      }
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  run_gnuplot(dir, gp.str(), png_path);
}

void plot_loglog(const std::vector<XyCurve>& curves, const std::string& title, const std::string& x_label,
                 const std::string& y_label, const std::string& png_path) {
  const auto plottable = [](double x, double y) { return std::isfinite(x) && std::isfinite(y) && x > 0 && y > 0; };
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL, y_lo = HUGE_VAL, y_hi = -HUGE_VAL;
  for (const XyCurve& c : curves) {
    for (size_t j = 0; j < c.x.size() && j < c.y.size(); ++j) {
      if (!plottable(c.x[j], c.y[j])) continue;
      x_lo = std::min(x_lo, c.x[j]);
      x_hi = std::max(x_hi, c.x[j]);
      y_lo = std::min(y_lo, c.y[j]);
      y_hi = std::max(y_hi, c.y[j]);
    }
  }
  if (!(x_lo <= x_hi)) throw std::invalid_argument("plot_loglog: no positive finite point to plot");
  std::vector<double> xs;  // the distinct x of the data curves: labelled when few (a dt list)
  for (const XyCurve& c : curves)
    for (size_t j = 0; j < c.x.size() && j < c.y.size(); ++j)
      if (!c.reference && plottable(c.x[j], c.y[j])) xs.push_back(c.x[j]);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  const double margin = std::pow(10.0, 0.2);  // a fifth of a decade each side
  TempDir dir;
  std::ostringstream gp;
  gp.precision(17);
  gp << "set logscale xy\nset grid xtics ytics mxtics mytics lc rgb '#dddddd'\n"
     << "set key outside right top Left reverse\nset rmargin 28\n"
     << "set format x '%.4g'\nset format y '%.0e'\n"
     << "set xrange [" << x_lo / margin << ":" << x_hi * margin << "]\n"
     << "set yrange [" << y_lo / margin << ":" << y_hi * margin << "]\n"
     ;
  if (!xs.empty() && xs.size() <= 8) {
    gp << "set xtics (";
    for (size_t i = 0; i < xs.size(); ++i) gp << (i ? ", " : "") << xs[i];
    gp << ")\n";
  }
  gp << "set title " << quoted(title) << "\nset xlabel " << quoted(x_label) << "\nset ylabel " << quoted(y_label)
     << "\nplot ";
  bool first = true;
  for (size_t i = 0; i < curves.size(); ++i) {
    std::string name = "c";  // piecewise, as above
    name += std::to_string(i);
    name += ".dat";
    const std::string f = (dir.path / name).string();
    std::ofstream out(f);
    out.precision(17);
    size_t points = 0;
    for (size_t j = 0; j < curves[i].x.size() && j < curves[i].y.size(); ++j) {
      if (!plottable(curves[i].x[j], curves[i].y[j])) continue;
      out << curves[i].x[j] << " " << curves[i].y[j] << "\n";
      ++points;
    }
    if (points == 0) continue;
    gp << (first ? "" : ", ") << quoted(f) << " using 1:2 "
       << (curves[i].reference ? "with lines dt 2 lw 1.5 lc rgb '#808080'" : "with linespoints lw 1.5 ps 1.2")
       << " title " << quoted(curves[i].label);
    first = false;
  }
  gp << "\n";
  run_gnuplot(dir, gp.str(), png_path);
}

void plot_root_locus(const RootLocusPlot& plot, const std::string& title, const std::string& png_path) {
  TempDir dir;
  const auto write_points = [&dir](const std::string& name, const std::vector<std::complex<double>>& pts) {
    std::string f = (dir.path / name).string();
    std::ofstream out(f);
    out.precision(17);
    for (const auto& p : pts) out << p.real() << " " << p.imag() << "\n";
    return f;
  };
  // Branches as gnuplot data blocks ("index i"), separated by two blank lines.
  const std::string branches = (dir.path / "branches.dat").string();
  {
    std::ofstream out(branches);
    out.precision(17);
    for (const auto& b : plot.branches) {
      for (const auto& p : b) out << p.real() << " " << p.imag() << "\n";
      out << "\n\n";
    }
  }
  std::vector<std::string> clauses;
  if (!plot.branches.empty()) {
    clauses.push_back("for [i=0:" + std::to_string(plot.branches.size() - 1) + "] " + quoted(branches) +
                      " index i using 1:2 with lines lw 1.5 title (i == 0 ? 'loci' : '')");
  }
  if (!plot.open_loop_poles.empty()) {
    clauses.push_back(quoted(write_points("poles.dat", plot.open_loop_poles)) +
                      " using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb 'black' title 'open-loop poles'");
  }
  if (!plot.zeros.empty()) {
    clauses.push_back(quoted(write_points("zeros.dat", plot.zeros)) +
                      " using 1:2 with points pt 6 ps 2.5 lw 2 lc rgb 'black' title 'zeros'");
  }
  const char* colors[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
  for (size_t i = 0; i < plot.marked.size(); ++i) {
    clauses.push_back(quoted(write_points("marked" + std::to_string(i) + ".dat", plot.marked[i].poles)) +
                      " using 1:2 with points pt 7 ps 1.8 lc rgb '" + colors[i % 5] + "' title " +
                      quoted(plot.marked[i].label));
  }
  if (clauses.empty()) throw std::invalid_argument("plot_root_locus: nothing to plot");
  std::string plot_cmd = "plot ";
  for (size_t i = 0; i < clauses.size(); ++i) plot_cmd += (i ? ", \\\n  " : "") + clauses[i];
  plot_cmd += "\n";

  // Aircraft loci span decades (short period ~1 rad/s, phugoid ~0.05 rad/s):
  // a second panel zooms on the slowest open-loop pole when the largest is
  // more than 10 times farther from the origin.
  double small = 0.0, large = 0.0;
  for (const auto& p : plot.open_loop_poles) {
    const double r = std::abs(p);
    large = std::max(large, r);
    if (r > 1e-9 && (small == 0.0 || r < small)) small = r;
  }
  const bool zoom = small > 0.0 && large > 10.0 * small;
  std::ostringstream gp;
  gp << "set grid\nset key below font ',9'\nset xzeroaxis lt -1\nset yzeroaxis lt -1\n"
     << "set xlabel 'Re(s) [rad/s]'\nset ylabel 'Im(s) [rad/s]'\n";
  if (zoom) {
    gp << "set multiplot layout 1,2 title " << quoted(title) << "\nset title 'all branches'\n" << plot_cmd;
    std::ostringstream range;
    range.precision(6);
    range << "[" << -3.0 * small << ":" << 3.0 * small << "]";
    gp << "set title 'near the origin'\nset xrange " << range.str() << "\nset yrange " << range.str() << "\n"
       << plot_cmd << "unset multiplot\n";
  } else {
    gp << "set title " << quoted(title) << "\n" << plot_cmd;
  }
  run_gnuplot(dir, gp.str(), png_path);
}

void plot_recovery_map(const std::vector<RecoveryMapPanel>& panels, const std::string& title,
                       const std::string& png_path) {
  if (panels.empty()) throw std::invalid_argument("plot_recovery_map: no panels");
  TempDir dir;
  std::ostringstream gp;
  gp << "set multiplot layout 1," << panels.size() << " title " << quoted(title) << "\n"
     << "set grid\nset xlabel 'phi0 [deg]'\nset ylabel 'theta0 [deg] (offset from trim)'\nset key outside bottom\n"
     << "set offsets graph 0.08, graph 0.08, graph 0.08, graph 0.08\n";
  for (size_t i = 0; i < panels.size(); ++i) {
    const RecoveryMapPanel& p = panels[i];
    // A point is recovered only when every case at it is.
    std::map<std::pair<double, double>, bool> at;
    for (size_t k = 0; k < p.recovered.size(); ++k) {
      auto [it, fresh] = at.emplace(std::make_pair(p.phi0_deg[k], p.theta0_deg[k]), p.recovered[k]);
      if (!fresh) it->second = it->second && p.recovered[k];
    }
    std::string base = "m";  // piecewise, as above
    base += std::to_string(i);
    const std::string yes = (dir.path / (base + "_yes.dat")).string(), no = (dir.path / (base + "_no.dat")).string();
    std::ofstream oy(yes), on(no);
    oy.precision(17);
    on.precision(17);
    oy << "nan nan\n";  // never an empty file (gnuplot refuses one)
    on << "nan nan\n";
    for (const auto& [xy, ok] : at) (ok ? oy : on) << xy.first << " " << xy.second << "\n";
    gp << "set title " << quoted(p.title) << "\nplot " << quoted(yes)
       << " using 1:2 with points pt 7 ps 2 lc rgb '#1a9850' title 'recovered', " << quoted(no)
       << " using 1:2 with points pt 2 ps 2 lw 2 lc rgb '#d73027' title 'not recovered'\n";
  }
  gp << "unset multiplot\n";
  run_gnuplot(dir, gp.str(), png_path);
}

}  // namespace tools
