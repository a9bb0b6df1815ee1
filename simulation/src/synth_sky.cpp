// A given lat-long sky for `skydome synth --sky-exr`.
#include "synth_sky.hpp"

#include <cmath>

#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"

namespace skydome::synth {

Dome ReadSkyExr(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError("--sky-exr " + path.string() + ": no such file");
  RawImage raw;
  try {
    raw = ReadImage(path);
  } catch (const InputError& e) {
    throw InputError(std::string("--sky-exr: ") + e.what());
  }
  const LinearImage& im = raw.stored;
  if (im.height_px < 2 || im.width_px != 2 * im.height_px) {
    throw InputError("--sky-exr " + path.string() + ": " + std::to_string(im.width_px) + " x " +
                     std::to_string(im.height_px) + " is not the contract's dome grid (W = 2 H)");
  }
  Dome dome(DomeGrid{im.width_px, im.height_px});
  for (int y = 0; y < im.height_px; ++y) {
    const bool below = dome.grid.LatitudeRad(y) < 0;
    for (int x = 0; x < im.width_px; ++x) {
      Eigen::Vector3f v(im.At(x, y, 0), im.At(x, y, 1), im.At(x, y, 2));
      if (!v.allFinite() || v.minCoeff() < 0) {
        throw InputError("--sky-exr " + path.string() + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                         ") is negative or not finite");
      }
      dome.Set(x, y, below ? Eigen::Vector3f::Zero() : v);
    }
  }
  return dome;
}

Eigen::Vector3d HorizontalIrradiance(const Dome& dome) {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (int y = 0; y < dome.grid.height_px; ++y) {
    const double up = std::sin(dome.grid.LatitudeRad(y));
    if (up <= 0) continue;
    for (int x = 0; x < dome.grid.width_px; ++x) {
      e += dome.At(x, y).cast<double>() * up * dome.grid.PixelSolidAngleSr(x, y) * dome.grid.UpperHemisphereShare(y);
    }
  }
  return e;
}

GivenDomeSky::GivenDomeSky(Dome dome, const Eigen::Vector3d& sun_direction_enu, const Eigen::Vector3d& sun_irradiance,
                           const SunDisk& disk)
    : dome_(std::move(dome)),
      sun_direction_(sun_direction_enu.normalized()),
      sun_irradiance_(sun_irradiance),
      disk_(disk) {
  disk_.Validate();
  if (!sun_irradiance_.allFinite() || sun_irradiance_.minCoeff() < 0) {
    throw InputError("--sky-exr: the sun's irradiance is negative or not finite");
  }
}

Eigen::Vector3d GivenDomeSky::SunDiskRadiance(const Eigen::Vector3d& dir_enu) const {
  if (dir_enu.z() < 0) return Eigen::Vector3d::Zero();
  Eigen::Vector3d out;
  for (int c = 0; c < 3; ++c) out[c] = disk_.Radiance(dir_enu, sun_direction_, sun_irradiance_[c]);
  return out;
}

}  // namespace skydome::synth
