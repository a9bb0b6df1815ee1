#pragma once
// The mobile-mapping lidar: a rotating multi-beam scanner and a vertical profiler on the vehicle,
// shot with the ray caster on the TRUE world along the trajectory and accumulated. No return from
// the sky or from glass; leaves return a pulse with a probability, else it passes on to what lies
// behind; Gaussian range noise; the whole cloud misregistered by a small constant rigid motion,
// as a real delivery is. A multi-beam scanner alone never sees the rooflines of a tall street:
// its beams stop at max_elevation_deg; the profiler sweeps a full circle across the street.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "skydome/lidar/point_cloud.hpp"
#include "skydome/lidar/ray_scene.hpp"
#include "skydome/simulation/materials.hpp"
#include "skydome/simulation/street_scene.hpp"
#include "skydome/simulation/trajectory.hpp"

namespace skydome {

struct MultiBeamOptions {
  int beams = 16;  ///< evenly spread over [min, max] elevation
  double min_elevation_deg = -15.0;
  double max_elevation_deg = 15.0;
  double rotation_hz = 10.0;
  double azimuth_step_deg = 0.2;                      ///< between firings
  Eigen::Vector3d position_vehicle_m{0.4, 0.0, 2.3};  ///< level, on the roof
};

struct ProfilerOptions {
  double line_rate_hz = 100.0;  ///< full circles per second, in the plane across the vehicle
  double angle_step_deg = 0.25;
  Eigen::Vector3d position_vehicle_m{-1.2, 0.0, 2.6};
};

struct LidarOptions {
  bool use_multi_beam = true;
  MultiBeamOptions multi_beam;
  bool use_profiler = true;
  ProfilerOptions profiler;
  double max_range_m = 120.0;
  double min_range_m = 1.0;     ///< returns closer than this (the van itself) are not kept
  double range_noise_m = 0.01;  ///< standard deviation along the beam
  double leaf_return_probability = 0.5;
  int max_pass_through = 6;                               ///< leaves a pulse may pass before it is lost
  Eigen::Vector3d misregistration_m{0.03, -0.02, 0.015};  ///< added to every point
  double misregistration_yaw_deg = 0.02;                  ///< about the trajectory's start
  double start_time_s = 0.0;
  double end_time_s = -1.0;            ///< < 0: the end of the trajectory
  bool keep_sensor_positions = false;  ///< fill LidarScan::sensor_enu (memory)
  int threads = 0;                     ///< ray-casting threads, 0 = all; the result never depends on it
  std::uint64_t seed = 13;
  /// Throws InputError naming the field.
  void Check() const;
  /// Fewer pulses, for the `small` size: 1 deg multi-beam steps, a 50 Hz profiler at 0.5 deg.
  static LidarOptions Light();
};

enum class LidarSource : std::uint8_t { kMultiBeam = 0, kProfiler = 1 };

struct LidarScan {
  /// ENU metres, misregistered; las_class (2, 5, 6, 1), intensity, gps_time_s (trajectory time),
  /// scan_angle_deg (multi-beam: elevation; profiler: angle in its plane from vehicle left, + up),
  /// return 1 of 1.
  PointCloud cloud;
  std::vector<LidarSource> source;
  std::vector<MaterialKind> material;       ///< what each return came from (truth)
  std::vector<Eigen::Vector3d> sensor_enu;  ///< true sensor centre per point (keep_sensor_positions)
  std::size_t pulses = 0;
  std::size_t lost = 0;         ///< no return: sky, beyond range, glass, or through the leaves
  std::size_t glass = 0;        ///< of those, lost on glass
  std::size_t leaf_passes = 0;  ///< times a pulse went on through a leaf
};

/// Scans `world` (MakeRayScene(scene)) along the trajectory. Deterministic whatever the thread
/// count: pulses in a fixed order, random numbers drawn per pulse from (seed, pulse index).
LidarScan ScanStreet(const StreetScene& scene, const RayScene& world, const Trajectory& trajectory,
                     const LidarOptions& options = {});

}  // namespace skydome
