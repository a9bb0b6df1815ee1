#pragma once
// Sky irradiance on a plane: E = integral over the upper hemisphere of L(w) max(0, n . w) dw,
// from a dome (the grid's exact solid angles) or from a sky model (Gauss-Legendre quadrature).
// The ground is not included: this is the irradiance from the sky alone. docs/sky_models.md.
#include <Eigen/Core>

#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/sky_model.hpp"

namespace skydome {

/// Irradiance on a horizontal plane (facing up) and on vertical facades facing the four points
/// of the compass, per channel, in the dome's radiance units times sr.
struct FacadeIrradiance {
  Eigen::Vector3d horizontal = Eigen::Vector3d::Zero();
  Eigen::Vector3d north = Eigen::Vector3d::Zero();
  Eigen::Vector3d east = Eigen::Vector3d::Zero();
  Eigen::Vector3d south = Eigen::Vector3d::Zero();
  Eigen::Vector3d west = Eigen::Vector3d::Zero();
};

/// Sum over the pixels of the upper hemisphere (rows of latitude > 0, half the horizon row when H
/// is odd) of L max(0, n . w) PixelSolidAngleSr. Throws InputError on a zero or non-finite normal
/// or a dome whose rgb does not match its grid.
Eigen::Vector3d IrradianceOnPlane(const Dome& dome, const Eigen::Vector3d& normal_enu);
FacadeIrradiance ComputeFacadeIrradiance(const Dome& dome);

/// Quadrature of a model sky: Gauss-Legendre in the zenith angle over [0, pi/2] and, at each
/// zenith angle, Gauss-Legendre in azimuth over the arc where the plane sees the sky (n . w > 0),
/// so that the kink of max(0, n . w) never lies inside an interval.
struct ModelQuadratureOptions {
  int zenith_nodes = 128;   ///< >= 2
  int azimuth_nodes = 256;  ///< >= 2
};
/// Throws InputError on a bad normal, sun direction or options.
Eigen::Vector3d IrradianceOnPlane(const SkyModel& model, const Eigen::Vector3d& sun_dir_enu,
                                  const Eigen::Vector3d& normal_enu,
                                  const ModelQuadratureOptions& options = {});
FacadeIrradiance ComputeFacadeIrradiance(const SkyModel& model,
                                         const Eigen::Vector3d& sun_dir_enu,
                                         const ModelQuadratureOptions& options = {});

}  // namespace skydome
