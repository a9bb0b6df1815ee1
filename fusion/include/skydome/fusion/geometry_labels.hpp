#pragma once
// What the geometry says each pixel of one image sees: rays through the calibrated camera at its
// given pose, cast into the segment's scene (docs/geometry_masks.md has the rules and reasons).
// Only pixels that can see sky are cast: inside the lens's domain and above the horizon.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/pose.hpp"
#include "skydome/fusion/geometry_scene.hpp"

namespace skydome {

/// The geometry's word on one pixel.
enum class GeometryLabel : std::uint8_t {
  kNotCast = 0,     ///< no ray (outside the lens's domain) or below the horizon: not looked at
  kOpenSky = 1,     ///< every sub-ray escapes and the data can vouch for it (trust rules)
  kUnknown = 2,     ///< every sub-ray escapes but the data cannot tell (outside its reach)
  kBuilding = 3,    ///< a solid hit (or a hole in a scanned facade: a window the lidar sees through)
  kVegetation = 4,  ///< foliage too dense to see sky through (sky share below the threshold)
  kGround = 5,
  kOther = 6,       ///< cars, posts, cables, unclassified solids
  kFoliage = 7,     ///< foliage with sky through it: a partial occluder, the colour decides
  kMargin = 8,      ///< within the safety margin of a solid edge
};
inline constexpr int kGeometryLabelCount = 9;

/// "not_cast", "open_sky", "unknown", "building", "vegetation", "ground", "other", "foliage",
/// "margin".
std::string ToString(GeometryLabel label);

/// Labels that make a pixel not sky whatever its colour.
inline constexpr bool IsSolid(GeometryLabel l) {
  return l == GeometryLabel::kBuilding || l == GeometryLabel::kVegetation || l == GeometryLabel::kGround ||
         l == GeometryLabel::kOther || l == GeometryLabel::kMargin;
}

/// What to do with a city-model miss when no lidar is in the scene: LoD2 models hold no trees,
/// posts or cables, so a miss may still be blocked by something the model does not know.
enum class CityOnlyMiss : std::uint8_t {
  kOpenSky,  ///< trust the model (where it is trusted at all) and claim open sky
  kUnknown,  ///< let the colour decide
};

struct GeometryLabelOptions {
  /// Sub-pixel rays per pixel: 1 (the centre), 4 (a rotated grid, offsets +-1/8 and +-3/8) or
  /// 9 (a 3x3 grid at +-1/3). Deterministic. The share that escapes is the pixel's sky coverage.
  /// Default 4.
  int rays_per_pixel = 4;
  /// Elevation below which pixels are not cast (the colour mask's horizon). Default 0.
  double horizon_deg = 0.0;

  /// Safety margin around solid edges, degrees: pose attitude and calibration uncertainty.
  /// Default 0.2: 3 sigma of the synthetic INS attitude error (0.05 deg per axis) plus 0.05
  /// for the calibration.
  double margin_deg = 0.2;
  /// A distance part of the margin, metres at the hit: atan(m / distance) is added (linearly:
  /// bounds summed, docs/geometry_masks.md says why not in quadrature). Lidar:
  /// 3 sigma of the position error (3 cm per axis) and the misregistration (~4 cm); city model:
  /// the same plus LoD2 height errors (+-0.5 m). Defaults 0.12 and 0.6.
  double lidar_margin_m = 0.12;
  double city_margin_m = 0.6;

  /// Foliage with a sky coverage below this is solid vegetation, at or above it colour
  /// decides (sky through leaves is sky). Default 0.5.
  double foliage_min_sky = 0.5;

  /// Lidar trust: within this horizontal range of the camera the scan is taken as complete at
  /// all heights (a mobile mapper's tilted heads and profilers); beyond it a scanner reaches
  /// only its top beam. A lidar miss is open sky only if the ray is above the highest solid
  /// lidar point near the camera (within lidar_max_range_m, plus lidar_top_allowance_m) by the
  /// time it leaves this range (with a city model; lidar alone, lidar_alone_trust_reach_m).
  /// Defaults 30 m, 120 m, 2 m.
  double lidar_full_reach_m = 30.0;
  double lidar_max_range_m = 120.0;
  double lidar_top_allowance_m = 2.0;
  /// Lidar alone (no city model): the reach rule's distance instead of lidar_full_reach_m. What
  /// the scan missed within the scanner's range, the volume, unscanned-top and unobserved rules
  /// say per ray; the reach rule only has to guard against what lies beyond that range (a
  /// building there no taller than the highest point the scanner saw, plus the allowance).
  /// Default 120 m, the scanner's range (docs/geometry_masks.md, "Lidar alone").
  double lidar_alone_trust_reach_m = 120.0;

