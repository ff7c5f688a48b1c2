#pragma once
// One camera frame's attitude (and, from landmarks, position) estimate: the
// common result of the horizon and landmark estimators and the sensor
// (attitude_sensor.h, the API agreed in issue 6). Angles are the aerospace
// 3-2-1 Euler angles of R_NB (aero/rotation.h).
#include <Eigen/Core>
#include <string>

namespace vision {

struct AttitudeEstimate {                 // one camera frame's result
  double t_capture_s = 0.0;
  bool attitude_valid = false;            ///< roll and pitch (horizon or landmarks)
  bool heading_valid = false;             ///< psi (landmarks only)
  bool position_valid = false;            ///< p_N (landmarks only): the body origin (centre of gravity), not the lens
  double phi_rad = 0.0, theta_rad = 0.0, psi_rad = 0.0;
  Eigen::Vector3d p_N_m = Eigen::Vector3d::Zero();
  double quality = 0.0;                   ///< 0..1, documented per estimator (0 when not valid)
  std::string status;                     ///< "ok ..." or why not valid ("no horizon in view", "0 markers < 1 needed")
};

}  // namespace vision
