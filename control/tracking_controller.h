#pragma once
// The paper's LQ tracker (seed 001, section 2; control/lq_tracker.h) flown in
// the per-step chain: on the named states x (deviations from the trim, angle
// differences wrapped) and inputs u (deviations from xi),
//
//   steady state (9):     du_k = -W dx_k + H dxbar(t_k)
//   finite horizon (4):   du_k = -K_k dx_k + u_ff,k      (k = 0..N-1; beyond the
//                         horizon the last gain and feedforward are held)
//
// with dxbar the reference offsets of the schedule (aero::ReferenceStep) and
// the design on the exact ZOH model at the sample period T. For an equilibrium
// reference (A dxbar = dxbar with zero input) H dxbar = W dxbar and (9) is
// the paper's u = -W (x - xbar); otherwise H holds the reference as closely as
// the weights allow (the LQ cost trades error against input).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "aero/controller_spec.h"
#include "aero/linearize.h"
#include "control/controller.h"
#include "control/lq_tracker.h"

namespace control {

/// dxbar(t) from a schedule: the offsets of the last step with t_s <= t
/// (zero before the first), over `states`. Throws std::invalid_argument for an
/// unknown state name (listing the states) or a non-finite offset.
Eigen::VectorXd reference_offsets(const std::vector<aero::ReferenceStep>& schedule,
                                  const std::vector<std::string>& states, double t_s);

class TrackingController final : public Controller {
 public:
  /// Designs at `trim` on full.select(spec.states, spec.inputs) with
  /// Q = diag(Q_diag), R = diag(R_diag) at period_s; spec.horizon_s > 0 gives the
  /// finite-horizon tracker with terminal weight Q over round(horizon / T) steps.
  /// Throws std::invalid_argument / std::runtime_error prefixed by spec.where
  /// (unknown names, weights, not stabilizable for the steady state, ...).
  TrackingController(const aero::ControllerSpec& spec, const aero::LinearModel& full, const aero::OperatingPoint& trim,
                     double period_s);
  aero::Controls update(double t_s, const SignalFrame& z, const aero::Controls& xi) override;
  double period_s() const override { return period_s_; }
  std::string describe() const override;

  bool finite_horizon() const { return !tracker_.K.empty(); }
  const SteadyStateLqTracker& steady_state() const { return steady_; }
  const LqTracker& finite() const { return tracker_; }

 private:
  std::vector<Signal> states_;
  std::vector<std::string> state_names_;
  std::vector<aero::InputChannel> inputs_;
  Eigen::VectorXd x_trim_;
  std::vector<aero::ReferenceStep> schedule_;
  SteadyStateLqTracker steady_;
  LqTracker tracker_;
  double period_s_;
  long samples_ = 0;
};

}  // namespace control
