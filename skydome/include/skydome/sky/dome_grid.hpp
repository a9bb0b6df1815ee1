#pragma once
// The dome grid of CONTRACT.md: exactly OpenEXR's Imf::LatLongMap, with ENU directions entering it
// as EXR (x, y, z) = (-east, up, north). For a W x H image (W = 2H) pixel (x, y) has latitude
// pi/2 - pi y/(H-1) and longitude pi - 2 pi x/(W-1). Row 0 is the zenith, row H-1 the nadir, the
// centre column north, east to its right; columns 0 and W-1 are both south. Details and the
// quadrature of the solid-angle weights: docs/dome_grid.md.
#include <Eigen/Core>
#include <vector>

namespace skydome {

/// Zenith angle from up (0 = zenith, pi/2 = horizon) and azimuth from north, clockwise seen from
/// above, in [0, 2 pi) (pi/2 = east), radians.
struct ZenithAzimuth {
  double zenith_rad = 0;
  double azimuth_rad = 0;
};

/// Of any non-zero ENU vector (it need not be unit). Throws InputError on a zero or non-finite one.
/// The azimuth of the zenith and the nadir is 0.
ZenithAzimuth ZenithAzimuthFromEnu(const Eigen::Vector3d& dir_enu);
/// The unit ENU vector of a zenith angle and an azimuth (radians).
Eigen::Vector3d EnuFromZenithAzimuth(double zenith_rad, double azimuth_rad);

/// ENU (east, north, up) to EXR's LatLongMap frame (-east, up, north), and back.
inline Eigen::Vector3d ExrFromEnu(const Eigen::Vector3d& enu) { return {-enu.x(), enu.z(), enu.y()}; }
inline Eigen::Vector3d EnuFromExr(const Eigen::Vector3d& exr) { return {-exr.x(), exr.z(), exr.y()}; }

/// A W x H latitude-longitude grid, W = 2 H.
struct DomeGrid {
  int width_px = 1024;
  int height_px = 512;

  /// The grid of height `height_px` and width 2 * height_px.
  static DomeGrid FromHeight(int height_px) { return {2 * height_px, height_px}; }
  /// Throws InputError unless height_px >= 2 and width_px == 2 * height_px.
  void Validate() const;

  /// pi / (H-1) and 2 pi / (W-1): the spacing of the rows and of the columns, radians.
  double RowStepRad() const;
  double ColumnStepRad() const;
  /// pi/2 - pi y/(H-1) and pi - 2 pi x/(W-1); real-valued pixel coordinates are allowed.
  double LatitudeRad(double y) const;
  double LongitudeRad(double x) const;
  /// The unit ENU direction of a (real-valued) pixel position.
  Eigen::Vector3d DirectionEnu(double x, double y) const;
  /// The pixel position of a non-zero ENU direction, as Imf::LatLongMap::pixelPosition gives it:
  /// x in [0, W-1], y in [0, H-1]. Due south lies on both edge columns: a direction a hair west of
  /// south maps near x = 0, a hair east near x = W-1. Throws InputError on a zero or non-finite
  /// vector.
  Eigen::Vector2d PixelFromDirectionEnu(const Eigen::Vector3d& dir_enu) const;

  /// The contract's solid-angle weight of row y: cos(latitude) (0 on the pole rows).
  double SolidAngleWeight(int y) const;
  /// The solid angle (sr) that pixel (x, y) stands for, so that the sum over the whole grid is 4 pi
  /// to rounding: cos(lat) dlat dlon, times 1/2 on columns 0 and W-1 (they are the same meridian:
  /// the periodic trapezoidal rule in longitude) and times tan(dlat/2) / (dlat/2), which turns the
  /// latitude rule, h cot(h/2) for the integral 2 of cos, into exactly 2 (docs/dome_grid.md).
  /// Summed over the rows whose latitude is > 0, plus half the horizon row when H is odd, it is
  /// exactly 2 pi.
  double PixelSolidAngleSr(int x, int y) const;
  /// The share of pixel (x, y) that lies in the upper hemisphere: 1 above the horizon, 1/2 on a
  /// horizon row (H odd), 0 below.
  double UpperHemisphereShare(int y) const;

  int PixelCount() const { return width_px * height_px; }
};

/// A float RGB image on the dome grid, interleaved, row-major: rgb[3 (y W + x) + c].
struct Dome {
  DomeGrid grid;
  std::vector<float> rgb;

  Dome() = default;
  /// All zero. Throws InputError on a bad grid.
  explicit Dome(const DomeGrid& g);

  Eigen::Vector3f At(int x, int y) const;
  void Set(int x, int y, const Eigen::Vector3f& value);

  /// Bilinear in pixel coordinates at the direction's LatLongMap position. Below the horizon
  /// (up < 0) it is zero, as the contract's lower hemisphere; at or above it the row coordinate is
  /// clamped to the last row whose latitude is >= 0, so the lowest sky row extends to the horizon
  /// instead of being darkened by the zero row under it. Throws InputError on a zero or non-finite
  /// direction, or if rgb does not hold 3 W H values.
  Eigen::Vector3d LookupEnu(const Eigen::Vector3d& dir_enu) const;
};

}  // namespace skydome
