// The vehicle's path and the INS-like pose errors. References: the path's closed-form geometry
// (line and quarter circle), the variance of a sum of sines, and the Gauss-Markov process's
// autocorrelation (1 - f) exp(-dt / tau) at lag dt.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/simulation/trajectory.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const StreetScene& Straight() {
  static const StreetScene s = BuildStreetScene({});
  return s;
}

TEST(Trajectory, StraightAlongTheStreetAtConstantSpeed) {
  TrajectoryOptions o;
  o.sway_sigma_deg = 0;
  const Trajectory t = Trajectory::AlongStreet(Straight(), o);
  EXPECT_DOUBLE_EQ(t.duration_s(), 60.0 / 8.0);
  for (double time : {0.0, 1.0, 3.3, 7.5}) {
    const VehicleState v = t.At(time);
    EXPECT_NEAR(v.position_enu.x(), 0.0, 1e-12);
    EXPECT_NEAR(v.position_enu.y(), -30.0 + 8.0 * time, 1e-12);
    EXPECT_NEAR(v.heading_deg, 0.0, 1e-12);
    // Forward (vehicle x) points north, left (vehicle y) west, up up.
    EXPECT_NEAR((v.R_world_from_vehicle * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
    EXPECT_NEAR((v.R_world_from_vehicle * Eigen::Vector3d::UnitY() + Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);
  }
}

TEST(Trajectory, HeadingFollowsTheStreetHeading) {
  StreetSceneOptions so;
  so.street_heading_deg = 30.0;
  const StreetScene s = BuildStreetScene(so);
  TrajectoryOptions o;
  o.sway_sigma_deg = 0;
  const VehicleState v = Trajectory::AlongStreet(s, o).At(2.0);
  const Eigen::Vector3d fwd = v.R_world_from_vehicle * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(fwd.x(), std::sin(30 * kDeg), 1e-12);  // azimuth 30 deg, clockwise from north
  EXPECT_NEAR(fwd.y(), std::cos(30 * kDeg), 1e-12);
  EXPECT_NEAR(v.position_enu.head<2>().dot(Eigen::Vector2d(std::cos(30 * kDeg), -std::sin(30 * kDeg))), 0, 1e-9);
}

TEST(Trajectory, RightTurnAtTheCrossroadsIsAQuarterCircle) {
  StreetSceneOptions so;
  so.crossroads = true;
  const StreetScene s = BuildStreetScene(so);
  TrajectoryOptions o;
  o.turn_at_crossroads = true;
  o.sway_sigma_deg = 0;
  const Trajectory t = Trajectory::AlongStreet(s, o);
  const double r = o.turn_radius_m;
  const Eigen::Vector2d centre(r, -r);
  const double arc_start_s = (-r - o.start_along_m) / o.speed_mps, arc_s = 0.5 * std::numbers::pi * r / o.speed_mps;
  for (double f : {0.1, 0.5, 0.9}) {
    const VehicleState v = t.At(arc_start_s + f * arc_s);
    EXPECT_NEAR((v.position_enu.head<2>() - centre).norm(), r, 1e-9);
    EXPECT_NEAR(v.heading_deg, 90.0 * f, 1e-9);
  }
  const VehicleState end = t.At(t.duration_s());
  EXPECT_NEAR(end.heading_deg, 90.0, 1e-12);
  EXPECT_NEAR(end.position_enu.y(), 0.0, 1e-9);  // on the cross street's centre line
  EXPECT_GT(end.position_enu.x(), r);
}

TEST(Trajectory, SwayHasTheAskedSpreadAndSigns) {
  TrajectoryOptions o;
  o.length_m = 8000;  // long, for the statistics
  const Trajectory t = Trajectory::AlongStreet(BuildStreetScene({.street_length_m = 8000}), [&] {
    o.start_along_m = -4000;
    return o;
  }());
  double sr = 0, sp = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const VehicleState v = t.At(t.duration_s() * i / n);
    sr += v.roll_deg * v.roll_deg;
    sp += v.pitch_deg * v.pitch_deg;
    if (i == 1234) {  // nose up: forward climbs by sin(pitch); roll right down: left rises
      EXPECT_NEAR((v.R_world_from_vehicle * Eigen::Vector3d::UnitX()).z(), std::sin(v.pitch_deg * kDeg), 1e-12);
      EXPECT_NEAR((v.R_world_from_vehicle * Eigen::Vector3d::UnitY()).z(),
                  std::sin(v.roll_deg * kDeg) * std::cos(v.pitch_deg * kDeg), 1e-12);
    }
  }
  EXPECT_NEAR(std::sqrt(sr / n), 0.3, 0.05);
  EXPECT_NEAR(std::sqrt(sp / n), 0.3, 0.05);
}

TEST(PoseErrors, StandardDeviationsAndCorrelationMatchTheOptions) {
  PoseErrorOptions o;
  o.correlation_time_s = 2.0;
  std::vector<double> times;
  for (int i = 0; i < 40000; ++i) times.push_back(0.5 * i);
  const auto e = SamplePoseErrors(times, o);
  for (int axis = 0; axis < 3; ++axis) {
    double a2 = 0, p2 = 0, lag = 0;
    for (std::size_t i = 0; i < e.size(); ++i) {
      a2 += e[i].rotation_rad[axis] * e[i].rotation_rad[axis];
      p2 += e[i].position_m[axis] * e[i].position_m[axis];
      if (i) lag += e[i].position_m[axis] * e[i - 1].position_m[axis];
    }
    EXPECT_NEAR(std::sqrt(a2 / e.size()) / kDeg, 0.05, 0.004) << axis;
    EXPECT_NEAR(std::sqrt(p2 / e.size()), 0.03, 0.0025) << axis;
    EXPECT_NEAR(lag / p2, 0.75 * std::exp(-0.5 / 2.0), 0.03) << axis;
  }
}

TEST(PoseErrors, AppliedErrorMovesThePoseByItsSize) {
  Pose p;
  p.C_world = {1, 2, 3};
  PoseError err;
  err.rotation_rad = {0.001, 0, 0};
  err.position_m = {0.03, 0, 0};
  const Pose q = ApplyPoseError(p, err);
  EXPECT_NEAR(q.R_world_from_camera.angularDistance(p.R_world_from_camera), 0.001, 1e-12);
  EXPECT_NEAR((q.C_world - p.C_world).norm(), 0.03, 1e-15);
}

TEST(PoseErrors, SameSeedSameErrors) {
  const std::vector<double> t = {0, 1, 2, 3};
  const auto a = SamplePoseErrors(t, {}), b = SamplePoseErrors(t, {});
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(a[i].position_m, b[i].position_m);
}

TEST(Trajectory, BadOptionsAreInputErrors) {
  TrajectoryOptions o;
  o.speed_mps = 0;
  EXPECT_THROW(Trajectory::AlongStreet(Straight(), o), InputError);
  o = {};
  o.lane_offset_m = 8;  // on the sidewalk
  EXPECT_THROW(Trajectory::AlongStreet(Straight(), o), InputError);
  o = {};
  o.turn_at_crossroads = true;  // no crossroads in this street
  EXPECT_THROW(Trajectory::AlongStreet(Straight(), o), InputError);
  o = {};
  o.length_m = 1000;  // beyond the modelled street
  EXPECT_THROW(Trajectory::AlongStreet(Straight(), o), InputError);
  const std::vector<double> backwards = {1.0, 0.5};
  EXPECT_THROW(SamplePoseErrors(backwards, {}), InputError);
  PoseErrorOptions pe;
  pe.attitude_sigma_deg = -1;
  EXPECT_THROW(SamplePoseErrors(std::vector<double>{0.0}, pe), InputError);
}

}  // namespace
}  // namespace skydome
