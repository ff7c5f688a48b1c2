#pragma once
// PNG plots drawn by gnuplot (Debian's gnuplot-nox, pngcairo terminal): the
// program writes the data and a gnuplot script to a temporary directory and
// runs gnuplot on it; the PNG is renamed into place only when gnuplot succeeds.
#include <complex>
#include <string>
#include <vector>

#include "control/flight_log.h"

namespace tools {

struct PlotSeries {
  std::string label;                ///< legend, e.g. "bullet dt=1/240"
  const control::FlightLog* log;    ///< not owned
};

/// Time histories of the main responses (V, alpha, q, theta, beta/phi/psi,
/// altitude, deflections) of one or more runs, one panel per quantity.
/// Throws std::runtime_error if gnuplot is missing or fails.
void plot_flight(const std::vector<PlotSeries>& series, const std::string& title, const std::string& png_path);

/// A log-log plot of y(x) per named curve (e.g. max error vs step size):
/// data curves as lines with points, reference curves (e.g. a slope-1 guide)
/// as grey dashed lines; both axes span the data (a fifth of a decade beyond
/// it), ticks as 1e-05 etc., the legend right of the plot. Non-positive or
/// non-finite points are left out (no logarithm); a plot with no point left
/// throws std::invalid_argument.
struct XyCurve {
  std::string label;
  std::vector<double> x, y;
  bool reference = false;
};
void plot_loglog(const std::vector<XyCurve>& curves, const std::string& title, const std::string& x_label,
                 const std::string& y_label, const std::string& png_path);

/// A root locus in the s-plane (control/root_locus.h): each branch a line
/// through its closed-loop poles in gain order, the open-loop poles as x, the
/// zeros as o, and the closed-loop poles at chosen gains as filled dots; axes
/// Re(s), Im(s) [rad/s]. When the open-loop poles span more than a decade, a
/// second panel shows +-3 |slowest non-zero pole| around the origin (the
/// phugoid beside the short period). Throws as plot_flight.
struct RootLocusPlot {
  struct Marked {
    std::string label;                         ///< legend, e.g. "K = -0.1"
    std::vector<std::complex<double>> poles;
  };
  std::vector<std::vector<std::complex<double>>> branches;
  std::vector<std::complex<double>> open_loop_poles, zeros;
  std::vector<Marked> marked;
};
void plot_root_locus(const RootLocusPlot& plot, const std::string& title, const std::string& png_path);

/// An upset-recovery map (tools/upset_study.h): one panel per controller, each
/// case a point at (phi0, theta0) [deg], a filled green circle when recovered,
/// a red cross when not (cases differing in other fields overlap; a point is
/// drawn recovered only when all its overlapping cases are). Throws as
/// plot_flight.
struct RecoveryMapPanel {
  std::string title;                      ///< e.g. the controller's name and its recovered fraction
  std::vector<double> phi0_deg, theta0_deg;
  std::vector<bool> recovered;
};
void plot_recovery_map(const std::vector<RecoveryMapPanel>& panels, const std::string& title,
                       const std::string& png_path);

}  // namespace tools
