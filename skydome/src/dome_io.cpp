// Dome EXR reading and writing on top of core's image I/O, and model skies rendered to the grid.
#include "skydome/sky/dome_io.hpp"

#include <cstdio>
#include <numbers>

#include <tbb/parallel_for.h>

#include <cmath>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/linear_image.hpp"

namespace skydome {
namespace {

bool IsBelowHorizon(const DomeGrid& g, int y) { return g.UpperHemisphereShare(y) == 0; }

void CheckRgbSize(const Dome& dome, const std::string& where) {
  if (dome.rgb.size() != std::size_t(3) * dome.grid.PixelCount()) {
    throw InputError(where + ": the dome holds " + std::to_string(dome.rgb.size()) +
                     " values, its grid " + std::to_string(dome.grid.width_px) + " x " +
                     std::to_string(dome.grid.height_px) + " needs " +
                     std::to_string(3 * dome.grid.PixelCount()));
  }
}

}  // namespace

void WriteDomeExr(const std::filesystem::path& path, const Dome& dome,
                  const DomeAttributes& attributes, ExrCompression compression) {
  const std::string where = "dome " + path.string();
  dome.grid.Validate();
  CheckRgbSize(dome, where);
  const DomeGrid& g = dome.grid;
  LinearImage image(g.width_px, g.height_px);
  for (int y = 0; y < g.height_px; ++y) {
    if (IsBelowHorizon(g, y)) break;
    for (int x = 0; x < g.width_px; ++x) {
      const Eigen::Vector3f v = dome.At(x, y);
      if (!v.allFinite()) {
        throw InputError(where + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                         ") is not finite");
      }
      for (int c = 0; c < 3; ++c) image.At(x, y, c) = v[c];
    }
  }
  ExrAttributes header;
  for (const auto& [name, value] : attributes) {
    if (name == "envmap") throw InputError(where + ": the envmap attribute is set by the writer");
    std::visit([&header, &name](const auto& v) { header[name] = v; }, value);
  }
  header["envmap"] = ExrEnvmap::kLatLong;
  WriteExr(path, image, header, compression);
}

Dome ReadDomeExr(const std::filesystem::path& path) {
  const std::string where = "dome " + path.string();
  const ImageInfo info = ReadImageInfo(path);
  if (info.height_px < 2 || info.width_px != 2 * info.height_px) {
    throw InputError(where + " is " + std::to_string(info.width_px) + " x " +
                     std::to_string(info.height_px) +
                     ": a dome must be a lat-long image with width = 2 x height >= 4 x 2");
  }
  const ExrAttributes header = ReadExrAttributes(path);
  if (const auto it = header.find("envmap"); it != header.end()) {
    const auto* envmap = std::get_if<ExrEnvmap>(&it->second);
    if (envmap == nullptr || *envmap != ExrEnvmap::kLatLong) {
      throw InputError(where + ": its envmap attribute is not latlong");
    }
  }
  const RawImage raw = ReadImage(path);
  Dome dome(DomeGrid::FromHeight(info.height_px));
  dome.rgb = raw.stored.rgb;
  for (int y = 0; y < dome.grid.height_px; ++y) {
    if (!IsBelowHorizon(dome.grid, y)) continue;
    for (int x = 0; x < dome.grid.width_px; ++x) {
      if (dome.At(x, y) != Eigen::Vector3f::Zero()) {
        throw InputError(where + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                         ") below the horizon is not zero");
      }
    }
  }
  return dome;
}

namespace {

// An unphysical user sky (b > 0 overflowing exp(b / cos theta), a < -1 or a negative indicatrix)
// must be refused, not written as inf or clamped: the first bad pixel in row-major order is named.
void CheckRenderedSky(const Dome& dome, const SkyModel& model) {
  const DomeGrid& g = dome.grid;
  for (int y = 0; y < g.height_px; ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      const Eigen::Vector3f v = dome.At(x, y);
      if (v.allFinite() && v.minCoeff() >= 0) continue;
      const ZenithAzimuth za = ZenithAzimuthFromEnu(g.DirectionEnu(x, y));
      char where[160];
      std::snprintf(where, sizeof where, "at zenith %.3f deg, azimuth %.3f deg (pixel %d, %d)",
                    za.zenith_rad * 180 / std::numbers::pi, za.azimuth_rad * 180 / std::numbers::pi, x, y);
      throw InputError("sky model " + model.Name() + " is " + (v.allFinite() ? "negative " : "not finite ") + where +
                       ": its coefficients are outside the physical domain (b < 0, d < 0, a >= -1, "
                       "indicatrix > 0)");
    }
  }
}

}  // namespace

Dome RenderModelDome(const SkyModel& model, const Eigen::Vector3d& sun_dir_enu, int height_px) {
  if (height_px < 2 || height_px > 16384) {
    throw InputError("dome height " + std::to_string(height_px) + " px is outside 2..16384");
  }
  if (!sun_dir_enu.allFinite() || sun_dir_enu.squaredNorm() == 0) {
    throw InputError("RenderModelDome: the sun direction must be finite and non-zero");
  }
  model.Validate();
  Dome dome(DomeGrid::FromHeight(height_px));
  const DomeGrid& g = dome.grid;
  // Evaluate one pixel first so that a model that cannot be normalised fails here, outside TBB.
  (void)model.RadianceRgb(Eigen::Vector3d::UnitZ(), sun_dir_enu);
  tbb::parallel_for(0, g.height_px, [&](int y) {
    if (IsBelowHorizon(g, y)) return;
    for (int x = 0; x < g.width_px; ++x) {
      Eigen::Vector3d d = g.DirectionEnu(x, y);
      if (d.z() < 0) d.z() = 0;  // the horizon row of an odd H: rounding must not zero it
      dome.Set(x, y, model.RadianceRgb(d, sun_dir_enu).cast<float>());
    }
  });
  CheckRenderedSky(dome, model);
  return dome;
}

}  // namespace skydome
