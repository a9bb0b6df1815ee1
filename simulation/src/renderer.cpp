#include "skydome/simulation/renderer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "render_tracer.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/lidar/ray_scene.hpp"
#include "skydome/simulation/street_scene.hpp"
#include "skydome/simulation/true_sky.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace skydome {
namespace {

void Require(bool ok, const char* field, const std::string& rule) {
  if (!ok) throw InputError(std::string("RenderOptions.") + field + ": " + rule);
}

bool InUnit(double v) { return std::isfinite(v) && v >= 0 && v <= 1; }

render::SurfaceTable CheckedSurfaces(const TriangleMesh& mesh,
                                     std::vector<std::uint16_t> triangle_material,
                                     std::vector<MaterialInfo> materials) {
  if (triangle_material.size() != mesh.triangle_count()) {
    throw InputError("StreetRenderer: " + std::to_string(triangle_material.size()) +
                     " triangle materials for " + std::to_string(mesh.triangle_count()) +
                     " triangles");
  }
  for (std::size_t t = 0; t < triangle_material.size(); ++t) {
    if (triangle_material[t] >= materials.size()) {
      throw InputError("StreetRenderer: triangle " + std::to_string(t) + " has material " +
                       std::to_string(triangle_material[t]) + " of " +
                       std::to_string(materials.size()));
    }
  }
  for (const MaterialInfo& m : materials) {
    for (int c = 0; c < 3; ++c) {
      if (!InUnit(m.albedo_rgb[c])) {
        throw InputError("StreetRenderer: material '" + m.name + "' has an albedo outside [0, 1]");
      }
    }
  }
  return {std::move(triangle_material), std::move(materials)};
}

/// The sky's irradiance on a horizontal surface, midpoint rule over 16 zenith x 64 azimuth cells.
Eigen::Vector3d HorizontalSkyIrradiance(const RenderSky& sky) {
  constexpr int kZenith = 16, kAzimuth = 64;
  const double dz = std::numbers::pi / 2 / kZenith, da = 2 * std::numbers::pi / kAzimuth;
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (int i = 0; i < kZenith; ++i) {
    const double z = (i + 0.5) * dz;
    for (int j = 0; j < kAzimuth; ++j) {
      e += sky.Radiance(EnuFromZenithAzimuth(z, (j + 0.5) * da)) * (std::cos(z) * std::sin(z) * dz * da);
    }
  }
  return e;
}

void RequireFinitePose(const Pose& pose) {
  if (!pose.C_world.allFinite() || !pose.R_world_from_camera.coeffs().allFinite() ||
      std::abs(pose.R_world_from_camera.norm() - 1.0) > kQuaternionNormTolerance) {
    throw InputError("StreetRenderer::Render: the pose must be finite with a unit quaternion");
  }
}

}  // namespace

bool IsSkyInContract(TruthLabel label) {
  return label == TruthLabel::kSky || label == TruthLabel::kCloud || label == TruthLabel::kSun;
}

