// Reader of `initial.perturbation` (an upset added to a trim; aero/scenario.h).
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "aero/scenario_loader_detail.h"
#include "aero/yaml_fields.h"

namespace aero {
namespace scenario_detail {

using namespace yaml_fields;

AircraftInitial::Perturbation read_perturbation(const Section& initial) {
  AircraftInitial::Perturbation out;
  static const Alts kPhi = {{"phi_rad", 1.0}, {"phi_deg", kDeg}}, kTheta = {{"theta_rad", 1.0}, {"theta_deg", kDeg}},
                    kPsi = {{"psi_rad", 1.0}, {"psi_deg", kDeg}}, kP = {{"p_rad_s", 1.0}, {"p_deg_s", kDeg}},
                    kQ = {{"q_rad_s", 1.0}, {"q_deg_s", kDeg}}, kR = {{"r_rad_s", 1.0}, {"r_deg_s", kDeg}};
  const auto s = initial.sub("perturbation", keys_of({&kPhi, &kTheta, &kPsi, &kP, &kQ, &kR}),
                             "the upset added to the trim (Euler angles, body rates)", false);
  if (!s) return out;
  const Reader& r = s->reader();
  const auto angle = [&](const Alts& a, double limit, const char* text) {
    const Quantity q = s->quantity(a, false, 0.0, "an offset from the trim value");
    if (q.present) require_abs_below(r, q, limit, text);
    return q.si;
  };
  out.phi_rad = angle(kPhi, M_PI, "180 deg");
  out.theta_rad = angle(kTheta, M_PI / 2 - 1e-3, "90 deg (the Euler angles' singularity)");
  out.psi_rad = angle(kPsi, M_PI, "180 deg");
  out.w_B_rad_s = {angle(kP, 10.0, "10 rad/s"), angle(kQ, 10.0, "10 rad/s"), angle(kR, 10.0, "10 rad/s")};
  return out;
}

}  // namespace scenario_detail
}  // namespace aero
