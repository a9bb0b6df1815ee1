#include "skydome/simulation/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "skydome/core/error.hpp"
#include "street_random.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void Require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

}  // namespace

void TrajectoryOptions::Check() const {
  const std::pair<const char*, double> numbers[] = {
      {"speed_mps", speed_mps},         {"start_along_m", start_along_m}, {"length_m", length_m},
      {"lane_offset_m", lane_offset_m}, {"turn_radius_m", turn_radius_m}, {"sway_sigma_deg", sway_sigma_deg}};
  for (const auto& [name, value] : numbers)
    Require(std::isfinite(value), std::string("trajectory option '") + name + "': is not finite");
  Require(speed_mps > 0, "trajectory option 'speed_mps': must be > 0");
  Require(length_m > 0, "trajectory option 'length_m': must be > 0");
  Require(turn_radius_m >= 3, "trajectory option 'turn_radius_m': must be >= 3 m");
  Require(sway_sigma_deg >= 0 && sway_sigma_deg < 10, "trajectory option 'sway_sigma_deg': must be in [0, 10)");
}

Trajectory Trajectory::AlongStreet(const StreetScene& scene, const TrajectoryOptions& options) {
  options.Check();
  const StreetSceneOptions& so = scene.options;
  Require(std::abs(options.lane_offset_m) + 1.0 <= scene.road_half_width_m(),
          "trajectory option 'lane_offset_m': the vehicle (2 m wide) would leave the road");
  Trajectory t;
  t.options_ = options;
  t.along_enu_ = scene.along_enu;
  t.across_enu_ = scene.across_enu;
  t.heading_offset_deg_ = so.street_heading_deg;
  t.turn_start_m_ = std::numeric_limits<double>::infinity();
  if (options.turn_at_crossroads) {
    Require(so.crossroads, "trajectory option 'turn_at_crossroads': the street has no crossroads");
    Require(options.turn_radius_m + options.lane_offset_m < 0.5 * so.street_width_m + 0.5 * so.cross_street_width_m,
            "trajectory option 'turn_radius_m': the turn would cut the corner building");
    t.turn_start_m_ = -options.turn_radius_m - options.start_along_m;
    Require(t.turn_start_m_ >= 0, "trajectory option 'start_along_m': must lie before the turn");
  } else {
    Require(options.start_along_m >= -0.5 * so.street_length_m - 60 &&
                options.start_along_m + options.length_m <= 0.5 * so.street_length_m + 60,
            "trajectory options 'start_along_m'/'length_m': the path leaves the modelled street");
  }
  t.InitSway();
  return t;
}

Trajectory Trajectory::Straight(const Eigen::Vector3d& start_enu, double heading_deg,
                                const TrajectoryOptions& options) {
  options.Check();
  Require(start_enu.allFinite() && std::isfinite(heading_deg), "straight trajectory: start or heading not finite");
  Trajectory t;
  t.options_ = options;
  t.options_.start_along_m = 0;
  t.options_.lane_offset_m = 0;
  t.options_.turn_at_crossroads = false;
  const double h = heading_deg * kDeg;
  t.along_enu_ = Eigen::Vector2d(std::sin(h), std::cos(h));
  t.across_enu_ = Eigen::Vector2d(std::cos(h), -std::sin(h));
  t.heading_offset_deg_ = heading_deg;
  t.origin_enu_ = start_enu;
  t.turn_start_m_ = std::numeric_limits<double>::infinity();
  t.InitSway();
  return t;
}

void Trajectory::InitSway() {
  street_random::Rng rng(options_.seed);
  for (int k = 0; k < 6; ++k) {
    sway_freq_hz_[k] = rng.Uniform(0.15, 0.8);
    sway_phase_[k] = rng.Uniform(0, 2 * std::numbers::pi);
  }
}

Eigen::Vector2d Trajectory::StreetPoint(double s, double& heading_street_rad) const {
  const double x0 = options_.lane_offset_m, r = options_.turn_radius_m;
  if (s <= turn_start_m_) {
    heading_street_rad = 0;
    return {x0, options_.start_along_m + s};
  }
  const double y_turn = options_.start_along_m + turn_start_m_, arc = 0.5 * std::numbers::pi * r;
  if (s <= turn_start_m_ + arc) {
    const double a = (s - turn_start_m_) / r;  // turned angle, to the right
    heading_street_rad = a;
    return {x0 + r - r * std::cos(a), y_turn + r * std::sin(a)};
  }
  heading_street_rad = 0.5 * std::numbers::pi;
  return {x0 + r + (s - turn_start_m_ - arc), y_turn + r};
}

