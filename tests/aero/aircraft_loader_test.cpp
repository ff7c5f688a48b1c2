// Tests for aero/aircraft_loader.h: the shipped aircraft files load with the
// right conversions and derivatives, and bad files fail with messages that
// name the file, the line, the field and the reason.
#include "aero/aircraft_loader.h"
#include "tests/test_constants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "aero/atmosphere.h"
#include "aero/derivative_normalization.h"

#ifndef AEROBULLET_SOURCE_DIR
#define AEROBULLET_SOURCE_DIR "."
#endif

namespace aero {
namespace {

using D = DimensionalDerivatives;

std::string source_path(const std::string& rel) { return std::string(AEROBULLET_SOURCE_DIR) + "/" + rel; }


// ---- shipped files ------------------------------------------------------------------------------

TEST(AircraftLoader, LoadsThesisF4cInCookForm) {
  const Aircraft ac = load_aircraft(source_path("worlds/aircraft/f4c.yaml"));
  EXPECT_EQ(ac.form, AeroForm::CookDimensionless);
  EXPECT_FALSE(ac.coefficients.has_value());
  EXPECT_NE(ac.name.find("F-4C"), std::string::npos);
  EXPECT_DOUBLE_EQ(ac.mass.mass_kg, 17642);
  EXPECT_DOUBLE_EQ(ac.mass.Ixx_kg_m2, 33898);
  EXPECT_DOUBLE_EQ(ac.mass.Iyy_kg_m2, 165669);
  EXPECT_DOUBLE_EQ(ac.mass.Izz_kg_m2, 189496);
  EXPECT_DOUBLE_EQ(ac.mass.Ixz_kg_m2, 2952);
  EXPECT_DOUBLE_EQ(ac.geometry.S_m2, 49.239);
  EXPECT_DOUBLE_EQ(ac.geometry.cbar_m, 4.889);
  EXPECT_DOUBLE_EQ(ac.geometry.b_m, 11.787);
  EXPECT_DOUBLE_EQ(ac.reference.altitude_m, 10668);
  EXPECT_DOUBLE_EQ(ac.reference.V_m_s, 178);
  EXPECT_DOUBLE_EQ(ac.reference.alpha_rad, 0.164);
  EXPECT_DOUBLE_EQ(ac.reference.gamma_rad, 0);
  EXPECT_DOUBLE_EQ(ac.reference.density_kg_m3, 0.3809);  // the thesis's density, not ISA's
  EXPECT_NEAR(isa1976(10668).rho_kg_m3, 0.38046, 1e-5);  // what ISA 1976 would have given
  EXPECT_DOUBLE_EQ(ac.thrust.reference_N, 0);
  EXPECT_DOUBLE_EQ(ac.thrust.X_per_N, 1);
  EXPECT_NEAR(ac.limits.elevator.min_rad, -25 * kDeg, 1e-12);
  EXPECT_NEAR(ac.limits.rudder.max_rad, 30 * kDeg, 1e-12);
  EXPECT_NEAR(ac.limits.aileron.rate_rad_s, 60 * kDeg, 1e-12);
  // The thesis's z_w = Z_w / (m - Z_wdot) = -0.2953 (example 5.4).
  const double zw = ac.derivatives.wrt_state(D::Z, D::W) / (ac.mass.mass_kg - ac.derivatives.wrt_wdot(D::Z));
  EXPECT_NEAR(zw, -0.2953, 0.5e-4);
  // Thrust column: X per newton.
  EXPECT_DOUBLE_EQ(ac.derivatives.wrt_control(D::X, D::THRUST), 1.0);
}

TEST(AircraftLoader, LoadsNelsonNavionInUsUnits) {
  const Aircraft ac = load_aircraft(source_path("worlds/aircraft/navion.yaml"));
  ASSERT_EQ(ac.form, AeroForm::Coefficients);
  ASSERT_TRUE(ac.coefficients.has_value());
  // W = 2750 lbf -> m = W / g0 = 85.47 slug = 1247.38 kg
  EXPECT_NEAR(ac.mass.mass_kg, 1247.379, 1e-3);
  EXPECT_NEAR(ac.mass.mass_kg / (4.4482216152605 / 0.3048), 85.47, 0.01);
  // slug ft^2 -> kg m^2: 1.3558179 each
  EXPECT_NEAR(ac.mass.Ixx_kg_m2, 1048 * 1.35581795, 1e-3);
  EXPECT_NEAR(ac.mass.Iyy_kg_m2, 3000 * 1.35581795, 1e-3);
  EXPECT_NEAR(ac.mass.Izz_kg_m2, 3530 * 1.35581795, 1e-3);
  EXPECT_DOUBLE_EQ(ac.mass.Ixz_kg_m2, 0);
  EXPECT_NEAR(ac.geometry.S_m2, 17.0942, 1e-4);
  EXPECT_NEAR(ac.geometry.cbar_m, 1.73736, 1e-5);
  EXPECT_NEAR(ac.geometry.b_m, 10.18032, 1e-5);
  EXPECT_NEAR(ac.reference.V_m_s, 53.6448, 1e-4);
  EXPECT_DOUBLE_EQ(ac.reference.altitude_m, 0);
  EXPECT_DOUBLE_EQ(ac.reference.alpha_rad, 0);
  EXPECT_NEAR(ac.reference.density_kg_m3, 1.225, 1e-4);  // ISA sea level (no override in the file)
  EXPECT_NEAR(ac.thrust.reference_N, 339 * 4.4482216152605, 1e-9);
  EXPECT_NEAR(ac.thrust.max_N, 460 * 4.4482216152605, 1e-9);
  EXPECT_DOUBLE_EQ(ac.coefficients->CLa, 4.44);
  EXPECT_DOUBLE_EQ(ac.coefficients->Cmadot, -4.36);
  EXPECT_NEAR(ac.coefficients->alpha_max_rad, 15 * kDeg, 1e-12);
  EXPECT_NEAR(ac.limits.elevator.max_rad, 25 * kDeg, 1e-12);

  // The derivatives are those of the coefficients at the reference ...
  const D expect = dimensional_from_coefficients(*ac.coefficients, ac.geometry, ac.reference, ac.thrust);
  EXPECT_TRUE(ac.derivatives.wrt_state.isApprox(expect.wrt_state));
  EXPECT_TRUE(ac.derivatives.wrt_control.isApprox(expect.wrt_control));
  // ... and reproduce Nelson's published Navion longitudinal derivatives (2nd ed.,
  // ch. 4 Navion example; US units, per unit mass / pitch inertia). Tolerance:
  // half a unit of Nelson's last digit plus 0.3 % (his rho = 0.002378 slug/ft^3, rounding).
  const double m = ac.mass.mass_kg, Iy = ac.mass.Iyy_kg_m2, ft = 0.3048;
  auto near_pub = [](double got, double pub, double half_unit) {
    EXPECT_NEAR(got, pub, half_unit + 3e-3 * std::abs(pub)) << "published " << pub;
  };
  near_pub(ac.derivatives.wrt_state(D::X, D::U) / m, -0.045, 0.0005);          // X_u, 1/s
  near_pub(ac.derivatives.wrt_state(D::Z, D::U) / m, -0.369, 0.0005);          // Z_u, 1/s
  near_pub(ac.derivatives.wrt_state(D::Z, D::W) / m, -2.02, 0.005);            // Z_w, 1/s
  near_pub(ac.derivatives.wrt_state(D::M, D::W) / Iy * ft, -0.05, 0.005);      // M_w, 1/(ft s)
  near_pub(ac.derivatives.wrt_wdot(D::M) / Iy * ft, -0.0051, 0.00005);         // M_wdot, 1/ft
  near_pub(ac.derivatives.wrt_control(D::Z, D::DELTA_E) / m / ft, -28.15, 0.005);  // Z_de, ft/s^2
  near_pub(ac.derivatives.wrt_control(D::M, D::DELTA_E) / Iy, -11.88, 0.005);  // M_de, 1/s^2
}

TEST(AircraftLoader, AcceptsAlternativeUnitsAndMach) {
  const std::string text =
      "name: units\n"
      "mass: {mass_slug: 100, Ixx_slug_ft2: 1000, Iyy_slug_ft2: 3000, Izz_slug_ft2: 3500, Ixz_slug_ft2: 50}\n"
      "geometry: {S_ft2: 100, cbar_ft: 5, b_ft: 20}\n"
      "reference: {altitude_ft: 10000, mach: 0.5, alpha_deg: 5, gamma_deg: -3, density_slug_ft3: 0.0017}\n"
      "thrust: {reference_lb: 100, min_lb: 0, max_lb: 500, M_ft: 1}\n"
      "limits: {elevator: {min_rad: -0.3, max_rad: 0.2, rate_rad_s: 1.5}}\n"
      "aerodynamics:\n"
      "  form: coefficients\n"
      "  coefficients: {CL0: 0.2, CLa_per_deg: 0.08, CD0: 0.03, CDa2_per_deg2: 0.0003, Cma_per_deg: -0.01,\n"
      "                 Cmq: -10, CYb_per_deg: -0.01, Clb_per_deg: -0.001, Clp: -0.4, Clr: 0.1,\n"
      "                 Cnb_per_deg: 0.001, Cnp: -0.05, Cnr: -0.1, alpha_max_deg: 12, alpha_min_deg: -4}\n";
  const Aircraft ac = load_aircraft_from_string(text, "units.yaml");
  EXPECT_NEAR(ac.mass.mass_kg, 1459.390294, 1e-5);
  EXPECT_NEAR(ac.mass.Ixz_kg_m2, 50 * 1.3558179483, 1e-6);
  EXPECT_NEAR(ac.geometry.S_m2, 9.290304, 1e-9);
  EXPECT_NEAR(ac.reference.altitude_m, 3048, 1e-9);
  EXPECT_NEAR(ac.reference.V_m_s, 0.5 * isa1976(3048).a_m_s, 1e-9);
  EXPECT_NEAR(ac.reference.alpha_rad, 5 * kDeg, 1e-12);
  EXPECT_NEAR(ac.reference.gamma_rad, -3 * kDeg, 1e-12);
  EXPECT_NEAR(ac.reference.density_kg_m3, 0.0017 * 515.378818, 1e-6);
  EXPECT_NEAR(ac.thrust.max_N, 500 * 4.4482216152605, 1e-9);
  EXPECT_NEAR(ac.thrust.M_m, 0.3048, 1e-12);
  EXPECT_DOUBLE_EQ(ac.limits.elevator.max_rad, 0.2);
  EXPECT_DOUBLE_EQ(ac.limits.rudder.max_rad, SurfaceLimits{}.max_rad);  // default
  EXPECT_NEAR(ac.coefficients->CLa, 0.08 * 180 / M_PI, 1e-12);
  EXPECT_NEAR(ac.coefficients->CDa2, 0.0003 * (180 / M_PI) * (180 / M_PI), 1e-12);
  EXPECT_NEAR(ac.coefficients->alpha_min_rad, -4 * kDeg, 1e-12);
  EXPECT_EQ(ac.source_file, "units.yaml");
}

// ---- bad input -----------------------------------------------------------------------------------

// A valid coefficient-form file; the cases below replace single lines, so the
// line numbers stay those shown here.
const std::vector<std::string> kBase = {
    "name: Test",                                                // 1
    "mass:",                                                     // 2
    "  mass_kg: 1000",                                           // 3
    "  Ixx_kg_m2: 1000",                                         // 4
    "  Iyy_kg_m2: 3000",                                         // 5
    "  Izz_kg_m2: 3500",                                         // 6
    "  Ixz_kg_m2: 0",                                            // 7
    "geometry:",                                                 // 8
    "  S_m2: 17",                                                // 9
    "  cbar_m: 1.7",                                             // 10
    "  b_m: 10",                                                 // 11
    "reference:",                                                // 12
    "  altitude_m: 0",                                           // 13
    "  V_m_s: 50",                                               // 14
    "  alpha_rad: 0",                                            // 15
    "  gamma_rad: 0",                                            // 16
    "thrust:",                                                   // 17
    "  reference_N: 1500",                                       // 18
    "  min_N: 0",                                                // 19
    "  max_N: 2000",                                             // 20
    "limits:",                                                   // 21
    "  elevator: {min_deg: -25, max_deg: 25, rate_deg_s: 60}",   // 22
    "  aileron: {min_deg: -20, max_deg: 20, rate_deg_s: 60}",    // 23
    "  rudder: {min_deg: -30, max_deg: 30, rate_deg_s: 60}",     // 24
    "aerodynamics:",                                             // 25
    "  form: coefficients",                                      // 26
    "  coefficients:",                                           // 27
    "    CL0: 0.41",                                             // 28
    "    CLa_per_rad: 4.44",                                     // 29
    "    CD0: 0.05",                                             // 30
    "    Cma_per_rad: -0.683",                                   // 31
    "    Cmq: -9.96",                                            // 32
    "    CYb_per_rad: -0.564",                                   // 33
    "    Clb_per_rad: -0.074",                                   // 34
    "    Clp: -0.41",                                            // 35
    "    Clr: 0.107",                                            // 36
    "    Cnb_per_rad: 0.071",                                    // 37
    "    Cnp: -0.0575",                                          // 38
    "    Cnr: -0.125",                                           // 39
};

std::string with(const std::vector<std::pair<int, std::string>>& replacements, const std::string& append = "") {
  std::vector<std::string> lines = kBase;
  for (const auto& [line, text] : replacements) lines.at(line - 1) = text;
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s + append;
}

std::string temp_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("aerobullet_loader_test_" + name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

struct AircraftBadCase {
  std::string name;
  std::string text;
  int line;            ///< expected 1-based line (0: none)
  std::string field;   ///< expected field path ("" = none)
  std::string reason;  ///< substring of the reason
};

std::vector<AircraftBadCase> aircraft_bad_cases() {
  return {
      {"negative_mass", with({{3, "  mass_kg: -3"}}), 3, "mass.mass_kg", "must be > 0 (got -3)"},
      {"zero_mass", with({{3, "  mass_kg: 0"}}), 3, "mass.mass_kg", "must be > 0 (got 0)"},
      {"missing_mass", with({{3, ""}}), 2, "mass.mass_kg", "missing (required)"},
      {"unknown_key", with({{3, "  mass_kgg: 1000"}}), 3, "mass.mass_kgg", "unknown field"},
      {"two_alternatives", with({{7, "  mass_slug: 68"}}), 7, "mass.mass_slug", "same quantity as 'mass.mass_kg'"},
      {"string_for_number", with({{3, "  mass_kg: heavy"}}), 3, "mass.mass_kg", "must be a number, got 'heavy'"},
      {"quoted_number", with({{3, "  mass_kg: \"1000\""}}), 3, "mass.mass_kg", "quoted text"},
      {"nan", with({{3, "  mass_kg: .nan"}}), 3, "mass.mass_kg", "must be a finite number"},
      {"inf", with({{9, "  S_m2: .inf"}}), 9, "geometry.S_m2", "must be a finite number"},
      {"empty_value", with({{3, "  mass_kg:"}}), 3, "mass.mass_kg", "has no value"},
      {"list_for_number", with({{3, "  mass_kg: [1, 2]"}}), 3, "mass.mass_kg", "got a list"},
      {"bool_for_number", with({{32, "    Cmq: yes"}}), 32, "aerodynamics.coefficients.Cmq", "must be a number"},
      {"negative_inertia", with({{4, "  Ixx_kg_m2: -1"}}), 4, "mass.Ixx_kg_m2", "must be > 0"},
      {"triangle_inequality", with({{6, "  Izz_kg_m2: 5000"}}), 6, "mass.Izz_kg_m2", "exceeds Ixx_kg_m2 + Iyy_kg_m2"},
      {"ixz_too_large", with({{7, "  Ixz_kg_m2: 1900"}}), 7, "mass.Ixz_kg_m2", "Ixz too large"},
      {"zero_speed", with({{14, "  V_m_s: 0"}}), 14, "reference.V_m_s", "must be > 0 (got 0)"},
      {"altitude_above_atmosphere", with({{13, "  altitude_m: 90000"}}), 13, "reference.altitude_m",
       "outside the ISA 1976 atmosphere"},
      {"altitude_ft_below_atmosphere", with({{13, "  altitude_ft: -20000"}}), 13, "reference.altitude_ft",
       "outside the ISA 1976 atmosphere"},
      {"alpha_beyond_90", with({{15, "  alpha_deg: 95"}}), 15, "reference.alpha_deg", "between -90 and 90"},
      {"alpha_outside_model", with({{15, "  alpha_deg: 30"}}), 15, "reference.alpha_deg",
       "outside the coefficient model's validity"},
      {"negative_density", with({{16, "  density_kg_m3: -1"}}), 16, "reference.density_kg_m3", "must be > 0"},
      {"thrust_min_above_max", with({{19, "  min_N: 3000"}}), 19, "thrust.min_N", "must not exceed max_N"},
      {"thrust_reference_outside", with({{18, "  reference_N: 5000"}}), 18, "thrust.reference_N", "lies outside"},
      {"limits_min_above_max", with({{22, "  elevator: {min_deg: 10, max_deg: -10, rate_deg_s: 60}"}}), 22,
       "limits.elevator.min_deg", "must not exceed max_deg"},
      {"limits_zero_rate", with({{23, "  aileron: {min_deg: -20, max_deg: 20, rate_deg_s: 0}"}}), 23,
       "limits.aileron.rate_deg_s", "must be > 0"},
      {"limits_missing_rate", with({{24, "  rudder: {min_deg: -30, max_deg: 30}"}}), 24, "limits.rudder.rate_rad_s",
       "missing (required)"},
      {"unknown_surface", with({{24, "  ruder: {min_deg: -30, max_deg: 30, rate_deg_s: 60}"}}), 24, "limits.ruder",
       "did you mean 'rudder'"},
      {"missing_section", with({{8, ""}, {9, ""}, {10, ""}, {11, ""}}), 1, "geometry", "missing (required section"},
      {"section_not_mapping", with({{8, "geometry: 5"}, {9, ""}, {10, ""}, {11, ""}}), 8, "geometry",
       "must be a mapping"},
      {"top_level_typo", with({{8, "geometri:"}}), 8, "geometri", "did you mean 'geometry'"},
      {"unknown_form", with({{26, "  form: coefficent"}}), 26, "aerodynamics.form", "unknown form 'coefficent'"},
      {"missing_coefficient", with({{29, ""}}), 27, "aerodynamics.coefficients.CLa_per_rad", "missing (required)"},
      {"unknown_coefficient", with({{39, "    Cnrr: -0.125"}}), 39, "aerodynamics.coefficients.Cnrr",
       "did you mean 'Cnr'"},
      {"duplicate_key", with({{16, "  V_m_s: 60"}}), 16, "reference.V_m_s", "appears twice (first on line 14)"},
      {"form_section_mismatch", with({{26, "  form: cook_dimensionless"}}), 27, "aerodynamics.coefficients",
       "belongs to 'form: coefficients'"},
      {"name_not_text", with({{1, "name: {a: 1}"}}), 1, "name", "must be a text"},
      {"malformed_yaml", with({{10, "  cbar_m: [1.7"}}), -1, "", "malformed YAML"},
      {"not_a_mapping", "- a\n- b\n", 1, "", "must be a mapping"},
      {"empty_file", "", 0, "", "the file is empty"},
      {"comment_only_file", "# nothing here\n", 0, "", "the file is empty"},
      {"two_documents", with({}, "---\nname: second\n"), 41, "", "more than one YAML document"},
  };
}

TEST(AircraftLoader, BaseOfTheBadCasesIsValid) {
  const std::string path = temp_file("base", with({}));
  EXPECT_NO_THROW(load_aircraft(path));
  std::filesystem::remove(path);
}

TEST(AircraftLoader, BadInputsNameFileLineFieldAndReason) {
  const auto cases = aircraft_bad_cases();
  ASSERT_GE(cases.size(), 25u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = temp_file(c.name, c.text);
    try {
      load_aircraft(path);
      ADD_FAILURE() << "no error for " << c.name;
    } catch (const LoadError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;  // starts with the file
      if (c.line > 0) {
        EXPECT_EQ(e.line(), c.line) << msg;
        EXPECT_NE(msg.find(path + ":" + std::to_string(c.line) + ": "), std::string::npos) << msg;
      } else if (c.line < 0) {
        EXPECT_GT(e.line(), 0) << msg;  // some line, where yaml-cpp saw the problem
      } else {
        EXPECT_EQ(e.line(), 0) << msg;
      }
      if (!c.field.empty()) {
        EXPECT_EQ(e.field(), c.field) << msg;
        EXPECT_NE(msg.find("field '" + c.field + "'"), std::string::npos) << msg;
      }
      EXPECT_NE(msg.find(c.reason), std::string::npos) << msg;
      EXPECT_FALSE(e.fix().empty()) << msg;
      EXPECT_NE(msg.find("; fix: "), std::string::npos) << msg;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a LoadError: " << e.what();
    }
    std::filesystem::remove(path);
  }
}

TEST(AircraftLoader, MalformedYamlPointsAtTheLine) {
  const std::string path = temp_file("malformed_line", with({{10, "  cbar_m: [1.7"}}));
  try {
    load_aircraft(path);
    FAIL();
  } catch (const LoadError& e) {
    // yaml-cpp reports the unterminated flow sequence where it gives up: at or after line 10.
    EXPECT_GE(e.line(), 10) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(AircraftLoader, MissingFileAndDirectory) {
  try {
    load_aircraft("/nonexistent/aerobullet/plane.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/aerobullet/plane.yaml: file not found"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.line(), 0);
  }
  try {
    load_aircraft(std::filesystem::temp_directory_path().string());
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

TEST(AircraftLoader, CookFormErrorsNameTheDerivative) {
  std::ifstream in(source_path("worlds/aircraft/f4c.yaml"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string key = "    M_q: -1.2732";
  const auto pos = text.find(key);
  ASSERT_NE(pos, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
  text.replace(pos, key.size(), "    M_qq: -1.2732");
  try {
    load_aircraft_from_string(text, "f4c_bad.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.field(), "aerodynamics.derivatives.M_qq");
    EXPECT_NE(std::string(e.what()).find("did you mean 'M_q'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aero
