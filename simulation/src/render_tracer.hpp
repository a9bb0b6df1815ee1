#pragma once
// The street renderer's path tracer over one tile of pixels (internal): every camera sample of the
// tile is traced together, one RayCaster batch per path depth, shadow and terminal sky rays in one
// occlusion batch per depth. Each result is accumulated in the order the rays were generated, so
// a tile's pixels depend on nothing outside the tile.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/pose.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/simulation/materials.hpp"
#include "skydome/simulation/render_sky.hpp"
#include "skydome/simulation/renderer.hpp"

namespace skydome::render {

struct SurfaceTable {
  std::vector<std::uint16_t> triangle_material;  ///< per triangle of geometry 0
  std::vector<MaterialInfo> materials;
};

/// Per pixel, what the filter of the indirect light needs (filled by the tiles).
struct AuxImage {
  std::vector<float> indirect_rgb;      ///< the part of radiance_rgb that came through sky rays
  std::vector<int> material;            ///< the centre's material where every sample met it, else -1
  std::vector<Eigen::Vector3f> normal;  ///< the centre hit's geometric normal
  std::vector<float> depth_m;           ///< the centre hit's distance
  explicit AuxImage(std::size_t n) : indirect_rgb(3 * n, 0.0f), material(n, -1), normal(n), depth_m(n, 0.0f) {}
};

/// Replaces each filterable pixel's indirect light by its mean over the pixels within `radius_px`
/// that share its material and plane (normals within ~18 deg, distances within 5 % + 0.1 m).
void FilterIndirect(const AuxImage& aux, int radius_px, int threads, RenderedImage& image);

/// What every tile of one image shares.
struct Frame {
  const Camera* camera = nullptr;
  Pose pose;
  RenderOptions options;
  std::uint64_t image_index = 0;
  const RenderSky* sky = nullptr;
  const SurfaceTable* surfaces = nullptr;
  const RayCaster* primary_caster = nullptr;    ///< coherent camera rays
  const RayCaster* secondary_caster = nullptr;  ///< incoherent shadow, sky and bounce rays
  Eigen::Vector3d sun_irradiance = Eigen::Vector3d::Zero();
  Eigen::Vector3d sun_direction = Eigen::Vector3d::UnitZ();
  double sun_radius_rad = 0;
  Eigen::Vector3d far_ground_radiance = Eigen::Vector3d::Zero();
  AuxImage* aux = nullptr;  ///< null: no filter
};

/// The label of an escaping direction: kGround below the horizon, kSun inside the disk, kCloud
/// above the optical-depth threshold, else kSky.
TruthLabel EscapeLabel(const Frame& frame, const Eigen::Vector3d& dir_enu);

/// Renders pixels [x0, x1) x [y0, y1) into `out` (already sized).
void TraceTile(const Frame& frame, int x0, int y0, int x1, int y1, RenderedImage& out);

}  // namespace skydome::render
