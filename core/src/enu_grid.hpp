#pragma once
// Internal to crs.cpp: a projected cloud's conversion to ENU through a grid of exact ones.
// GeographicLib's inverse projection and LocalCartesian cost ~0.44 us a point, a second of CPU
// on a mobile-mapping run of a few million points, while the map they compute is smooth over
// metres: bilinear interpolation between exact conversions 8 m apart is off by about a
// micrometre (the Earth's curvature, d^2/8R in height), four orders below a lidar's noise.
// The height enters exactly: for a fixed (easting, northing) the latitude and longitude do not
// depend on it, ECEF is (N + h) times the normal plus a constant, and ENU is affine in ECEF, so
// ENU(x, y, h) = A(x, y) + h U(x, y) with A and U interpolated. The grid checks its own error
// against exact conversions at every cell centre before it is used (docs/geodesy.md).
#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "skydome/core/geodesy.hpp"

namespace skydome::core_internal {

class EnuGrid {
 public:
  static constexpr double kCellM = 8.0;     ///< the finest cell, metres
  static constexpr double kMaxCellM = 256.0;  ///< the coarsest tried for a sparse cloud
  /// The largest error allowed at a cell centre, metres (the checked bound; the interpolation's
  /// error is largest there for a map whose second derivatives vary slowly over a cell).
  static constexpr double kMaxErrorM = 1e-5;

  /// A grid over `points`' (x, y) extent for a projected crs (utm, lambert93), or nothing where
  /// the exact conversion is to be used: another crs, fewer than `min_points`, a non-finite
  /// coordinate, an extent too sparse for its points (more nodes than points / 8), a node or
  /// cell centre outside the crs's domain, or a checked error above kMaxErrorM. `max_error_m`
  /// receives the largest error found at the cell centres (NaN when none was checked).
  static std::optional<EnuGrid> Build(const EnuFrame& frame, const Crs& crs, std::span<const Eigen::Vector3d> points,
                                      double height_offset_m, std::size_t min_points = 4096,
                                      double* max_error_m = nullptr);

  double cell_m() const { return cell_m_; }
  /// ENU of a point inside the extent the grid was built over.
  Eigen::Vector3d Enu(const Eigen::Vector3d& source) const;

 private:
  struct Node {
    Eigen::Vector3d at_zero;  ///< ENU at height 0 (the height offset included)
    Eigen::Vector3d per_m;    ///< ENU change per metre of height
  };
  const Node& At(long i, long j) const { return nodes_[static_cast<std::size_t>(j * nx_ + i)]; }

  double cell_m_ = kCellM;
  double x0_ = 0, y0_ = 0;
  long nx_ = 0, ny_ = 0;
  std::vector<Node> nodes_;
};

}  // namespace skydome::core_internal
