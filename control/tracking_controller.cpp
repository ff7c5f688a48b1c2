#include "control/tracking_controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "control/discretize.h"

namespace control {

Eigen::VectorXd reference_offsets(const std::vector<aero::ReferenceStep>& schedule,
                                  const std::vector<std::string>& states, double t_s) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(states.size()));
  const aero::ReferenceStep* current = nullptr;
  for (const auto& step : schedule) {
    if (step.t_s <= t_s && (current == nullptr || step.t_s >= current->t_s)) current = &step;
  }
  if (current == nullptr) return d;
  return vector_by_name(states, current->offsets);
}

namespace {

template <class F>
auto with_where(const std::string& where, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": LQ tracker design failed: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(where + ": LQ tracker design failed: " + e.what());
  }
}

}  // namespace

TrackingController::TrackingController(const aero::ControllerSpec& spec, const aero::LinearModel& full,
                                       const aero::OperatingPoint& trim, double period_s)
    : state_names_(spec.states), schedule_(spec.reference), period_s_(period_s) {
  const std::string where = spec.where.empty() ? std::string("lq_tracker") : spec.where;
  const aero::LinearModel m = with_where(where, [&] { return full.select(spec.states, spec.inputs); });
  const auto n = static_cast<Eigen::Index>(spec.states.size());
  const Eigen::MatrixXd Q = vector_by_name(m.states, spec.Q_diag).asDiagonal();
  const Eigen::MatrixXd R = vector_by_name(m.inputs, spec.R_diag).asDiagonal();
  const ZohMatrices d = with_where(where, [&] { return zoh_matrices(m.A, m.B, period_s); });
  const Eigen::Matrix<double, 12, 1> x_trim = aero::euler_state_of(trim.state);
  x_trim_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    states_.push_back(parse_signal(spec.states[static_cast<std::size_t>(i)]));
    x_trim_(i) = x_trim(static_cast<int>(states_.back()));
  }
  for (const auto& in : spec.inputs) inputs_.push_back(*aero::parse_input_channel(in));
  // Validate the schedule's names now, not in flight.
  for (const auto& step : schedule_) with_where(where, [&] { return reference_offsets({step}, state_names_, step.t_s); });
  if (spec.horizon_s > 0.0) {
    const int N = std::max(1, static_cast<int>(std::lround(spec.horizon_s / period_s)));
    std::vector<Eigen::VectorXd> x_ref;
    x_ref.reserve(static_cast<std::size_t>(N) + 1);
    for (int k = 0; k <= N; ++k) x_ref.push_back(reference_offsets(schedule_, state_names_, k * period_s));
    tracker_ = with_where(where, [&] { return lq_tracker(d.Ad, d.Bd, Q, R, Q, N, x_ref); });
  } else {
    steady_ = with_where(where, [&] { return steady_state_lq_tracker(d.Ad, d.Bd, Q, R); });
  }
}

aero::Controls TrackingController::update(double t_s, const SignalFrame& z, const aero::Controls& xi) {
  const auto n = static_cast<Eigen::Index>(states_.size());
  Eigen::VectorXd dx(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Signal s = states_[static_cast<std::size_t>(i)];
    dx(i) = signal_difference(s, z.value(s), x_trim_(i));
  }
  Eigen::VectorXd du;
  if (finite_horizon()) {
    const auto k = std::min<std::size_t>(static_cast<std::size_t>(samples_), tracker_.K.size() - 1);
    du = -tracker_.K[k] * dx + tracker_.u_ff[k];
  } else {
    du = steady_.control(dx, reference_offsets(schedule_, state_names_, t_s));
  }
  ++samples_;
  Eigen::Vector4d u = xi.as_vector();
  for (std::size_t j = 0; j < inputs_.size(); ++j) u(static_cast<int>(inputs_[j])) += du(static_cast<Eigen::Index>(j));
  return aero::Controls::from_vector(u);
}

std::string TrackingController::describe() const {
  std::ostringstream o;
  o << "lq_tracker (" << (finite_horizon() ? "finite horizon, " + std::to_string(tracker_.K.size()) + " steps"
                                           : std::string("steady state (9)"))
    << "), period " << period_s_ << " s, states [";
  for (std::size_t i = 0; i < state_names_.size(); ++i) o << (i ? " " : "") << state_names_[i];
  o << "], " << schedule_.size() << " reference steps";
  return o.str();
}

}  // namespace control
