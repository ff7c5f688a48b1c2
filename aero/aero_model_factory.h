#pragma once
// Choosing an aerodynamic model for an aircraft.
#include <memory>
#include <string>
#include <vector>

#include "aero/aero_model.h"
#include "aero/aircraft.h"

namespace aero {

enum class AeroModelKind {
  Auto,          ///< coefficient model when the file gives coefficients, else perturbation
  Perturbation,  ///< thesis 3.1/3.5, from the dimensional derivatives (every file)
  Coefficient,   ///< global coefficient model (coefficient-form files only)
};

/// Parses "auto" | "perturbation" | "coefficient"; throws std::invalid_argument otherwise.
AeroModelKind parse_aero_model_kind(const std::string& name);
std::string to_string(AeroModelKind kind);

/// Throws std::invalid_argument when Coefficient is asked of a derivative-only file.
std::unique_ptr<AeroModel> make_aero_model(const Aircraft& aircraft, AeroModelKind kind, double g_m_s2);

class CoefficientModel;

/// The models of a run's aircraft: make() returns the model an earlier call
/// made when both are coefficient models of the same data (coefficients,
/// geometry, thrust, bit for bit), so aircraft of one type share one model and
/// the Bullet plugin evaluates their wrenches together (plugin/chain_provider.h);
/// otherwise a new make_aero_model (which it throws as).
class SharedAeroModels {
 public:
  std::shared_ptr<const AeroModel> make(const Aircraft& aircraft, AeroModelKind kind, double g_m_s2);

 private:
  std::vector<std::shared_ptr<const CoefficientModel>> coefficient_models_;
};

}  // namespace aero
