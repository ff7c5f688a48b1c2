#include <iomanip>
#include <memory>

#include <nlohmann/json.hpp>

#include "aero/classical_model.h"
#include "aero/linearize.h"
#include "tools/commands.h"
#include "tools/flight_condition.h"
#include "tools/json_io.h"

namespace tools {
namespace {

void print_model(std::ostream& out, const std::string& title, const aero::LinearModel& m) {
  out << title << "\n  states: ";
  for (size_t i = 0; i < m.states.size(); ++i) out << m.states[i] << " [" << m.state_units[i] << "]  ";
  out << "\n  inputs: ";
  for (size_t i = 0; i < m.inputs.size(); ++i) out << m.inputs[i] << " [" << m.input_units[i] << "]  ";
  const Eigen::IOFormat f(5, 0, "  ", "\n", "    [", "]");
  out << "\n  A =\n" << m.A.format(f) << "\n  B =\n" << m.B.format(f) << "\n\n";
}

}  // namespace

Command add_linearize_command(CLI::App& app) {
  auto* sub = app.add_subcommand("linearize", "Jacobians A, B at a trim point, separated, and the classical form");
  auto o = std::make_shared<FlightConditionOptions>();
  o->add_to(*sub);
  return [o](std::ostream& out) {
    const TrimmedAircraft t = trim_from_options(*o, true);
    const aero::RigidBodyConstants k(t.params);
    const aero::LinearModel full = aero::linearize(*t.model, k, t.trim.point);
    const aero::LinearModel lon = aero::longitudinal(full), lat = aero::lateral(full);
    const aero::ClassicalModel cl = aero::classical_model(t.aircraft, t.params.g_m_s2);
    const double coupling = aero::lon_lat_coupling(full);
    const bool separated = coupling <= aero::kSeparableCoupling;
    if (o->json) {
      out << nlohmann::json{{"full", linear_model_json(full)},
                            {"separated", separated},
                            {"lon_lat_coupling", coupling},
                            {"coupled", linear_model_json(aero::coupled(full))},
                            {"longitudinal", linear_model_json(lon)},
                            {"lateral", linear_model_json(lat)},
                            {"classical",
                             {{"longitudinal", linear_model_json(cl.longitudinal)},
                              {"lateral", linear_model_json(cl.lateral)}}}}
                 .dump(2)
          << "\n";
      return;
    }
    out << "linearization of " << t.aircraft.name << " at V = " << t.request.V_m_s << " m/s, altitude "
        << t.request.altitude_m << " m (" << t.trim.message << ")\n\n";
    if (separated) {
      print_model(out, "longitudinal (Jacobian)", lon);
      print_model(out, "lateral (Jacobian)", lat);
    } else {  // the blocks alone would be a wrong model of this trim
      out << "the trim couples the longitudinal and lateral motion (largest cross term " << coupling
          << " of the largest entry): the separated blocks do not hold here\n\n";
      print_model(out, "coupled (Jacobian)", aero::coupled(full));
    }
    print_model(out, "longitudinal (classical form, thesis 4.1, at the file's reference)", cl.longitudinal);
    print_model(out, "lateral (classical form, thesis 4.1, at the file's reference)", cl.lateral);
    out << "full 12-state model: use --json\n";
  };
}

}  // namespace tools
