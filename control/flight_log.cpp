#include "control/flight_log.h"

#include <algorithm>
#include <stdexcept>

#include "aero/derived_quantities.h"

namespace control {

void append_derived_columns(FlightLog& log, const std::vector<std::string>& names) {
  std::vector<aero::DerivedQuantity> quantities;
  for (const std::string& name : names) {
    const auto q = aero::parse_derived_quantity(name);
    if (!q) throw std::invalid_argument("log column '" + name + "': not a derived quantity (aero/derived_quantities.h)");
    if (std::find(log.extra_columns.begin(), log.extra_columns.end(), name) != log.extra_columns.end() ||
        std::count(names.begin(), names.end(), name) > 1)
      throw std::invalid_argument("log column '" + name + "': already a column of '" + log.name + "' or listed twice");
    quantities.push_back(*q);
  }
  for (FlightSample& s : log.samples)
    for (const aero::DerivedQuantity q : quantities)
      s.extra.push_back(aero::derived_quantity(q, s.state, s.deflections, s.air));
  log.extra_columns.insert(log.extra_columns.end(), names.begin(), names.end());
}

FlightSample make_sample(double t_s, const aero::RigidBodyState& s, const aero::Controls& deflections,
                         const aero::SixDofParams& air_mass) {
  FlightSample f;
  f.t_s = t_s;
  f.state = s;
  f.deflections = deflections;
  f.gust_B_m_s = air_mass.gust_B_m_s;
  const Eigen::Vector3d v_rel = s.v_B_m_s - s.q_NB.normalized().toRotationMatrix().transpose() * air_mass.wind_N_m_s -
                                air_mass.gust_B_m_s;
  if (v_rel.norm() > 0) f.air = aero::air_data_from_velocity(v_rel);
  return f;
}

}  // namespace control
