#pragma once
// State feedback on named states:  u_j = xi_j - sum_i K_ji (x_i - x_ref_i),
// x_i the measured signals (signals.h; angle differences wrapped), x_ref the
// trim values plus any setpoint offsets.  With K from an LQR on the
// linearized aircraft at the trim (Kwakernaak & Sivan 3.4; discrete:
// Franklin, Powell & Workman 9.2), this is the regulator of the paper's
// section 2 (seed 001, (9): u_k = -W (x_k - xbar_k)) flown on the nonlinear
// aircraft.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "aero/controller_spec.h"
#include "aero/linearize.h"
#include "control/controller.h"
#include "control/lqr.h"

namespace control {

struct StateFeedbackLaw {
  std::vector<Signal> states;               ///< n measured states
  std::vector<aero::InputChannel> inputs;   ///< m inputs driven
  Eigen::MatrixXd K;                        ///< m x n
  Eigen::VectorXd x_ref;                    ///< n references [SI]
};

class StateFeedbackController final : public Controller {
 public:
  /// Throws std::invalid_argument for empty or repeated states / inputs, K of
  /// the wrong size or not finite, or period_s not > 0.
  StateFeedbackController(StateFeedbackLaw law, double period_s, std::string label = "state feedback");
  aero::Controls update(double t_s, const SignalFrame& z, const aero::Controls& xi) override;
  double period_s() const override { return period_s_; }
  std::string describe() const override;
  const StateFeedbackLaw& law() const { return law_; }

 private:
  StateFeedbackLaw law_;
  double period_s_;
  std::string label_;
};

/// An LQR designed on the linearized aircraft at its trim.
struct LqrDesign {
  StateFeedbackLaw law;
  LqrResult lqr;            ///< K, S, closed-loop poles (z-plane when discrete, s-plane otherwise)
  aero::LinearModel model;  ///< the sub-model it was designed on (states x inputs)
  bool discrete = true;
};

/// Selects spec.states x spec.inputs from the 12-state linearization `full`
/// at `trim`, weights Q = diag(Q_diag) (others 0), R = diag(R_diag), and
/// designs lqr (continuous) or dlqr on the exact ZOH model at period_s.
/// x_ref = trim state + spec.setpoint offsets.
/// Throws std::invalid_argument (unknown names, Q / R not valid, (A, B) not
/// stabilizable: what lqr()/dlqr() throw, prefixed by the spec's `where`) and
/// std::runtime_error (no stabilizing solution).
LqrDesign design_lqr(const aero::ControllerSpec& spec, const aero::LinearModel& full, const aero::OperatingPoint& trim,
                     double period_s);

}  // namespace control
