#include <iomanip>
#include <memory>

#include <nlohmann/json.hpp>

#include "aero/atmosphere.h"
#include "tools/cli_validators.h"
#include "tools/commands.h"

namespace tools {

Command add_atmosphere_command(CLI::App& app) {
  auto* sub = app.add_subcommand("atmosphere", "US Standard Atmosphere 1976 at a geometric altitude");
  auto altitude_m = std::make_shared<double>(0.0);
  auto json = std::make_shared<bool>(false);
  sub->add_option("--altitude", *altitude_m, "geometric altitude [m]")->required()->check(kFiniteNumber);
  sub->add_flag("--json", *json, "print JSON");
  return [altitude_m, json](std::ostream& out) {
    const aero::AtmosphereState s = aero::isa1976(*altitude_m);
    if (*json) {
      out << nlohmann::json{{"T_K", s.T_K}, {"p_Pa", s.p_Pa}, {"rho_kg_m3", s.rho_kg_m3},
                            {"a_m_s", s.a_m_s}, {"mu_Pa_s", s.mu_Pa_s}}.dump(2)
          << "\n";
      return;
    }
    out << "US Standard Atmosphere 1976 at " << *altitude_m << " m (geometric)\n"
        << std::setprecision(6) << "  temperature      T   = " << s.T_K << " K\n"
        << "  pressure         p   = " << s.p_Pa << " Pa\n"
        << "  density          rho = " << s.rho_kg_m3 << " kg/m^3\n"
        << "  speed of sound   a   = " << s.a_m_s << " m/s\n"
        << "  viscosity        mu  = " << s.mu_Pa_s << " Pa s\n";
  };
}

}  // namespace tools
