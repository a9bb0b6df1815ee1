#pragma once
// The renderer of the synthetic segments: the true street world seen by a calibrated camera under
// the true sky and sun, with per-pixel truth labels. A Monte Carlo path tracer on Embree (through
// lidar's RayCaster, in batches): jittered samples per pixel; Lambertian surfaces lit by the sun
// (a shadow ray to a point of the disk) and by the sky (cosine-weighted hemisphere rays, with
// `bounces` interreflections); windows as Fresnel mirrors over a dark interior; the sky's radiance
// (with the sun's disk) where a ray escapes. docs/renderer.md gives the estimator and the units.
//
// Deterministic: every random number is a pure function of (seed, image index, pixel, path), so
// an image is bit-identical for a seed whatever the thread count.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/pose.hpp"
#include "skydome/lidar/triangle_mesh.hpp"
#include "skydome/simulation/materials.hpp"
#include "skydome/simulation/render_sky.hpp"
#include "skydome/simulation/sensor_model.hpp"

namespace skydome {

struct StreetScene;
class TrueSky;

/// What a pixel shows. kNone: the pixel has no ray (outside the camera model's domain).
enum class TruthLabel : std::uint8_t {
  kNone = 0,
  kSky = 1,
  kCloud = 2,
  kSun = 3,
  kBuilding = 4,
  kWindow = 5,
  kVegetation = 6,
  kGround = 7,
  kOther = 8,
};

/// The contract's sky / not-sky: kSky, kCloud and kSun are sky (the sun is sky, but its pixels
/// and their halo are overexposed in any real exposure); everything else is not sky (a window
/// mirroring the sky is a building).
bool IsSkyInContract(TruthLabel label);
/// "none", "sky", "cloud", "sun", "building", "window", "vegetation", "ground", "other".
std::string ToString(TruthLabel label);
/// The label of a surface: walls and roofs kBuilding, glass kWindow, trunks and leaves
/// kVegetation, road and sidewalk kGround, cars, poles, cables and the crane kOther.
TruthLabel LabelOf(MaterialKind kind);

struct RenderOptions {
  int samples_per_pixel = 4;  ///< jittered camera rays per pixel, >= 1
  /// Interreflections: a surface seen through `bounces` reflections (diffuse or mirror) still
  /// gets its sun (shadow ray) and its unoccluded sky, but no further reflected light. 0: direct
  /// sun and sky only. In [0, 8].
  int bounces = 1;
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0: TBB's default. The image does not depend on it.
  /// Cosine-weighted sky rays per sample at the first surface a camera ray meets (deeper surfaces
  /// get one), stratified over the pixel's samples. >= 1.
  int sky_rays = 2;
  /// A direction whose slant cloud optical depth exceeds this is labelled kCloud (else kSky).
  double cloud_optical_depth_threshold = 0.1;
  /// Window glass: Schlick's Fresnel reflectance at normal incidence (1 at grazing), in [0, 1];
  /// the rest enters the dark interior, lit as a Lambertian surface of the glass's albedo.
  double window_normal_reflectance = 0.15;
  /// Rays escaping below the horizon (past the end of the modelled ground) see a flat ground of
  /// this albedo, lit by the unshadowed sun and the sky's horizontal irradiance. In [0, 1]; 0
  /// gives the contract's black lower hemisphere.
  double far_ground_albedo = 0.15;
  /// Side of the square tiles of pixels traced together (one batch, one task), >= 1.
  int tile_px = 16;
  /// Radius of the filter of the indirect light (what a surface gets through its sky rays: sky
  /// and bounce light, the noisy, slowly varying part), over the pixels of the same surface
  /// (material, plane, distance); 0 switches it off (the unbiased estimate). The sun's light and
  /// shadows, the sky seen directly and the windows' mirror images are never filtered. In [0, 16].
  int indirect_filter_px = 2;

  /// Throws InputError naming the field.
  void Check() const;
};

struct RenderedImage {
  int width_px = 0, height_px = 0;
  /// Interleaved RGB, row-major, in the sky's units (the true sky's linear camera RGB): the mean
  /// radiance over the pixel's samples (its indirect part averaged over the neighbours of the
  /// same surface, see RenderOptions::indirect_filter_px). 0 for a pixel without a ray.
  std::vector<float> radiance_rgb;
  /// What the pixel centre's primary ray sees (window = the glass itself; a mirrored sky is kWindow).
  std::vector<TruthLabel> label;
  /// Share of the pixel's camera samples that escape to the sky (above the horizon) directly:
  /// partial in tree crowns and at edges, 1 in open sky.
  std::vector<float> sky_fraction;
  bool sun_in_view = false;  ///< the sun's centre projects inside the image and is above the horizon
  /// The sun centre's pixel (OpenCV centres) where it projects at all, else NaN.
  Eigen::Vector2d sun_pixel = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double sun_angle_to_axis_deg = 0;  ///< angle between the sun and the optical axis (veil strength)
};

/// The radiance as the sensor model takes it.
LinearRadianceImage AsLinearRadiance(const RenderedImage& image);

class StreetRenderer {
 public:
  /// Builds its own ray scene of world.mesh. Keeps a reference to `sky`: it must outlive the
  /// renderer. Throws InputError when the materials do not match the mesh.
  StreetRenderer(const StreetScene& world, const TrueSky& sky);
  /// Any mesh with one material index per triangle, under any sky (tests: a UniformSky). Throws
  /// InputError when triangle_material does not have one valid index per triangle, an albedo is
  /// outside [0, 1] or not finite, or sky is null.
  StreetRenderer(const TriangleMesh& mesh, std::vector<std::uint16_t> triangle_material,
                 std::vector<MaterialInfo> materials, std::shared_ptr<const RenderSky> sky);
  ~StreetRenderer();
  StreetRenderer(StreetRenderer&&) noexcept;
  StreetRenderer& operator=(StreetRenderer&&) noexcept;

  /// Renders the camera at the pose. `image_index` selects the image's random streams. Throws
  /// InputError for bad options or a non-finite pose.
  RenderedImage Render(const Camera& camera, const Pose& true_pose, const RenderOptions& options,
                       std::uint64_t image_index) const;

  const RenderSky& sky() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skydome