VehicleState Trajectory::At(double time_s) const {
  VehicleState v;
  v.time_s = std::clamp(time_s, 0.0, duration_s());
  double heading_rad = 0;
  const Eigen::Vector2d st = StreetPoint(v.time_s * options_.speed_mps, heading_rad);
  const Eigen::Vector2d p = origin_enu_.head<2>() + st.x() * across_enu_ + st.y() * along_enu_;
  v.position_enu = Eigen::Vector3d(p.x(), p.y(), origin_enu_.z());
  v.heading_deg = heading_offset_deg_ + heading_rad / kDeg;
  // Three sines per angle of amplitude sigma sqrt(2/3): variance sigma^2, smooth.
  const double a = options_.sway_sigma_deg * std::sqrt(2.0 / 3.0);
  for (int k = 0; k < 3; ++k) {
    v.roll_deg += a * std::sin(2 * std::numbers::pi * sway_freq_hz_[k] * v.time_s + sway_phase_[k]);
    v.pitch_deg += a * std::sin(2 * std::numbers::pi * sway_freq_hz_[k + 3] * v.time_s + sway_phase_[k + 3]);
  }
  v.R_world_from_vehicle = Eigen::AngleAxisd((90.0 - v.heading_deg) * kDeg, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(-v.pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(v.roll_deg * kDeg, Eigen::Vector3d::UnitX());
  return v;
}

void PoseErrorOptions::Check() const {
  const std::pair<const char*, double> numbers[] = {{"attitude_sigma_deg", attitude_sigma_deg},
                                                    {"position_sigma_m", position_sigma_m},
                                                    {"correlation_time_s", correlation_time_s},
                                                    {"white_fraction", white_fraction}};
  for (const auto& [name, value] : numbers)
    Require(std::isfinite(value), std::string("pose error option '") + name + "': is not finite");
  Require(attitude_sigma_deg >= 0, "pose error option 'attitude_sigma_deg': must be >= 0");
  Require(position_sigma_m >= 0, "pose error option 'position_sigma_m': must be >= 0");
  Require(correlation_time_s > 0, "pose error option 'correlation_time_s': must be > 0");
  Require(white_fraction >= 0 && white_fraction <= 1, "pose error option 'white_fraction': must be in [0, 1]");
}

std::vector<PoseError> SamplePoseErrors(std::span<const double> times_s, const PoseErrorOptions& o) {
  o.Check();
  for (std::size_t i = 0; i < times_s.size(); ++i) {
    Require(std::isfinite(times_s[i]), "pose error times: time " + std::to_string(i) + " is not finite");
    Require(i == 0 || times_s[i] >= times_s[i - 1], "pose error times: not ascending at " + std::to_string(i));
  }
  street_random::Rng rng(o.seed);
  const double sigma[6] = {o.attitude_sigma_deg * kDeg, o.attitude_sigma_deg * kDeg, o.attitude_sigma_deg * kDeg,
                           o.position_sigma_m,          o.position_sigma_m,          o.position_sigma_m};
  double bias[6];
  for (int k = 0; k < 6; ++k) bias[k] = std::sqrt(1 - o.white_fraction) * sigma[k] * rng.Normal();
  std::vector<PoseError> out(times_s.size());
  for (std::size_t i = 0; i < times_s.size(); ++i) {
    // Exact discretisation of the Gauss-Markov process between the two times.
    const double phi = i == 0 ? 1.0 : std::exp(-(times_s[i] - times_s[i - 1]) / o.correlation_time_s);
    double e[6];
    for (int k = 0; k < 6; ++k) {
      const double sb = std::sqrt(1 - o.white_fraction) * sigma[k], sw = std::sqrt(o.white_fraction) * sigma[k];
      bias[k] = phi * bias[k] + std::sqrt(1 - phi * phi) * sb * rng.Normal();
      e[k] = bias[k] + sw * rng.Normal();
    }
    out[i].rotation_rad = Eigen::Vector3d(e[0], e[1], e[2]);
    out[i].position_m = Eigen::Vector3d(e[3], e[4], e[5]);
  }
  return out;
}

Pose ApplyPoseError(const Pose& pose, const PoseError& error) {
  Pose out = pose;
  const double angle = error.rotation_rad.norm();
  if (angle > 0) {
    out.R_world_from_camera =
        (Eigen::Quaterniond(Eigen::AngleAxisd(angle, error.rotation_rad / angle)) * pose.R_world_from_camera)
            .normalized();
  }
  out.C_world += error.position_m;
  return out;
}

}  // namespace skydome
