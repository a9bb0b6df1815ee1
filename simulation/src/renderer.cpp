// TEMPORARY stand-in for the render branch's renderer: sky above the horizon, a grey ground below.
#include "skydome/simulation/renderer.hpp"

#include <cmath>

#include "skydome/core/error.hpp"

namespace skydome {

bool IsSkyInContract(TruthLabel l) {
  return l == TruthLabel::kSky || l == TruthLabel::kCloud || l == TruthLabel::kSun;
}

std::string ToString(TruthLabel l) {
  switch (l) {
    case TruthLabel::kNone: return "none";
    case TruthLabel::kSky: return "sky";
    case TruthLabel::kCloud: return "cloud";
    case TruthLabel::kSun: return "sun";
    case TruthLabel::kBuilding: return "building";
    case TruthLabel::kWindow: return "window";
    case TruthLabel::kVegetation: return "vegetation";
    case TruthLabel::kGround: return "ground";
    case TruthLabel::kOther: return "other";
  }
  return "?";
}

void RenderOptions::Check() const {
  if (samples_per_pixel < 1) throw InputError("RenderOptions.samples_per_pixel must be >= 1");
}

StreetRenderer::StreetRenderer(const StreetScene& world, const TrueSky& sky) : world_(world), sky_(sky) {}

RenderedImage StreetRenderer::Render(const Camera& camera, const Pose& pose, const RenderOptions& options,
                                     std::uint64_t) const {
  options.Check();
  RenderedImage out;
  out.width_px = camera.width_px();
  out.height_px = camera.height_px();
  const std::size_t n = static_cast<std::size_t>(out.width_px) * out.height_px;
  out.radiance_rgb.assign(3 * n, 0.0f);
  out.label.assign(n, TruthLabel::kNone);
  out.sky_fraction.assign(n, 0.0f);
  std::vector<Eigen::Vector3d> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  const Eigen::Vector3d sun = sky_.sun_direction_enu().normalized();
  const Eigen::Vector3d ground = 0.05 * sky_.DirectIrradianceRgb() * std::max(0.0, sun.z());
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid[i]) continue;
    const Eigen::Vector3d d = pose.WorldFromCameraDirection(rays[i]);
    Eigen::Vector3d rgb = ground;
    if (d.z() > 0) {
      rgb = sky_.RadianceRgb(d);
      out.label[i] = TruthLabel::kSky;
      out.sky_fraction[i] = 1.0f;
    } else {
      out.label[i] = TruthLabel::kGround;
    }
    for (int c = 0; c < 3; ++c) out.radiance_rgb[3 * i + c] = static_cast<float>(rgb[c]);
  }
  const Eigen::Vector3d sun_camera = pose.CameraFromWorldDirection(sun);
  out.sun_angle_to_axis_deg = std::acos(std::clamp(sun_camera.z(), -1.0, 1.0)) * 180.0 / M_PI;
  if (const auto px = camera.Project(sun_camera); px && camera.InImage(*px)) {
    out.sun_in_view = true;
    out.sun_pixel = *px;
  }
  (void)world_;
  return out;
}

}  // namespace skydome
