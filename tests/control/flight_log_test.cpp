// control::append_derived_columns (control/flight_log.h): one value per sample
// per column, after the columns a log already has; bad names refused whole.
#include "control/flight_log.h"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

namespace {

control::FlightLog log_of_two_samples() {
  control::FlightLog log;
  for (double alpha : {0.1, 0.2}) {
    control::FlightSample s;
    s.state.p_N_m = {0, 0, -304.8};
    s.air = {100, alpha, 0};
    s.extra = {7.0};  // a column the log already has (e.g. a camera's)
    log.samples.push_back(s);
  }
  log.extra_columns = {"camera"};
  return log;
}

TEST(AppendDerivedColumns, AppendsOneValuePerSampleAfterTheExistingColumns) {
  control::FlightLog log = log_of_two_samples();
  control::append_derived_columns(log, {"alpha_deg", "alt_ft"});
  EXPECT_EQ(log.extra_columns, (std::vector<std::string>{"camera", "alpha_deg", "alt_ft"}));
  ASSERT_EQ(log.samples[1].extra.size(), 3u);
  EXPECT_EQ(log.samples[1].extra[0], 7.0);
  EXPECT_NEAR(log.samples[0].extra[1], 0.1 * 180 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(log.samples[1].extra[1], 0.2 * 180 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(log.samples[1].extra[2], 1000.0, 1e-9);  // 304.8 m
}

TEST(AppendDerivedColumns, AnUnknownOrRepeatedNameIsRefusedAndTheLogIsUnchanged) {
  control::FlightLog log = log_of_two_samples();
  EXPECT_THROW(control::append_derived_columns(log, {"alpha_deg", "alpha_degs"}), std::invalid_argument);
  EXPECT_THROW(control::append_derived_columns(log, {"camera"}), std::invalid_argument);
  EXPECT_THROW(control::append_derived_columns(log, {"alt_ft", "alt_ft"}), std::invalid_argument);
  control::append_derived_columns(log, {"mach"});
  EXPECT_THROW(control::append_derived_columns(log, {"mach"}), std::invalid_argument);
  EXPECT_EQ(log.extra_columns, (std::vector<std::string>{"camera", "mach"}));
  EXPECT_EQ(log.samples[0].extra.size(), 2u);
}

}  // namespace