  /// Holes in scanned facades (glass returns nothing): a lidar miss whose vertical neighbours,
  /// probed up and down by up to hole_max_angle_deg, both hit solid lidar geometry at
  /// horizontal distances within hole_depth_tolerance (relative) + 0.5 m of each other is a
  /// building. Default off: the volume rule below closes the same holes (same false and missed
  /// sky within 0.002 points on the tuning seed) at a third of the casting time. 8 deg, 0.15.
  bool close_lidar_holes = false;
  double hole_max_angle_deg = 8.0;
  double hole_depth_tolerance = 0.15;

  /// The lidar's volume rule: the scanned walls (building and unclassified points) as a height
  /// field of 1 m cells; a miss that passes a wall cell below its top is inside the wall (glass,
  /// gaps between scan lines): building. Default on.
  bool lidar_volume = true;
  /// The volume rule on the walls' hulls (session 15, docs/geometry_masks.md, "A sky slit between
  /// two facades"): a miss is inside a wall only where, below the cell's top, it comes within
  /// lidar_volume_hull_tolerance_m of the horizontal hull of the cell's building points
  /// (SegmentGeometry::building_hulls), every cell its path crosses looked at, not every half
  /// metre. Off: anywhere in a 1 m cell that holds a point, which closes a sky slit seen along
  /// its length beside a facade. Default off. 0.1 m (0..1).
  bool lidar_volume_hulls = false;
  double lidar_volume_hull_tolerance_m = 0.1;
  /// Lidar alone: in the volume rule, wall cells beyond lidar_full_reach_m count as tall as the
  /// tallest wall near the camera (their tops may lie above the scanner's top beam). Default off:
  /// it blocked real sky over every far wall whose top the scanner did see, and the
  /// unscanned-top rule already leaves unknown the columns whose top it did not.
  bool lidar_alone_extrude_far_walls = false;

