#pragma once
// The mapping vehicle's path through the street and the INS-like errors of the poses the pipeline
// is given. Vehicle frame: x forward, y left, z up, origin on the ground under the rear axle's
// centre. Its attitude: heading (azimuth of forward, clockwise from north), pitch (nose up
// positive), roll (right side down positive); R_world_from_vehicle = Rz(90° - heading) Ry(-pitch) Rx(roll).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "skydome/core/pose.hpp"
#include "skydome/simulation/street_scene.hpp"

namespace skydome {

struct TrajectoryOptions {
  double speed_mps = 8.0;           ///< constant speed along the path
  double start_along_m = -30.0;     ///< where the path starts along the street
  double length_m = 60.0;           ///< path length
  double lane_offset_m = 0.0;       ///< across the street, + to the right of its centre line
  bool turn_at_crossroads = false;  ///< turn right into the cross street (needs crossroads)
  double turn_radius_m = 9.0;
  double sway_sigma_deg = 0.3;  ///< standard deviation of the body's true roll and pitch (smooth)
  std::uint64_t seed = 3;
  /// Throws InputError naming the field.
  void Check() const;
};

struct VehicleState {
  double time_s = 0;
  Eigen::Vector3d position_enu = Eigen::Vector3d::Zero();
  double heading_deg = 0, pitch_deg = 0, roll_deg = 0;
  Eigen::Quaterniond R_world_from_vehicle = Eigen::Quaterniond::Identity();
  /// The vehicle frame as a Pose (R_world_from_vehicle, origin).
  Pose AsPose() const { return Pose{R_world_from_vehicle, position_enu}; }
};

class Trajectory {
 public:
  /// A path along the street's centre line (plus lane offset) at constant speed, optionally
  /// turning right into the cross street. Throws InputError for bad options, for a turn without
  /// crossroads, or for a path that leaves the road.
  static Trajectory AlongStreet(const StreetScene& scene, const TrajectoryOptions& options);

  /// A straight path from `start_enu` (its z is the ground height) along azimuth `heading_deg`,
  /// for a street found in a real city model. Uses the options' speed, length, sway and seed
  /// (not start_along_m, lane_offset_m or the turn). Throws InputError for bad options.
  static Trajectory Straight(const Eigen::Vector3d& start_enu, double heading_deg, const TrajectoryOptions& options);

  double duration_s() const { return options_.length_m / options_.speed_mps; }
  /// The true state at a time in [0, duration] (clamped to it).
  VehicleState At(double time_s) const;
  const TrajectoryOptions& options() const { return options_; }

 private:
  Eigen::Vector2d StreetPoint(double s_m, double& heading_street_rad) const;
  void InitSway();
  TrajectoryOptions options_;
  Eigen::Vector2d along_enu_, across_enu_;
  double heading_offset_deg_ = 0;
  Eigen::Vector3d origin_enu_ = Eigen::Vector3d::Zero();  ///< street frame origin (ground height in z)
  double turn_start_m_ = 0;                               ///< path length where the arc begins (infinite: no turn)
  double sway_freq_hz_[6] = {}, sway_phase_[6] = {};
};

/// INS-like errors of the given poses: per axis, a first-order Gauss-Markov bias (correlation
/// time `correlation_time_s`) plus white noise; `white_fraction` of the variance is white.
struct PoseErrorOptions {
  double attitude_sigma_deg = 0.05;  ///< per axis (about east, north, up), total standard deviation
  double position_sigma_m = 0.03;    ///< per axis
  double correlation_time_s = 30.0;
  double white_fraction = 0.25;
  std::uint64_t seed = 5;
  void Check() const;
};

struct PoseError {
  Eigen::Vector3d rotation_rad = Eigen::Vector3d::Zero();  ///< small rotation vector, world frame
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

/// One error per time (ascending, else InputError); deterministic in options.seed.
std::vector<PoseError> SamplePoseErrors(std::span<const double> times_s, const PoseErrorOptions& options);

/// The pose with the error applied: R' = exp([rotation]x) R, C' = C + position.
Pose ApplyPoseError(const Pose& pose, const PoseError& error);

}  // namespace skydome
