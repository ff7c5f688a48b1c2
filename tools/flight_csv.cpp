#include "tools/flight_csv.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "aero/rotation.h"
#include "tools/atomic_file.h"

namespace tools {

const std::vector<std::string>& flight_csv_columns() {
  static const std::vector<std::string> cols = {
      "t_s",         "north_m",     "east_m",      "down_m",      "u_m_s",       "v_m_s",
      "w_m_s",       "p_rad_s",     "q_rad_s",     "r_rad_s",     "phi_rad",     "theta_rad",
      "psi_rad",     "V_m_s",       "alpha_rad",   "beta_rad",    "alt_m",       "delta_e_rad",
      "delta_a_rad", "delta_r_rad", "thrust_N",    "gust_u_m_s",  "gust_v_m_s",  "gust_w_m_s"};
  return cols;
}

void write_flight_csv(const control::FlightLog& log, const std::function<void(std::string_view)>& sink) {
  std::string line;
  const auto& cols = flight_csv_columns();
  for (const auto& s : log.samples) {  // checked before anything is written
    if (s.extra.size() != log.extra_columns.size()) {
      throw std::logic_error("flight_csv: a sample has " + std::to_string(s.extra.size()) + " extra values for " +
                             std::to_string(log.extra_columns.size()) + " extra columns");
    }
  }
  for (size_t i = 0; i < cols.size(); ++i) line += (i ? "," : "") + cols[i];
  for (const std::string& c : log.extra_columns) line += "," + c;
  line += "\n";
  sink(line);
  char buf[32];
  for (const auto& s : log.samples) {
    const aero::EulerAngles e = aero::euler_from_quaternion(s.state.q_NB);
    const double row[] = {s.t_s,
                          s.state.p_N_m.x(), s.state.p_N_m.y(), s.state.p_N_m.z(),
                          s.state.v_B_m_s.x(), s.state.v_B_m_s.y(), s.state.v_B_m_s.z(),
                          s.state.w_B_rad_s.x(), s.state.w_B_rad_s.y(), s.state.w_B_rad_s.z(),
                          e.phi_rad, e.theta_rad, e.psi_rad,
                          s.air.V_m_s, s.air.alpha_rad, s.air.beta_rad, s.state.altitude_m(),
                          s.deflections.delta_e_rad, s.deflections.delta_a_rad, s.deflections.delta_r_rad,
                          s.deflections.thrust_N,
                          s.gust_B_m_s.x(), s.gust_B_m_s.y(), s.gust_B_m_s.z()};
    line.clear();
    for (size_t i = 0; i < std::size(row); ++i) {
      std::snprintf(buf, sizeof buf, "%.17g", row[i] == 0.0 ? 0.0 : row[i]);  // no "-0"
      line += (i ? "," : "");
      line += buf;
    }
    for (const double x : s.extra) {
      std::snprintf(buf, sizeof buf, "%.17g", x == 0.0 ? 0.0 : x);
      line += ",";
      line += buf;
    }
    line += "\n";
    sink(line);
  }
}

std::string flight_csv(const control::FlightLog& log) {
  std::string out;
  write_flight_csv(log, [&out](std::string_view row) { out += row; });
  return out;
}

void write_flight_csv_file(const control::FlightLog& log, const std::string& path) {
  AtomicFile f(path);
  write_flight_csv(log, [&f](std::string_view row) { f.write(row); });
  f.commit();
}

int CsvTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::out_of_range("CSV has no column '" + name + "'");
  return static_cast<int>(it - columns.begin());
}

CsvTable parse_csv(const std::string& text) {
  CsvTable t;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("empty CSV");
  std::istringstream header(line);
  for (std::string c; std::getline(header, c, ',');) t.columns.push_back(c);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) row.push_back(std::stod(c));
    if (row.size() != t.columns.size()) throw std::runtime_error("CSV row has the wrong number of cells");
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace tools