std::string ToString(TruthLabel label) {
  switch (label) {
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
  return "unknown";
}

TruthLabel LabelOf(MaterialKind kind) {
  if (kind == MaterialKind::kWindow) return TruthLabel::kWindow;
  switch (ClassOf(kind)) {
    case GeometryClass::kBuilding: return TruthLabel::kBuilding;
    case GeometryClass::kVegetation: return TruthLabel::kVegetation;
    case GeometryClass::kGround: return TruthLabel::kGround;
    default: return TruthLabel::kOther;
  }
}

void RenderOptions::Check() const {
  Require(samples_per_pixel >= 1 && samples_per_pixel <= (1 << 20), "samples_per_pixel",
          "must be in [1, 2^20]");
  Require(bounces >= 0 && bounces <= 8, "bounces", "must be in [0, 8]");
  Require(threads >= 0, "threads", "must be >= 0");
  Require(sky_rays >= 1 && sky_rays <= 64, "sky_rays", "must be in [1, 64]");
  Require(std::isfinite(cloud_optical_depth_threshold) && cloud_optical_depth_threshold >= 0,
          "cloud_optical_depth_threshold", "must be finite and >= 0");
  Require(InUnit(window_normal_reflectance), "window_normal_reflectance", "must be in [0, 1]");
  Require(InUnit(far_ground_albedo), "far_ground_albedo", "must be in [0, 1]");
  Require(tile_px >= 1 && tile_px <= 1024, "tile_px", "must be in [1, 1024]");
  Require(indirect_filter_px >= 0 && indirect_filter_px <= 16, "indirect_filter_px",
          "must be in [0, 16]");
}

LinearRadianceImage AsLinearRadiance(const RenderedImage& image) {
  return {image.width_px, image.height_px, image.radiance_rgb};
}

struct StreetRenderer::Impl {
  render::SurfaceTable surfaces;
  std::shared_ptr<const RenderSky> sky;
  RayScene scene;
  RayCaster primary;
  RayCaster secondary;
  Eigen::Vector3d horizontal_sky_irradiance;

  Impl(render::SurfaceTable s, std::shared_ptr<const RenderSky> k, RayScene built)
      : surfaces(std::move(s)),
        sky(std::move(k)),
        scene(std::move(built)),
        primary(scene, RayCasterOptions{RayCastMode::kPacket16, 1024, 0, true}),
        secondary(scene, RayCasterOptions{RayCastMode::kStream, 1024, 0, false}),
        horizontal_sky_irradiance(HorizontalSkyIrradiance(*sky)) {}
};

namespace {

RayScene CommittedScene(const TriangleMesh& mesh) {
  RayScene scene;
  scene.AddMesh(mesh, GeometryClass::kUnknown, "renderer mesh");
  scene.Commit();
  return scene;
}

}  // namespace

StreetRenderer::StreetRenderer(const StreetScene& world, const TrueSky& sky)
    : StreetRenderer(world.mesh, world.triangle_material, world.materials,
                     std::make_shared<TrueSkyLight>(sky)) {}

StreetRenderer::StreetRenderer(const TriangleMesh& mesh, std::vector<std::uint16_t> triangle_material,
                               std::vector<MaterialInfo> materials,
                               std::shared_ptr<const RenderSky> sky) {
  if (!sky) throw InputError("StreetRenderer: no sky");
  render::SurfaceTable surfaces =
      CheckedSurfaces(mesh, std::move(triangle_material), std::move(materials));
  impl_ = std::make_unique<Impl>(std::move(surfaces), std::move(sky), CommittedScene(mesh));
}

StreetRenderer::~StreetRenderer() = default;
StreetRenderer::StreetRenderer(StreetRenderer&&) noexcept = default;
StreetRenderer& StreetRenderer::operator=(StreetRenderer&&) noexcept = default;

const RenderSky& StreetRenderer::sky() const { return *impl_->sky; }

RenderedImage StreetRenderer::Render(const Camera& camera, const Pose& true_pose,
                                     const RenderOptions& options, std::uint64_t image_index) const {
  options.Check();
  RequireFinitePose(true_pose);
  const RenderSky& sky = *impl_->sky;

  render::Frame frame;
  frame.camera = &camera;
  frame.pose = true_pose;
  frame.pose.R_world_from_camera.normalize();
  frame.options = options;
  frame.image_index = image_index;
  frame.sky = &sky;
  frame.surfaces = &impl_->surfaces;
  frame.primary_caster = &impl_->primary;
  frame.secondary_caster = &impl_->secondary;
  frame.sun_irradiance = sky.SunIrradiance();
  frame.sun_direction = sky.SunDirection().normalized();
  frame.sun_radius_rad = sky.SunAngularRadiusRad();
  // The ground beyond the model: unshadowed sun and the whole sky.
  frame.far_ground_radiance =
      options.far_ground_albedo / std::numbers::pi *
      (frame.sun_irradiance * std::max(0.0, frame.sun_direction.z()) + impl_->horizontal_sky_irradiance);

  RenderedImage out;
  out.width_px = camera.width_px();
  out.height_px = camera.height_px();
  const std::size_t n = std::size_t(out.width_px) * out.height_px;
  out.radiance_rgb.assign(3 * n, 0.0f);
  out.label.assign(n, TruthLabel::kNone);
  out.sky_fraction.assign(n, 0.0f);

  const Eigen::Vector3d sun_camera = frame.pose.CameraFromWorldDirection(frame.sun_direction);
  out.sun_angle_to_axis_deg =
      std::atan2(sun_camera.head<2>().norm(), sun_camera.z()) * 180.0 / std::numbers::pi;
  if (const auto px = camera.Project(sun_camera)) {
    out.sun_pixel = *px;
    out.sun_in_view = camera.InImage(*px) && frame.sun_direction.z() >= 0;
  }

  std::optional<render::AuxImage> aux;
  if (options.indirect_filter_px > 0) frame.aux = &aux.emplace(n);

  const int tile = options.tile_px;
  const int tiles_x = (out.width_px + tile - 1) / tile;
  const int tiles_y = (out.height_px + tile - 1) / tile;
  const auto run = [&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, tiles_x * tiles_y, 1),
        [&](const tbb::blocked_range<int>& range) {
          for (int t = range.begin(); t < range.end(); ++t) {
            const int x0 = (t % tiles_x) * tile, y0 = (t / tiles_x) * tile;
            render::TraceTile(frame, x0, y0, std::min(x0 + tile, out.width_px),
                              std::min(y0 + tile, out.height_px), out);
          }
        },
        tbb::simple_partitioner());
  };
  if (options.threads > 0) {
    tbb::task_arena arena(options.threads);
    arena.execute(run);
  } else {
    run();
  }
  if (aux) render::FilterIndirect(*aux, options.indirect_filter_px, options.threads, out);
  return out;
}

}  // namespace skydome
