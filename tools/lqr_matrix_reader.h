#pragma once
// The matrices of a SYSTEM.yaml file (tools/lqr_system.h, form (a)): A, B, Q,
// R, N as lists of rows, Q_diag / R_diag as weights by name, with the
// loaders' errors (file, line, field, reason, fix). Internal to lqr_system.cpp.
#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "aero/yaml_fields.h"
#include "tools/lqr_system.h"

namespace tools::lqr_detail {

/// "rows x cols" as the messages write a size, e.g. "4x4".
std::string dims(Eigen::Index r, Eigen::Index c);

struct MatrixRead {
  Eigen::MatrixXd M;
  YAML::Mark mark;  ///< of the value
  FieldRef ref;
};

/// A matrix under `key` as a list of rows of numbers (a 1 x 1 matrix may be a
/// plain number); rows x cols must match when given (>= 0), `size_why` says why.
/// Precondition: `key` is present in `s`. Throws aero::LoadError.
MatrixRead read_matrix(const aero::yaml_fields::Section& s, const std::string& key, Eigen::Index rows,
                       Eigen::Index cols, const std::string& size_why);

/// A diagonal weight matrix from {name: weight, ...}; names not given weigh 0,
/// a negative weight is an error. Precondition: `key` is present in `root`.
MatrixRead read_diag(const aero::yaml_fields::Section& root, const std::string& key,
                     const std::vector<std::string>& names, const std::string& kind);

}  // namespace tools::lqr_detail