  /// The lidar's unscanned-top rule: a rotating head's beams stop at its top beam, so a facade
  /// column (a 1 m cell of the wall height field) whose highest point lies where that beam,
  /// fired from the camera's position, meets it (z_top >= z_cam + d tan(lidar_beam_top_deg) -
  /// lidar_beam_tolerance_m, d its horizontal distance) is not known to end there: the wall may
  /// go on above. A miss that passes over such a column, within lidar_unscanned_extra_m above its
  /// scanned top, is unknown (the colour decides), not open sky. A column whose top the camera
  /// sees more than lidar_profiled_above_deg above the top beam was swept by something steeper
  /// (a profiler): its top is its top. A column inside a city-model building (within 1.5 m of the
  /// model's footprint, the model at least as tall less 1 m) is known to the model. Defaults on,
  /// 15 deg (a 16-beam head's +-15 deg), 1 m, 10 deg, 30 m.
  bool lidar_unscanned_tops = true;
  double lidar_beam_top_deg = 15.0;
  double lidar_beam_tolerance_m = 1.0;
  double lidar_profiled_above_deg = 10.0;
  double lidar_unscanned_extra_m = 30.0;
  /// With a city model, the envelope over an unscanned top (session 12, docs/geometry_masks.md,
  /// "Both sources: the model's envelope over an unscanned top"): a column the model explains
  /// (above) but that the scan puts outside the model's footprint (its 1 m cell holds no model
  /// triangle at least as tall, less 1 m) is something standing out of the LoD2 envelope, a
  /// balcony or an oriel, whose upper part neither source saw. A miss that passes over it lower
  /// than the model's height there (the highest within 1.5 m) plus lidar_unscanned_city_band_m is
  /// unknown, as lidar alone leaves it: it grazes the facade where the model says nothing of
  /// what stands out. Off, the model's height vouched for every miss beside its walls (the rule
  /// before: canyon 26's balconies, 0.54 % false sky in one image). Default on, 1 m (the model's
  /// +-0.5 m height error and a railing; development seeds, 0/1/2 m).
  bool lidar_unscanned_city_band = true;
  double lidar_unscanned_city_band_m = 1.0;
  /// Lidar alone (no city model): a miss that passes, beyond lidar_full_reach_m and within
  /// lidar_unscanned_extra_m above the tallest scanned wall, over a 5 m cell holding no lidar
  /// point at all (ground or wall: the scanner never saw there; a building hidden from the
  /// street) is unknown, in the scanner's shadow (lidar_alone_unobserved_shadow_only). Default on.
  bool lidar_unobserved_unknown = true;
  /// Lidar alone, the unobserved rule counts only cells in the scanner's shadow, as it does with
  /// a city model: once the ray has passed over a scanned wall column taller than the camera. In
  /// the scanner's line of sight an empty cell is empty: a building there would have returned
  /// pulses from its street face (a rotating head's beams near the horizontal reach 120 m).
  /// Default on; off counts every empty cell beyond the full reach (the rule before).
  bool lidar_alone_unobserved_shadow_only = true;
  /// The same with a city model (docs/geometry_masks.md, "ground neither source saw"): the rule
  /// looks only at cells behind a scanned wall taller than the camera along the ray (in the
  /// scanner's shadow; in its line of sight a building would have returned pulses), a cell
  /// counts as observed also where the model stands a building taller than the camera (its 1 m
  /// footprint), and only up to the tallest wall or model building within lidar_max_range_m plus
  /// lidar_unobserved_city_allowance_m (a dropped building is one of the city's). The model's
  /// empty ground is not an observation: models drop buildings. Default on since session 10
  /// (off before): with the sky grown into the unknown (FusionOptions::unknown_growth) winning
  /// back what it leaves to the colour, it took the development seeds' domes with both sources
  /// from worse than lidar alone on 8 segments (clear 103 6.28 % against 1.21 %) to 3
  /// (docs/geometry_masks.md, "Both sources against lidar alone"). Its cost is missed sky: on the
  /// held-out seeds, measured once, over 3 % on 3 of 12 (clear 22 2.74 -> 4.22 %), while the
  /// domes of cloudy, canyon and glass-facades 21 came back to lidar alone's.
  bool lidar_unobserved_with_city = true;
  /// The unobserved rule's bound with a city model, metres above the tallest scanned wall or model
  /// building within lidar_max_range_m (never above the lidar-alone band, lidar_unscanned_extra_m
  /// above the tallest wall). Default 20 (2 until session 10: the reach rule's allowance, which let
  /// dropped buildings taller than their neighbours through; development seeds, 2/5/10/20/30 m).
  double lidar_unobserved_city_allowance_m = 20.0;

  /// City trust: a city-model miss counts only if the ray is above the model's top by the time
  /// it leaves the model's horizontal extent; beyond it the model says nothing.
  CityOnlyMiss city_only_miss = CityOnlyMiss::kOpenSky;

  /// Camera inside a solid: the up ray crosses a city mesh an odd number of times, or more
  /// than this share of the cast rays hits within inside_distance_m. Then the image is given
  /// all-unknown labels (colour only) and a warning. Defaults 0.5 and 0.5 m.
  double inside_hit_share = 0.5;
  double inside_distance_m = 0.5;

  /// Threads for the ray caster; 0 = TBB's default.
  int threads = 0;

