#include "plugin/camera_setup.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plugin {

vision::Intrinsics camera_intrinsics(const aero::CameraSpec& c) {
  if (!c.explicit_intrinsics) return vision::Intrinsics::from_horizontal_fov(c.width_px, c.height_px, c.hfov_rad);
  vision::Intrinsics k;
  k.width_px = c.width_px;
  k.height_px = c.height_px;
  k.fx_px = c.fx_px;
  k.fy_px = c.fy_px;
  k.cx_px = c.cx_px;
  k.cy_px = c.cy_px;
  k.validate();
  return k;
}

vision::CameraMount camera_mount(const aero::CameraSpec& c) {
  vision::CameraMount m;
  m.r_B_m = c.position_B_m;
  m.R_BC = (Eigen::AngleAxisd(c.yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(c.pitch_rad, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(c.roll_rad, Eigen::Vector3d::UnitX()))
               .toRotationMatrix() *
           vision::CameraMount::forward_looking();
  return m;
}

std::vector<vision::GroundMarker> scene_markers(const aero::SceneSpec& s) {
  std::vector<vision::GroundMarker> out;
  for (const aero::MarkerSpec& m : s.markers) {
    vision::GroundMarker g;
    g.id = m.id;
    g.center_N_m = Eigen::Vector3d(m.north_m, m.east_m, -s.ground_altitude_m);
    g.size_m = m.size_m;
    g.yaw_rad = m.yaw_rad;
    out.push_back(g);
  }
  return out;
}

CameraScene camera_scene(const aero::SceneSpec& s) {
  auto bgr = [](const aero::Rgb& c) {
    return cv::Vec3b(static_cast<std::uint8_t>(c[2]), static_cast<std::uint8_t>(c[1]), static_cast<std::uint8_t>(c[0]));
  };
  CameraScene out;
  out.sky_top_bgr = bgr(s.sky_top_rgb);
  out.sky_horizon_bgr = bgr(s.sky_horizon_rgb);
  out.ground_bgr = bgr(s.ground_rgb);
  out.texture_seed = s.texture_seed;
  out.texture_scale_m = s.texture_scale_m;
  out.texture_contrast = s.texture_contrast;
  out.ground_down_m = -s.ground_altitude_m;
  if (s.runway.present) {
    RunwayPaint r;
    r.center_NE_m = Eigen::Vector2d(s.runway.north_m, s.runway.east_m);
    r.heading_rad = s.runway.heading_rad;
    r.length_m = s.runway.length_m;
    r.width_m = s.runway.width_m;
    r.markings = s.runway.markings;
    out.runways.push_back(r);
  }
  out.markers = scene_markers(s);
  return out;
}

ImageEffects camera_effects(const aero::CameraSpec& c) {
  ImageEffects e;
  e.noise_sigma = c.noise_sigma;
  e.blur_sigma_px = c.blur_sigma_px;
  e.exposure = c.exposure;
  e.seed = c.seed;
  return e;
}

Eigen::Vector3d body_half_extents_m(const aero::MassProperties& m) {
  const Eigen::Vector3d I(m.Ixx_kg_m2, m.Iyy_kg_m2, m.Izz_kg_m2);
  Eigen::Vector3d a;
  for (int i = 0; i < 3; ++i) {
    const double s = 3.0 * (I((i + 1) % 3) + I((i + 2) % 3) - I(i)) / (2.0 * m.mass_kg);
    a(i) = std::sqrt(std::max(s, 0.0));
  }
  const double floor_m = 0.01 * a.maxCoeff();
  return a.cwiseMax(floor_m);
}

std::vector<RenderBody> scenario_body_shapes(const aero::Scenario& sc) {
  std::vector<RenderBody> out;
  for (const auto& a : sc.aircraft) {
    RenderBody b;
    b.half_extents_B_m = body_half_extents_m(a.aircraft.mass);
    b.colour_bgr = cv::Vec3b(70, 70, 75);
    out.push_back(b);
  }
  for (const auto& r : sc.rigid_bodies) {
    RenderBody b;
    b.half_extents_B_m = body_half_extents_m(r.mass);
    b.colour_bgr = cv::Vec3b(40, 90, 200);
    out.push_back(b);
  }
  return out;
}

std::size_t camera_aircraft_index(const aero::Scenario& sc, const std::string& name) {
  for (std::size_t i = 0; i < sc.aircraft.size(); ++i) {
    const auto& a = sc.aircraft[i];
    if (name.empty() ? a.camera.present : a.name == name) {
      if (!a.camera.present) {
        throw std::invalid_argument("aircraft '" + name + "' has no camera: add 'camera:' to its entry in " +
                                    sc.source_file);
      }
      return i;
    }
  }
  if (name.empty()) {
    throw std::invalid_argument(sc.source_file + ": no aircraft has a camera; add 'camera: {resolution: [640, 480], "
                                "hfov_deg: 60}' to an aircraft entry");
  }
  std::string names;
  for (const auto& a : sc.aircraft) names += (names.empty() ? "" : ", ") + a.name;
  throw std::invalid_argument("--aircraft '" + name + "': no such aircraft in " + sc.source_file + " (aircraft: " +
                              names + ")");
}

}  // namespace plugin
