#pragma once
// CSV of a flight log: a header of named columns with units, one row per
// logged sample, numbers with 17 significant digits (round-trip exact, so two
// identical runs give byte-identical files).
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "control/flight_log.h"

namespace tools {

/// The column names, in order (t_s, north_m, ..., thrust_N, plus the gust);
/// a log's extra_columns follow them (e.g. phi_est_rad, ... of a camera-fed run).
const std::vector<std::string>& flight_csv_columns();

std::string flight_csv(const control::FlightLog& log);

/// The same bytes as flight_csv, handed to `sink` a row at a time (a 1-hour
/// log at every 0.01 s step is ~190 MB of text: streamed to an AtomicFile it
/// never exists whole in memory).
void write_flight_csv(const control::FlightLog& log, const std::function<void(std::string_view)>& sink);

/// write_flight_csv into `path`, whole or not at all (tools/atomic_file.h).
/// Throws std::runtime_error naming the path and the reason.
void write_flight_csv_file(const control::FlightLog& log, const std::string& path);

/// Reads a CSV written by flight_csv back (for tests and plots).
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  ///< throws std::out_of_range
};
CsvTable parse_csv(const std::string& text);

}  // namespace tools