  /// Coarse-to-fine casting (docs/performance.md): every coarse_step_px-th pixel first, full
  /// resolution only in the blocks whose corners disagree; the others copy their nearest
  /// corner's hits. 1 (default): every pixel cast. 1..32.
  int coarse_step_px = 1;
  /// With coarse_step_px > 1, the label rules of the pixels whose rays all missed (the lidar
  /// wall march, the trust rules) are decided coarse-to-fine on the same grid: full resolution
  /// only where a block's corners disagree (docs/performance.md). Default false: every such
  /// pixel decided.
  bool coarse_miss_rules = false;
  /// With rays_per_pixel 1: the pixels whose centre ray and a 4-neighbour's differ in solidity
  /// (a solid hit or not) are cast again with the 4 sub-rays of rays_per_pixel 4 and labelled
  /// by those (any solid sub-ray: solid; the share that escapes: the sky coverage), as
  /// rays_per_pixel 4 labels every pixel (docs/performance.md, "Edge rays"). Ignored with 4 or
  /// 9 rays. Default false.
  bool edge_rays = false;

  /// Throws InputError naming the field when a value is out of range.
  void Check() const;
};

struct GeometryLabels {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> labels;  ///< GeometryLabel per pixel, row-major
  /// Share of the pixel's sub-rays that escape everything, 0..1; NaN where not cast.
  std::vector<float> sky_coverage;
  std::array<std::size_t, kGeometryLabelCount> counts{};
  std::size_t rays_cast = 0;   ///< sub-pixel rays
  std::size_t rays_copied = 0;  ///< sub-pixel rays not cast, their hits copied (coarse_step_px > 1)
  /// Of rays_cast, the edge rays' sub-rays (edge_rays): 4 per pixel at a solidity boundary.
  std::size_t rays_edge = 0;
  std::size_t probe_rays = 0;  ///< hole probes
  std::size_t volume_blocked = 0;  ///< misses made building by the lidar's volume rule
  std::size_t unscanned_top = 0;   ///< misses made unknown by the lidar's unscanned-top or unobserved rule
  /// All-miss pixels whose wall march and trust rules ran (the others copied a coarse corner's
  /// verdict: coarse_miss_rules); the holes are not counted.
  std::size_t misses_decided = 0;
  double cast_seconds = 0.0;   ///< wall time of the casting alone
  double margin_px_at_centre = 0.0;  ///< the angular margin in pixels at the image centre
  bool camera_inside = false;  ///< the camera looked inside a solid: all unknown
  /// The open sky was vouched for by a city model with no lidar in the scene: the fusion's
  /// city-only checks apply (FusionOptions::CityOnly).
  bool open_sky_city_only = false;
  /// Both a lidar scan and a city model are in the scene: what is unknown is what neither
  /// vouches for (FusionOptions::unknown_growth_pale).
  bool lidar_and_city = false;
  std::vector<std::string> warnings;

  GeometryLabel At(int x, int y) const {
    return static_cast<GeometryLabel>(labels[static_cast<std::size_t>(y) * width_px + x]);
  }
};

/// Pixels per radian near the image centre (fx for perspective and fisheye models, (W-1)/2pi for
/// equirectangular), used to turn the angular margin into pixels.
double PixelsPerRadianAtCentre(const Camera& camera);

/// The up ray from `c_world` crosses the city meshes of `geometry` an odd number of times: the
/// point is inside a solid (the test ComputeGeometryLabels makes for the camera).
bool CameraInsideCityMesh(const SegmentGeometry& geometry, const Eigen::Vector3d& c_world);

/// The labels of one image of `camera` at `pose` (its given pose) in `geometry`. `where` names
/// the image in warnings. Throws InputError on bad options.
GeometryLabels ComputeGeometryLabels(const SegmentGeometry& geometry, const Camera& camera, const Pose& pose,
                                     const GeometryLabelOptions& options = {}, const std::string& where = "image");

/// A camera's pixel-centre rays in its own frame exactly as Camera::UnprojectImage gives them
/// (double), and their flags: the same for every image of the camera, so a run makes them once.
struct CameraCentreRays {
  std::span<const Eigen::Vector3d> rays_camera;  ///< empty: ComputeGeometryLabels makes them
  std::span<const std::uint8_t> valid;
};

/// As above, with the camera's centre rays made beforehand (the same labels); InputError when
/// given ones do not have one per pixel.
GeometryLabels ComputeGeometryLabels(const SegmentGeometry& geometry, const Camera& camera,
                                     const CameraCentreRays& centre_rays, const Pose& pose,
                                     const GeometryLabelOptions& options = {}, const std::string& where = "image");

}  // namespace skydome
