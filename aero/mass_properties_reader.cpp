// The mass and inertia fields every body in an aircraft or scenario file has
// (aero/yaml_fields.h: mass_property_keys, read_mass_properties).
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "aero/yaml_fields.h"

namespace aero::yaml_fields {

namespace {
const Alts kMass = {{"mass_kg", 1.0}, {"mass_slug", kSlug}, {"mass_lbm", kLbm}, {"weight_N", 1.0 / kG0},
                    {"weight_lb", kLbf / kG0}};
const Alts kIxx = {{"Ixx_kg_m2", 1.0}, {"Ixx_slug_ft2", kSlugFt2}};
const Alts kIyy = {{"Iyy_kg_m2", 1.0}, {"Iyy_slug_ft2", kSlugFt2}};
const Alts kIzz = {{"Izz_kg_m2", 1.0}, {"Izz_slug_ft2", kSlugFt2}};
const Alts kIxz = {{"Ixz_kg_m2", 1.0}, {"Ixz_slug_ft2", kSlugFt2}};
}  // namespace

const std::vector<std::string>& mass_property_keys() {
  static const std::vector<std::string> keys = keys_of({&kMass, &kIxx, &kIyy, &kIzz, &kIxz});
  return keys;
}

MassProperties read_mass_properties(const Section& s, const std::string& body) {
  const Reader& r = s.reader();
  const Quantity m = s.quantity(kMass, true, 0, "the " + body + "'s mass (weight_lb: its weight in pound-force)");
  require_positive(r, m, "give the " + body + "'s mass, e.g. mass_kg: 1247");
  const Quantity Ixx = s.quantity(kIxx, true, 0, "the moment of inertia about x_B");
  const Quantity Iyy = s.quantity(kIyy, true, 0, "the moment of inertia about y_B");
  const Quantity Izz = s.quantity(kIzz, true, 0, "the moment of inertia about z_B");
  const Quantity Ixz = s.quantity(kIxz, false, 0, "the product of inertia int(x z dm)");
  for (const Quantity* I : {&Ixx, &Iyy, &Izz}) {
    require_positive(r, *I, "give the moment of inertia (> 0) in the unit the key names");
  }
  const double tol = 1e-9 * (Ixx.si + Iyy.si + Izz.si);
  const std::pair<const Quantity*, std::pair<const Quantity*, const Quantity*>> tri[] = {
      {&Izz, {&Ixx, &Iyy}}, {&Ixx, {&Iyy, &Izz}}, {&Iyy, {&Ixx, &Izz}}};
  for (const auto& [big, pair] : tri) {
    if (big->si > pair.first->si + pair.second->si + tol) {
      fail_at(r, *big,
              "exceeds " + pair.first->key + " + " + pair.second->key +
                  " (no rigid body has one moment of inertia larger than the sum of the other two)",
              "check the inertia values and their units (kg m^2 vs slug ft^2)");
    }
  }
  // |Ixz| < sqrt(Ixx) sqrt(Izz) rather than Ixx Izz - Ixz^2 > 0: the product
  // underflows to 0 for tiny (but valid) inertias.
  if (!(std::abs(Ixz.si) < std::sqrt(Ixx.si) * std::sqrt(Izz.si))) {
    fail_at(r, Ixz, "Ixz too large: Ixx Izz - Ixz^2 must be > 0 for a positive definite inertia tensor",
            "check Ixz and its units; |Ixz| must be below sqrt(Ixx Izz)");
  }
  // The triangle inequality holds for the PRINCIPAL moments, not only for the
  // diagonal: in the x-z plane they are (Ixx + Izz) / 2 -+ d / 2 with
  // d = sqrt((Ixx - Izz)^2 + 4 Ixz^2), and the binding inequality is
  // I3 - I1 = d <= Iyy (the others follow from the diagonal's).
  const double d = std::hypot(Ixx.si - Izz.si, 2.0 * Ixz.si);
  if (d > Iyy.si + tol) {
    char numbers[160];
    std::snprintf(numbers, sizeof numbers, "principal moments %.6g, %.6g, %.6g kg m^2",
                  0.5 * (Ixx.si + Izz.si - d), Iyy.si, 0.5 * (Ixx.si + Izz.si + d));
    fail_at(r, Ixz,
            std::string("with this Ixz the ") + numbers +
                " break the triangle inequality (the largest exceeds the sum of the other two: no rigid body has "
                "them; sqrt((Ixx - Izz)^2 + 4 Ixz^2) must not exceed Iyy)",
            "check Ixz and its units; with these Ixx, Iyy, Izz |Ixz| can be at most sqrt(Iyy^2 - (Ixx - Izz)^2) / 2");
  }
  MassProperties out;
  out.mass_kg = m.si;
  out.Ixx_kg_m2 = Ixx.si;
  out.Iyy_kg_m2 = Iyy.si;
  out.Izz_kg_m2 = Izz.si;
  out.Ixz_kg_m2 = Ixz.si;
  return out;
}

}  // namespace aero::yaml_fields
