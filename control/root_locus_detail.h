#pragma once
// The pieces of control/root_locus.cpp that control/gain_design.cpp builds on
// (not part of the public API).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "control/root_locus.h"
#include "control/state_space.h"

namespace control::detail {

/// `next` reordered so that next(b) continues branch b of `prev` (same sizes):
/// greedy nearest matching over all pairs, closest first.
Eigen::VectorXcd match(const Eigen::VectorXcd& prev, const Eigen::VectorXcd& next);

/// samples >= 2 gains evenly spaced from k_min to k_max (last exactly k_max).
/// Throws std::invalid_argument "WHO: ..." unless k_min < k_max are finite and samples >= 2.
std::vector<double> uniform(double k_min, double k_max, int samples, const char* who);

/// The state-space root locus (root_locus(sys, measured, input, gains,
/// options)); *evaluations, when given, counts the closed loops solved.
RootLocus state_space_locus(const StateSpace& sys, const std::string& measured, const std::string& input,
                            std::vector<double> gains, const RootLocusOptions& options, int* evaluations);

}  // namespace control::detail
