#pragma once
// The sun's disk: 0.53 deg across, limb-darkened by the linear law I(mu) = I(1) (1 - u (1 - mu)),
// mu the cosine on the solar surface (sqrt(1 - (r/R)^2) at the fraction r/R of the radius). Its
// radiance integrates over the disk to the direct irradiance it is given.
#include <Eigen/Core>

namespace skydome {

struct SunDisk {
  double angular_diameter_deg = 0.53;
  /// Linear limb-darkening coefficient u (0.6 is the visible's textbook value).
  double limb_darkening_u = 0.6;

  /// Throws InputError on a diameter outside (0, 10] deg or u outside [0, 1].
  void Validate() const;
  double AngularRadiusRad() const;
  /// The disk's solid angle 2 pi (1 - cos(radius)), sr.
  double SolidAngleSr() const;
  /// I / I(centre) at an angle from the disk's centre (0 outside the disk); r/R is taken as
  /// sin(angle) / sin(radius).
  double LimbDarkening(double angle_from_centre_rad) const;
  /// The radiance at an angle from the centre for a direct normal irradiance E (any unit per
  /// m^2; the radiance comes per sr): E LimbDarkening / (Omega (1 - u/3)), which integrates over
  /// the disk to E (exactly so for a small disk; to ~1e-5 at 0.53 deg).
  double Radiance(double angle_from_centre_rad, double irradiance) const;
  /// Same, for a direction (any length) and the sun's direction.
  double Radiance(const Eigen::Vector3d& dir, const Eigen::Vector3d& sun_dir,
                  double irradiance) const;
};

}  // namespace skydome
