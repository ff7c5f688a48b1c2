// Readers of the synthetic camera's fields of a scenario: `scene:` at the top,
// `camera:` and `vision:` on an aircraft entry (data: aero/camera_spec.h;
// format: worlds/README.md "Camera and vision"). Every failure names the
// file, the line and the field (yaml_fields.h).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "aero/camera_spec.h"
#include "aero/scenario_loader_detail.h"
#include "aero/yaml_fields.h"

namespace aero {

const char* to_string(VisionEstimator e) {
  switch (e) {
    case VisionEstimator::Horizon: return "horizon";
    case VisionEstimator::Landmarks: return "landmarks";
    case VisionEstimator::Combined: return "combined";
  }
  return "?";
}

const char* to_string(VisionBetweenFrames b) {
  return b == VisionBetweenFrames::Hold ? "hold" : "integrate_rates";
}

const char* to_string(VisionOnLoss l) {
  switch (l) {
    case VisionOnLoss::Hold: return "hold";
    case VisionOnLoss::IntegrateRates: return "integrate_rates";
    case VisionOnLoss::Truth: return "truth";
  }
  return "?";
}

namespace scenario_detail {

using namespace yaml_fields;

namespace {

constexpr long long kMaxSeed = 9007199254740992LL;  // 2^53: every whole number below is exact in YAML's double
const Alts kCameraHeading = {{"heading_deg", kDeg}, {"heading_rad", 1.0}};
const Alts kWidth = {{"width_m", 1.0}, {"width_ft", kFt}};
const Alts kSize = {{"size_m", 1.0}, {"size_ft", kFt}};
const Alts kYaw = {{"yaw_deg", kDeg}, {"yaw_rad", 1.0}};
const Alts kPitch = {{"pitch_deg", kDeg}, {"pitch_rad", 1.0}};
const Alts kRoll = {{"roll_deg", kDeg}, {"roll_rad", 1.0}};
const Alts kDepression = {{"depression_deg", kDeg}, {"depression_rad", 1.0}};
const Alts kHfov = {{"hfov_deg", kDeg}, {"hfov_rad", 1.0}};
const Alts kScale = {{"texture_scale_m", 1.0}, {"texture_scale_ft", kFt}};

/// [r, g, b], each a whole number 0..255; `def` when absent.
Rgb read_rgb(const Section& s, const std::string& key, const Rgb& def) {
  const auto l = s.list(key, false, "three whole numbers [red, green, blue] in 0..255", "");
  if (!l) return def;
  const Reader& r = s.reader();
  const std::string fix = "write " + key + ": [red, green, blue], each a whole number 0..255";
  if (l->size() != 3) r.fail(l->node.Mark(), l->path, "must have 3 entries, got " + std::to_string(l->size()), fix);
  Rgb c{};
  for (std::size_t i = 0; i < 3; ++i) {
    const double x = read_number(r, l->at(i), l->mark, l->field(i), "a colour component 0..255");
    if (x != std::floor(x) || x < 0.0 || x > 255.0) {
      r.fail(l->mark_of(i), l->field(i), "must be a whole number 0..255 (got " + l->at(i).Scalar() + ")", fix);
    }
    c[i] = static_cast<int>(x);
  }
  return c;
}

double positive(const Section& s, const Alts& alts, double def, const std::string& what) {
  const Quantity q = s.quantity(alts, false, def, what);
  if (q.present) require_positive(s.reader(), q, "give " + what + " > 0");
  return q.si;
}

double non_negative(const Section& s, const Alts& alts, double def, const std::string& what) {
  const Quantity q = s.quantity(alts, false, def, what);
  if (q.present) require_at_least(s.reader(), q, 0.0, "give " + what + " >= 0");
  return q.si;
}

RunwaySpec read_runway(const Section& scene) {
  RunwaySpec rw;
  const auto s = scene.sub("runway", keys_of({&kNorth, &kEast, &kCameraHeading, &kLength, &kWidth}, {"markings"}),
                           "the runway (north_m, east_m, heading_deg, length_m, width_m, markings)", false);
  if (!s) return rw;
  rw.present = true;
  rw.north_m = s->quantity(kNorth, false, 0.0, "the runway centre's north coordinate").si;
  rw.east_m = s->quantity(kEast, false, 0.0, "the runway centre's east coordinate").si;
  const Quantity h = s->quantity(kCameraHeading, false, 0.0, "the runway heading from north");
  require_abs_below(s->reader(), h, 2.0 * M_PI + 1e-12, "360 deg");
  rw.heading_rad = h.si;
  const Quantity len = s->quantity(kLength, false, rw.length_m, "the runway length");
  if (len.present) require_positive(s->reader(), len, "give the runway length > 0");
  // The texture paints a centre-line dash every 50 m: a bound keeps it finite
  // (a 1e15 m runway drew for hours). The longest runways are ~5.5 km.
  constexpr double kMaxRunwayLength_m = 20000.0;
  if (len.si > kMaxRunwayLength_m) {
    fail_at(s->reader(), len, "is longer than any runway (at most 20 km, got " + fmt(len.si) + " m)",
            "give the runway length in metres (length_m) or feet (length_ft)");
  }
  rw.length_m = len.si;
  const Quantity w = s->quantity(kWidth, false, rw.width_m, "the runway width");
  if (w.present) require_positive(s->reader(), w, "give the runway width > 0");
  if (w.si > rw.length_m) {
    fail_at(s->reader(), w, "must not exceed the runway length (" + fmt(rw.length_m) + " m)",
            "give the width across the runway, the length along it");
  }
  rw.width_m = w.si;
  rw.markings = s->boolean("markings", true, "paint the runway markings");
  return rw;
}

std::vector<MarkerSpec> read_markers(const Section& scene) {
  std::vector<MarkerSpec> out;
  const auto l = scene.list("markers", false, "ground markers {id, north_m, east_m, size_m, yaw_deg}", "");
  if (!l) return out;
  const Reader& r = scene.reader();
  std::map<int, int> lines;  // id -> line of its first use
  for (std::size_t i = 0; i < l->size(); ++i) {
    const Section m(r, l->at(i), l->field(i), l->mark_of(i), keys_of({&kNorth, &kEast, &kSize, &kYaw}, {"id"}),
                    "marker fields (id, north_m, east_m, size_m, yaw_deg)");
    MarkerSpec mk;
    mk.id = static_cast<int>(m.integer("id", true, 0, 0, 49, "the ArUco id in DICT_4X4_50"));
    const YAML::Mark id_mark = m.find("id")->value.Mark();
    const auto seen = lines.find(mk.id);
    if (seen != lines.end()) {
      r.fail(id_mark, m.field("id"),
             "id " + std::to_string(mk.id) + " is used twice (first on line " + std::to_string(seen->second) + ")",
             "give every marker its own id (0..49): the estimator tells them apart by it");
    }
    lines.emplace(mk.id, line_of(id_mark));
    mk.north_m = m.quantity(kNorth, true, 0.0, "the marker centre's north coordinate").si;
    mk.east_m = m.quantity(kEast, true, 0.0, "the marker centre's east coordinate").si;
    mk.size_m = positive(m, kSize, mk.size_m, "the side of the marker's black square");
    mk.yaw_rad = m.quantity(kYaw, false, 0.0, "the marker's rotation from north").si;
    out.push_back(mk);
  }
  return out;
}

}  // namespace

SceneSpec read_scene(const Section& root, const GroundSettings& ground) {
  SceneSpec sc;
  sc.ground_altitude_m = ground.altitude_m;
  const auto s = root.sub("scene",
                          keys_of({&kScale}, {"sky_top_rgb", "sky_horizon_rgb", "ground_rgb", "texture_seed",
                                              "texture_contrast", "runway", "markers"}),
                          "the camera's scene (colours, texture, runway, markers)", false);
  if (!s) return sc;
  sc.present = true;
  sc.sky_top_rgb = read_rgb(*s, "sky_top_rgb", sc.sky_top_rgb);
  sc.sky_horizon_rgb = read_rgb(*s, "sky_horizon_rgb", sc.sky_horizon_rgb);
  sc.ground_rgb = read_rgb(*s, "ground_rgb", sc.ground_rgb);
  sc.texture_seed = static_cast<std::uint64_t>(s->integer("texture_seed", false, 1, 0, kMaxSeed, "the texture seed"));
  sc.texture_scale_m = positive(*s, kScale, sc.texture_scale_m, "the texture tile's side on the ground");
  const Quantity c = s->quantity({{"texture_contrast", 1.0}}, false, sc.texture_contrast, "the texture contrast");
  if (c.present && !(c.si >= 0.0 && c.si <= 1.0)) {
    fail_at(s->reader(), c, "must lie between 0 and 1", "give the relative brightness variation, 0 (flat) .. 1");
  }
  sc.texture_contrast = c.si;
  sc.runway = read_runway(*s);
  sc.markers = read_markers(*s);
  return sc;
}

CameraSpec read_camera(const Section& aircraft_entry) {
  CameraSpec cam;
  const std::vector<std::string> keys =
      keys_of({&kHfov, &kYaw, &kPitch, &kRoll, &kDepression},
              {"resolution", "fx_px", "fy_px", "cx_px", "cy_px", "position_m", "rate_hz", "latency_s", "noise_sigma",
               "blur_sigma_px", "exposure", "seed"});
  const auto s = aircraft_entry.sub("camera", keys, "the camera (resolution, hfov_deg, mount, rate, ...)", false);
  if (!s) return cam;
  const Reader& r = s->reader();
  cam.present = true;

  if (const auto res = s->list("resolution", false, "[width, height] in pixels", "")) {
    const std::string fix = "write resolution: [width, height], whole numbers of pixels, e.g. [640, 480]";
    if (res->size() != 2) r.fail(res->node.Mark(), res->path, "must have 2 entries, got " + std::to_string(res->size()), fix);
    int wh[2] = {0, 0};
    for (std::size_t i = 0; i < 2; ++i) {
      const double x = read_number(r, res->at(i), res->mark, res->field(i), "a number of pixels");
      if (x != std::floor(x) || x < 1.0 || x > 16384.0) {
        r.fail(res->mark_of(i), res->field(i), "must be a whole number of pixels 1..16384 (got " + res->at(i).Scalar() + ")",
               fix);
      }
      wh[i] = static_cast<int>(x);
    }
    cam.width_px = wh[0];
    cam.height_px = wh[1];
  }

  // Intrinsics: hfov (square pixels, centred) or all four of fx, fy, cx, cy.
  const char* k4[] = {"fx_px", "fy_px", "cx_px", "cy_px"};
  const Section::Entry* any_k = nullptr;
  for (const char* k : k4) {
    if (!any_k) any_k = s->find(k);
  }
  const Section::Entry* hfov = one_of(*s, kHfov);
  if (hfov && any_k) {
    r.fail(any_k->key_node.Mark(), s->field(any_k->key),
           "cannot be given together with '" + s->field(hfov->key) + "' (line " +
               std::to_string(line_of(hfov->key_node.Mark())) + ")",
           "give either hfov_deg (square pixels, centred principal point) or all of fx_px, fy_px, cx_px, cy_px");
  }
  if (any_k) {
    cam.explicit_intrinsics = true;
    double* dst[] = {&cam.fx_px, &cam.fy_px, &cam.cx_px, &cam.cy_px};
    for (int i = 0; i < 4; ++i) {
      if (!s->has(k4[i])) {
        r.fail(s->mark(), s->field(k4[i]), "missing (explicit intrinsics need all of fx_px, fy_px, cx_px, cy_px)",
               "add it, or give hfov_deg instead");
      }
      const Quantity q = s->quantity({{k4[i], 1.0}}, true, 0.0, "the intrinsic " + std::string(k4[i]));
      if (i < 2) require_positive(r, q, "give the focal length in pixels > 0");
      *dst[i] = q.si;
    }
  } else {
    const Quantity q = s->quantity(kHfov, false, cam.hfov_rad, "the horizontal field of view");
    if (q.present && !(q.si > 0.0 && q.si < M_PI)) {
      fail_at(r, q, "must lie strictly between 0 and 180 deg", "give the horizontal field of view, e.g. hfov_deg: 60");
    }
    cam.hfov_rad = q.si;
  }

  // Mount.
  if (const auto pos = s->list("position_m", false, "[x, y, z] in body axes, metres", "")) {
    const std::string fix = "write position_m: [x, y, z], the lens centre in body axes (FRD) in metres";
    if (pos->size() != 3) r.fail(pos->node.Mark(), pos->path, "must have 3 entries, got " + std::to_string(pos->size()), fix);
    for (std::size_t i = 0; i < 3; ++i) {
      cam.position_B_m(static_cast<Eigen::Index>(i)) =
          read_number(r, pos->at(i), pos->mark, pos->field(i), "a coordinate in metres");
    }
  }
  const Section::Entry* pitch = one_of(*s, kPitch);
  const Section::Entry* dep = one_of(*s, kDepression);
  if (pitch && dep) {
    r.fail(dep->key_node.Mark(), s->field(dep->key),
           "cannot be given together with '" + s->field(pitch->key) + "' (line " +
               std::to_string(line_of(pitch->key_node.Mark())) + ")",
           "depression d is pitch -d: give one of them");
  }
  const Quantity yaw = s->quantity(kYaw, false, 0.0, "the mount's yaw from the nose");
  require_abs_below(r, yaw, M_PI + 1e-12, "180 deg");
  cam.yaw_rad = yaw.si;
  if (dep) {
    const Quantity d = s->quantity(kDepression, true, 0.0, "the mount's depression below the nose");
    require_abs_below(r, d, 0.5 * M_PI + 1e-12, "90 deg");
    cam.pitch_rad = -d.si;
  } else {
    const Quantity p = s->quantity(kPitch, false, 0.0, "the mount's pitch above the nose");
    require_abs_below(r, p, 0.5 * M_PI + 1e-12, "90 deg");
    cam.pitch_rad = p.si;
  }
  const Quantity roll = s->quantity(kRoll, false, 0.0, "the mount's roll about its optical axis");
  require_abs_below(r, roll, M_PI + 1e-12, "180 deg");
  cam.roll_rad = roll.si;

  // Timing and image effects.
  cam.rate_hz = positive(*s, {{"rate_hz", 1.0}}, cam.rate_hz, "the frame rate in Hz");
  cam.latency_s = non_negative(*s, {{"latency_s", 1.0}}, cam.latency_s, "the latency in s");
  cam.noise_sigma = non_negative(*s, {{"noise_sigma", 1.0}}, cam.noise_sigma, "the pixel noise in grey levels");
  cam.blur_sigma_px = non_negative(*s, {{"blur_sigma_px", 1.0}}, cam.blur_sigma_px, "the blur in pixels");
  cam.exposure = positive(*s, {{"exposure", 1.0}}, cam.exposure, "the exposure gain");
  cam.seed = static_cast<std::uint64_t>(s->integer("seed", false, 0, 0, kMaxSeed, "the noise seed"));

  // The principal point may lie anywhere; the image must be reasonable.
  if (cam.explicit_intrinsics) {
    for (const char* k : {"cx_px", "cy_px"}) {
      const double v = k[1] == 'x' ? cam.cx_px : cam.cy_px;
      const int n = k[1] == 'x' ? cam.width_px : cam.height_px;
      if (v < -0.5 || v > n - 0.5) {
        r.fail(s->find(k)->value.Mark(), s->field(k),
               "lies outside the image (0 .. " + std::to_string(n - 1) + " px)",
               "give the principal point inside the image, about (width - 1) / 2, (height - 1) / 2");
      }
    }
  }
  return cam;
}

VisionSpec read_vision(const Section& aircraft_entry, const std::vector<ControllerSpec>& controllers,
                       const CameraSpec& camera, const SceneSpec& scene) {
  VisionSpec v;
  const auto s = aircraft_entry.sub("vision", {"estimator", "on_loss", "max_hold_s", "between_frames", "correction_time_s", "feeds"},
                                    "the vision-fed attitude (estimator, on_loss, max_hold_s, between_frames, "
                                    "correction_time_s, feeds)", false);
  if (!s) return v;
  const Reader& r = s->reader();
  if (!camera.present) {
    r.fail(aircraft_entry.key_mark("vision"), aircraft_entry.field("vision"), "needs a 'camera:' on the same aircraft",
           "add 'camera: {resolution: [640, 480], hfov_deg: 60, depression_deg: 10}' to the aircraft");
  }
  v.present = true;
  const std::string e = s->choice("estimator", {"horizon", "landmarks", "combined"}, "combined", "attitude estimator");
  v.estimator = e == "horizon" ? VisionEstimator::Horizon
                               : (e == "landmarks" ? VisionEstimator::Landmarks : VisionEstimator::Combined);
  if (v.estimator == VisionEstimator::Landmarks && scene.markers.empty()) {
    r.fail(s->find("estimator")->value.Mark(), s->field("estimator"), "landmarks needs markers, and the scene has none",
           "add 'scene: {markers: [{id: 0, north_m: 500, east_m: 0, size_m: 20}, ...]}' along the track, "
           "or use estimator horizon or combined");
  }
  const std::string l = s->choice("on_loss", {"hold", "integrate_rates", "truth"}, "hold", "policy without an estimate");
  v.on_loss = l == "hold" ? VisionOnLoss::Hold : (l == "truth" ? VisionOnLoss::Truth : VisionOnLoss::IntegrateRates);
  v.max_hold_s = positive(*s, {{"max_hold_s", 1.0}}, v.max_hold_s, "the longest hold of the last estimate, s");
  const std::string b = s->choice("between_frames", {"hold", "integrate_rates"}, "hold", "what is seen between frames");
  v.between_frames = b == "hold" ? VisionBetweenFrames::Hold : VisionBetweenFrames::IntegrateRates;
  v.correction_time_s = non_negative(*s, {{"correction_time_s", 1.0}}, v.correction_time_s,
                                     "the blend's time constant in s (0: reset to each estimate)");

  const Section::Entry* f = s->find("feeds");
  if (!f) return v;
  const std::string fix = "write feeds: all, or a list of the aircraft's controllers by index (0 = the first) or type";
  if (f->value.IsScalar() && f->value.Scalar() == "all") return v;
  if (!f->value.IsSequence() || f->value.size() == 0) {
    r.fail(f->value.IsNull() ? f->key_node.Mark() : f->value.Mark(), s->field("feeds"),
           "must be 'all' or a non-empty list, got " + describe_kind(f->value), fix);
  }
  v.feeds_all = false;
  for (std::size_t i = 0; i < f->value.size(); ++i) {
    const YAML::Node n = f->value[i];
    const std::string field = s->field("feeds") + "[" + std::to_string(i) + "]";
    if (!n.IsScalar()) r.fail(n.Mark(), field, "must be an index or a controller type, got " + describe_kind(n), fix);
    const std::string& text = n.Scalar();
    int index = -1;
    std::vector<std::string> types;
    for (std::size_t c = 0; c < controllers.size(); ++c) {
      types.push_back(controllers[c].type);
      if (index < 0 && controllers[c].type == text) index = static_cast<int>(c);
    }
    if (index < 0 && !text.empty() && text.find_first_not_of("0123456789") == std::string::npos && text.size() < 9) {
      index = std::stoi(text);
      if (index >= static_cast<int>(controllers.size())) {
        r.fail(n.Mark(), field,
               "controller index " + text + " does not exist (the aircraft has " + std::to_string(controllers.size()) +
                   " controllers)",
               "give an index 0.." + std::to_string(static_cast<int>(controllers.size()) - 1) + ", or a type");
      }
    }
    if (index < 0) {
      const std::string best = closest(text, types);
      r.fail(n.Mark(), field, "names no controller of this aircraft ('" + text + "')",
             "use an index or one of the types " + join(types) + (best.empty() ? "" : " (did you mean '" + best + "'?)"));
    }
    for (int already : v.feeds) {
      if (already == index) r.fail(n.Mark(), field, "names controller " + std::to_string(index) + " twice", fix);
    }
    v.feeds.push_back(index);
  }
  return v;
}

}  // namespace scenario_detail
}  // namespace aero
