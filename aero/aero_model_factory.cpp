#include "aero/aero_model_factory.h"

#include <array>
#include <bit>
#include <stdexcept>
#include <type_traits>

#include "aero/coefficient_model.h"
#include "aero/perturbation_model.h"

namespace aero {

AeroModelKind parse_aero_model_kind(const std::string& name) {
  if (name == "auto") return AeroModelKind::Auto;
  if (name == "perturbation") return AeroModelKind::Perturbation;
  if (name == "coefficient") return AeroModelKind::Coefficient;
  throw std::invalid_argument("unknown aero model '" + name + "' (use auto, perturbation or coefficient)");
}

std::string to_string(AeroModelKind kind) {
  switch (kind) {
    case AeroModelKind::Auto: return "auto";
    case AeroModelKind::Perturbation: return "perturbation";
    case AeroModelKind::Coefficient: return "coefficient";
  }
  return "?";
}

namespace {
AeroModelKind resolved(AeroModelKind kind, const Aircraft& aircraft) {
  if (kind != AeroModelKind::Auto) return kind;
  return aircraft.coefficients ? AeroModelKind::Coefficient : AeroModelKind::Perturbation;
}
}  // namespace

std::unique_ptr<AeroModel> make_aero_model(const Aircraft& aircraft, AeroModelKind kind, double g_m_s2) {
  if (resolved(kind, aircraft) == AeroModelKind::Coefficient) return std::make_unique<CoefficientModel>(aircraft);
  return std::make_unique<PerturbationModel>(aircraft, g_m_s2);
}

namespace {
// The model's data are plain structs of doubles: equal when every double is
// (a NaN coefficient never compares equal, which only costs a second model).
template <class T>
bool same_data(const T& a, const T& b) {
  static_assert(std::is_trivially_copyable_v<T> && sizeof(T) % sizeof(double) == 0);
  using Doubles = std::array<double, sizeof(T) / sizeof(double)>;
  return std::bit_cast<Doubles>(a) == std::bit_cast<Doubles>(b);
}
}  // namespace

std::shared_ptr<const AeroModel> SharedAeroModels::make(const Aircraft& aircraft, AeroModelKind kind, double g_m_s2) {
  if (resolved(kind, aircraft) != AeroModelKind::Coefficient) return make_aero_model(aircraft, kind, g_m_s2);
  auto c = std::make_shared<const CoefficientModel>(aircraft);
  for (const auto& m : coefficient_models_) {
    if (same_data(m->coefficients(), c->coefficients()) && same_data(m->geometry(), c->geometry()) &&
        same_data(m->thrust(), c->thrust()))
      return m;
  }
  coefficient_models_.push_back(c);
  return c;
}

}  // namespace aero
