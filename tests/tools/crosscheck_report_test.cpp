// The cross-check's printed summary and its log-log plot (tools/crosscheck_report.h,
// tools/plot.h), on a hand-made result whose errors are known.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tools/crosscheck.h"
#include "tools/crosscheck_report.h"
#include "tools/plot.h"

namespace {

// Bullet with error 2 dt in every longitudinal state and exactly 0 in the
// lateral ones (a symmetric manoeuvre): observed order 1 for the first, no
// order at all for the second.
tools::CrosscheckResult first_order_result() {
  tools::CrosscheckResult r;
  r.body = "test";
  for (double dt : {1.0 / 60, 1.0 / 120, 1.0 / 240}) {
    tools::CrosscheckRun run;
    run.engine = "bullet";
    run.dt_s = dt;
    for (const std::string& q : tools::crosscheck_quantities()) run.max_abs_error[q] = 0.0;
    for (const char* q : {"u_m_s", "w_m_s", "q_rad_s", "theta_rad", "down_m"}) run.max_abs_error[q] = 2.0 * dt;
    r.runs.push_back(run);
  }
  for (const std::string& q : tools::crosscheck_quantities()) {
    const bool lateral = r.runs.front().max_abs_error.at(q) == 0.0;
    // log(e_i / e_i+1) / log(dt_i / dt_i+1) = 1 for e = 2 dt; NaN (0 / 0) for e = 0
    r.observed_order["bullet"][q] = lateral ? std::vector<double>{std::nan(""), std::nan("")}
                                            : std::vector<double>{1.0, 1.0};
  }
  return r;
}

std::string printed(const tools::CrosscheckResult& r) {
  std::ostringstream os;
  tools::print_crosscheck(os, r);
  return os.str();
}

std::string order_line(const std::string& text) {
  std::istringstream is(text);
  for (std::string line; std::getline(is, line);)
    if (line.find("order") != std::string::npos && line.rfind("bullet", 0) == 0) return line;
  return {};
}

TEST(CrosscheckReport, PrintsTheOrderOfEachStateAndADashWhereThereIsNoErrorToMeasure) {
  const std::string line = order_line(printed(first_order_result()));
  ASSERT_FALSE(line.empty());
  EXPECT_EQ(line.find("nan"), std::string::npos) << line;
  // Columns u, w, q, theta, p, r, phi, psi, down: 1 for the five with error 2 dt, '-' for the four lateral.
  std::istringstream is(line);
  std::string engine, word;
  is >> engine >> word;
  std::vector<std::string> cells;
  for (std::string c; is >> c && c != "(mean";) cells.push_back(c);
  ASSERT_EQ(cells.size(), 9u) << line;
  const std::vector<std::string> expected = {"1", "1", "1", "1", "-", "-", "-", "-", "1"};
  EXPECT_EQ(cells, expected) << line;
}

bool is_png(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::filesystem::path scratch(const std::string& name) {  // per process: parallel test runs do not collide
  return std::filesystem::temp_directory_path() / ("aerobullet_" + std::to_string(::getpid()) + "_" + name);
}

TEST(CrosscheckReport, PlotsAPngWithTheFirstOrderGuide) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const std::filesystem::path png = scratch("crosscheck_report_test.png");
  std::filesystem::remove(png);
  tools::plot_crosscheck(first_order_result(), "test", png.string());
  EXPECT_TRUE(is_png(png));
  std::filesystem::remove(png);
}

TEST(PlotLoglog, RefusesAPlotWithNoPositiveFinitePointAndWritesNothing) {
  const std::filesystem::path png = scratch("plot_loglog_test.png");
  std::filesystem::remove(png);
  const std::vector<tools::XyCurve> curves = {{"zero", {0.01, 0.02}, {0.0, 0.0}},
                                              {"nan", {std::nan(""), 0.01}, {1.0, -1.0}}};
  EXPECT_THROW(tools::plot_loglog(curves, "t", "x", "y", png.string()), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(png));
}

TEST(PlotLoglog, LeavesOutTheNonPositivePointsOfACurveAndPlotsTheRest) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const std::filesystem::path png = scratch("plot_loglog_rest.png");
  std::filesystem::remove(png);
  const std::vector<tools::XyCurve> curves = {{"some", {0.01, 0.02, 0.04}, {0.0, 1e-3, 2e-3}},
                                              {"none", {0.01}, {-1.0}}};
  tools::plot_loglog(curves, "t", "x", "y", png.string());
  EXPECT_TRUE(is_png(png));
  std::filesystem::remove(png);
}

}  // namespace

namespace {

TEST(CrosscheckReport, APlotOfOnlyZeroErrorsIsRefusedWithTheReasonAndNoFile) {
  tools::CrosscheckResult r = first_order_result();
  for (auto& run : r.runs)
    for (auto& [q, e] : run.max_abs_error) e = 0.0;
  const std::filesystem::path png = scratch("crosscheck_zero.png");
  std::filesystem::remove(png);
  try {
    tools::plot_crosscheck(r, "test", png.string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("exactly 0"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(png));
}

}  // namespace
