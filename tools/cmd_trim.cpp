#include <cmath>
#include <iomanip>
#include <memory>

#include <nlohmann/json.hpp>

#include "tools/commands.h"
#include "tools/flight_condition.h"

namespace tools {
namespace {

nlohmann::json trim_json(const aero::TrimResult& t) {
  return {{"converged", t.converged},
          {"residual", t.residual},
          {"iterations", t.iterations},
          {"alpha_rad", t.alpha_rad},
          {"beta_rad", t.beta_rad},
          {"theta_rad", t.theta_rad},
          {"phi_rad", t.phi_rad},
          {"psi_dot_rad_s", t.psi_dot_rad_s},
          {"gamma_rad", t.gamma_rad},
          {"controls",
           {{"delta_e_rad", t.controls.delta_e_rad},
            {"delta_a_rad", t.controls.delta_a_rad},
            {"delta_r_rad", t.controls.delta_r_rad}}},
          {"thrust_N", t.controls.thrust_N},
          {"binding_limits", t.binding_limits},
          {"message", t.message}};
}

}  // namespace

Command add_trim_command(CLI::App& app) {
  auto* sub = app.add_subcommand("trim", "steady flight: level, climb/descent or coordinated turn");
  auto o = std::make_shared<FlightConditionOptions>();
  o->add_to(*sub);
  return [o](std::ostream& out) {
    const TrimmedAircraft t = trim_from_options(*o, false);
    const aero::TrimResult& r = t.trim;
    if (o->json) {
      out << trim_json(r).dump(2) << "\n";
    } else {
      constexpr double deg = 180.0 / M_PI;
      out << (r.converged ? "trim of " : "NO trim (the best point found, which does not hold) of ") << t.aircraft.name
          << " (" << aero::to_string(aero::parse_aero_model_kind(o->model)) << " model) at V = " << t.request.V_m_s
          << " m/s, altitude " << t.request.altitude_m << " m\n"
          << std::fixed << std::setprecision(4) << "  alpha    " << std::setw(10) << r.alpha_rad * deg << " deg\n"
          << "  beta     " << std::setw(10) << r.beta_rad * deg << " deg\n"
          << "  theta    " << std::setw(10) << r.theta_rad * deg << " deg\n"
          << "  phi      " << std::setw(10) << r.phi_rad * deg << " deg\n"
          << "  gamma    " << std::setw(10) << r.gamma_rad * deg << " deg\n"
          << "  psi_dot  " << std::setw(10) << r.psi_dot_rad_s * deg << " deg/s\n"
          << "  delta_e  " << std::setw(10) << r.controls.delta_e_rad * deg << " deg\n"
          << "  delta_a  " << std::setw(10) << r.controls.delta_a_rad * deg << " deg\n"
          << "  delta_r  " << std::setw(10) << r.controls.delta_r_rad * deg << " deg\n"
          << "  thrust   " << std::setw(10) << std::setprecision(1) << r.controls.thrust_N << " N"
          << (t.aircraft.thrust.reference_N == 0.0 && !t.aircraft.coefficients ? " (deviation from reference)" : "")
          << "\n"
          << std::defaultfloat << std::setprecision(3) << "  " << r.message << "\n";
    }
    if (!r.converged) throw std::runtime_error(trim_failure(*o, t));
  };
}

}  // namespace tools
