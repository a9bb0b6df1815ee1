#include "skydome/fusion/geometry_labels.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <span>

#include "geometry_coarse_to_fine.hpp"
#include "geometry_edge_rays.hpp"
#include "geometry_miss_rules.hpp"
#include "height_within_bounds.hpp"
#include "wall_hull_march.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"

namespace skydome {

std::string ToString(GeometryLabel label) {
  switch (label) {
    case GeometryLabel::kNotCast: return "not_cast";
    case GeometryLabel::kOpenSky: return "open_sky";
    case GeometryLabel::kUnknown: return "unknown";
    case GeometryLabel::kBuilding: return "building";
    case GeometryLabel::kVegetation: return "vegetation";
    case GeometryLabel::kGround: return "ground";
    case GeometryLabel::kOther: return "other";
    case GeometryLabel::kFoliage: return "foliage";
    case GeometryLabel::kMargin: return "margin";
  }
  return "unknown";
}

void GeometryLabelOptions::Check() const {
  auto fail = [](const std::string& field, double v) {
    throw InputError("GeometryLabelOptions." + field + " out of range: " + std::to_string(v));
  };
  auto finite_at_least = [&](const std::string& field, double v, double lo) {
    if (!std::isfinite(v) || v < lo) fail(field, v);
  };
  if (rays_per_pixel != 1 && rays_per_pixel != 4 && rays_per_pixel != 9) fail("rays_per_pixel", rays_per_pixel);
  if (!std::isfinite(horizon_deg) || std::abs(horizon_deg) > 90.0) fail("horizon_deg", horizon_deg);
  finite_at_least("margin_deg", margin_deg, 0.0);
  if (margin_deg > 20.0) fail("margin_deg", margin_deg);
  finite_at_least("lidar_margin_m", lidar_margin_m, 0.0);
  finite_at_least("city_margin_m", city_margin_m, 0.0);
  if (!(foliage_min_sky >= 0.0 && foliage_min_sky <= 1.0)) fail("foliage_min_sky", foliage_min_sky);
  if (!std::isfinite(lidar_full_reach_m) || !(lidar_full_reach_m > 0.0)) fail("lidar_full_reach_m", lidar_full_reach_m);
  if (!std::isfinite(lidar_max_range_m) || !(lidar_max_range_m > 0.0)) fail("lidar_max_range_m", lidar_max_range_m);
  if (!std::isfinite(lidar_alone_trust_reach_m) || !(lidar_alone_trust_reach_m > 0.0)) {
    fail("lidar_alone_trust_reach_m", lidar_alone_trust_reach_m);
  }
  finite_at_least("lidar_top_allowance_m", lidar_top_allowance_m, 0.0);
  if (!(hole_max_angle_deg > 0.0 && hole_max_angle_deg <= 45.0)) fail("hole_max_angle_deg", hole_max_angle_deg);
  finite_at_least("hole_depth_tolerance", hole_depth_tolerance, 0.0);
  if (!(inside_hit_share > 0.0 && inside_hit_share <= 1.0)) fail("inside_hit_share", inside_hit_share);
  finite_at_least("inside_distance_m", inside_distance_m, 0.0);
  if (!(lidar_beam_top_deg > -90.0 && lidar_beam_top_deg < 90.0)) fail("lidar_beam_top_deg", lidar_beam_top_deg);
  finite_at_least("lidar_beam_tolerance_m", lidar_beam_tolerance_m, 0.0);
  if (!(lidar_profiled_above_deg >= 0.0 && lidar_profiled_above_deg < 90.0)) {
    fail("lidar_profiled_above_deg", lidar_profiled_above_deg);
  }
  finite_at_least("lidar_unscanned_extra_m", lidar_unscanned_extra_m, 0.0);
  finite_at_least("lidar_unobserved_city_allowance_m", lidar_unobserved_city_allowance_m, 0.0);
  finite_at_least("lidar_unscanned_city_band_m", lidar_unscanned_city_band_m, 0.0);
  if (!(lidar_volume_hull_tolerance_m >= 0.0 && lidar_volume_hull_tolerance_m <= 1.0)) {
    fail("lidar_volume_hull_tolerance_m", lidar_volume_hull_tolerance_m);
  }
  if (threads < 0) fail("threads", threads);
  if (coarse_step_px < 1 || coarse_step_px > 32) fail("coarse_step_px", coarse_step_px);
}

double PixelsPerRadianAtCentre(const Camera& camera) {
  const CameraIntrinsics& k = camera.intrinsics();
  if (camera.model() == CameraModel::kEquirectangular) return (k.width_px - 1) / (2.0 * std::numbers::pi);
  return 0.5 * (k.fx_px + k.fy_px);
}

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

std::vector<Eigen::Vector2d> SubPixelOffsets(int rays_per_pixel) {
  if (rays_per_pixel == 1) return {{0.0, 0.0}};
  if (rays_per_pixel == 4) return {{-0.375, -0.125}, {0.125, -0.375}, {0.375, 0.125}, {-0.125, 0.375}};
  std::vector<Eigen::Vector2d> grid;
  for (int j = -1; j <= 1; ++j) {
    for (int i = -1; i <= 1; ++i) grid.emplace_back(i / 3.0, j / 3.0);
  }
  return grid;
}

/// The sub-rays at `offsets` (px) of cast pixels k (at row-major index cast[k], world centre ray
/// centre_world[k]); a sub-ray the lens cannot unproject takes the centre ray.
fusion_internal::SubRayMaker SubRayMakerFor(const Camera& camera, const Pose& pose, std::span<const std::size_t> cast,
                                            std::span<const Eigen::Vector3d> centre_world,
                                            std::vector<Eigen::Vector2d> offsets) {
  return [&camera, &pose, cast, centre_world, offsets](std::span<const std::size_t> ks, std::span<Ray> rays) {
    const std::size_t s = offsets.size();
    if (s == 1) {  // the centre ray, already known
      for (std::size_t q = 0; q < ks.size(); ++q) {
        rays[q].origin_enu = pose.C_world;
        rays[q].direction = centre_world[ks[q]].cast<float>();
      }
      return;
    }
    const std::size_t w = static_cast<std::size_t>(camera.width_px());
    std::vector<Eigen::Vector2d> sub_px(ks.size() * s);
    for (std::size_t q = 0; q < ks.size(); ++q) {
      const Eigen::Vector2d centre(static_cast<double>(cast[ks[q]] % w), static_cast<double>(cast[ks[q]] / w));
      for (std::size_t j = 0; j < s; ++j) sub_px[q * s + j] = centre + offsets[j];
    }
    std::vector<Eigen::Vector3d> sub_camera(sub_px.size());
    std::vector<std::uint8_t> sub_valid(sub_px.size());
    camera.UnprojectMany(sub_px, sub_camera, sub_valid);
    for (std::size_t r = 0; r < sub_px.size(); ++r) {
      const Eigen::Vector3d d = sub_valid[r] ? pose.WorldFromCameraDirection(sub_camera[r]).normalized()
                                             : centre_world[ks[r / s]];
      rays[r].origin_enu = pose.C_world;
      rays[r].direction = d.cast<float>();
    }
  };
}

/// asin(d.z() / |d|) < horizon_rad, without asin for all but the rays within 1e-9 of the
/// horizon's sine: asin rises at least as fast as its argument and errs by less than an ulp (and
/// the sine's rounding moves the horizon by ~1e-16 / cos of it, against a band of 1e-9 / cos),
/// so farther off than that comparing the sines decides the same as comparing the angles.
class BelowHorizon {
 public:
  explicit BelowHorizon(double horizon_rad) : horizon_rad_(horizon_rad), sine_(std::sin(horizon_rad)) {}
  bool operator()(const Eigen::Vector3d& d) const {
    const double s = std::clamp(d.z() / d.norm(), -1.0, 1.0);
    if (s < sine_ - kBand) return true;
    if (s > sine_ + kBand) return false;
    return std::asin(s) < horizon_rad_;
  }

 private:
  static constexpr double kBand = 1e-9;
  double horizon_rad_, sine_;
};

double HorizontalNorm(const Eigen::Vector3d& d) { return std::hypot(d.x(), d.y()); }

/// Per cast pixel, what its sub-rays met (at most 9 of them: the counts fit a byte).
struct PixelHits {
  float nearest_solid_m = std::numeric_limits<float>::infinity();
  std::uint8_t solid = 0, vegetation = 0, miss = 0;
  bool nearest_is_lidar = false;
  GeometryClass nearest_class = GeometryClass::kUnknown;

  // Pixels cast again by the edge rays hold more sub-rays than the others.
  float SkyCoverage() const {
    const int rays = miss + solid + vegetation;
    return rays > 0 ? static_cast<float>(miss) / static_cast<float>(rays) : 0.0f;  // no ray: no sky seen
  }
};

/// The trust rules for a miss along `d` (unit, world) from `c` (docs/geometry_masks.md).
struct TrustRules {
  bool has_lidar = false, has_city = false;
  double lidar_min_tan = std::numeric_limits<double>::infinity();  // tan(elevation) needed
  Eigen::AlignedBox2d city_box;
  double city_top_z = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  CityOnlyMiss city_only = CityOnlyMiss::kOpenSky;

  bool LidarTrusts(const Eigen::Vector3d& d) const {
    const double h = HorizontalNorm(d);
    if (h < 1e-9) return std::isfinite(lidar_min_tan);
    return d.z() / h >= lidar_min_tan;
  }
  bool CityTrusts(const Eigen::Vector3d& d) const {
    if (city_box.isEmpty()) return false;
    if (c.z() >= city_top_z) return true;
    const Eigen::Vector2d p = c.head<2>();
    if (!city_box.contains(p)) return false;
    const double h = HorizontalNorm(d);
    if (h < 1e-9) return true;
    const Eigen::Vector2d u = d.head<2>() / h;
    double t_exit = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 2; ++a) {
      if (u[a] > 1e-12) t_exit = std::min(t_exit, (city_box.max()[a] - p[a]) / u[a]);
      if (u[a] < -1e-12) t_exit = std::min(t_exit, (city_box.min()[a] - p[a]) / u[a]);
    }
    return c.z() + t_exit * d.z() / h >= city_top_z;
  }
  bool OpenSky(const Eigen::Vector3d& d) const {
    if (has_lidar && has_city) return CityTrusts(d) || LidarTrusts(d);
    if (has_lidar) return LidarTrusts(d);
    return city_only == CityOnlyMiss::kOpenSky && CityTrusts(d);
  }
};

/// What the lidar's wall height field says about a miss: blocked inside a wall (the slant
/// distance to the blocking cell), or passing over a column whose top the scanner did not see.
struct WallVerdict {
  double blocked_m = std::numeric_limits<double>::quiet_NaN();
  bool over_unscanned_top = false;
  bool over_unobserved = false;  ///< beyond the full reach over ground the lidar has no point of
};

/// The unscanned-top test of one wall column at horizontal distance `t` from the camera at
/// height `z_cam` (GeometryLabelOptions::lidar_unscanned_tops), for a miss at height `z` over it.
struct UnscannedTops {
  bool on = false;
  double z_cam = 0, tan_beam = 0, tolerance_m = 0, tan_profiled = 0;
  double extra_m = 0;  // how far above a top nothing explains the wall may go on
  const LidarHeightGrid* city = nullptr;  // nullptr: no city model
  const fusion_internal::HeightWithinBounds* city_bounds = nullptr;  // of city at kFootprintRadiusM
  double city_band_m = -1;  // < 0: a top the model explains is the model's (lidar_unscanned_city_band off)

  static constexpr double kFootprintRadiusM = 1.5;

  /// Whether the miss at `z` may pass through what stands on the column (scanned top `top`).
  bool MissUnseen(double top, double t, const Eigen::Vector2d& xy, double z) const {
    if (!on || t <= 0) return false;
    if (top < z_cam + t * tan_beam - tolerance_m) return false;  // the top beam passed above it
    if (top > z_cam + t * tan_profiled) return false;           // swept by something steeper
    if (city == nullptr) return z < top + extra_m;
    // A column inside a modelled building (the model at least as tall, less 1 m, within 1.5 m of
    // it): the model knows how tall it is.
    const double needed = top - 1.0;
    double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
    const bool bounded = city_bounds != nullptr && city_bounds->At(xy, lower, upper);
    if (bounded && !(upper >= needed)) return z < top + extra_m;
    double model_top = std::numeric_limits<double>::quiet_NaN();
    if (!bounded || !(lower >= needed)) {
      model_top = city->MaxZWithin(xy, kFootprintRadiusM);
      if (!(model_top >= needed)) return z < top + extra_m;
    }
    // The model explains it. Where the scan lies on the model's envelope (a 1 m footprint cell)
    // the two agree; a scan out of it, near it, is something the LoD2 envelope lacks (a
    // balcony, an oriel), whose upper part the scanner did not see either: up to the model's
    // height plus city_band_m, neither source can tell.
    if (city_band_m < 0 || city->MaxZAt(xy) >= needed) return false;
    if (std::isnan(model_top)) {
      if (z >= upper + city_band_m) return false;
      if (z < lower + city_band_m) return true;
      model_top = city->MaxZWithin(xy, kFootprintRadiusM);
    }
    return z < model_top + city_band_m;
  }
};

/// The unobserved rule's ground (GeometryLabelOptions::lidar_unobserved_unknown): a place
/// beyond the full reach is observed where the lidar has a point in its 5 m cell, or, with a
/// city model, where the model stands a building above the camera's eye (its 1 m footprint
/// cell). Only places behind a scanned wall taller than the camera count (the march says
/// which; lidar alone, every place unless `shadow_only` is off): a scanner on the street gets
/// no return from ground in a wall's shadow, so empty ground there says nothing (and the
/// model's is its word alone: models drop buildings), while in the scanner's line of sight a
/// building would have returned pulses.
struct ObservedGround {
  const LidarHeightGrid* lidar = nullptr;  // nullptr: the rule is off
  const LidarHeightGrid* city = nullptr;   // footprints; nullptr: no city model
  double reach_m = 0, z_cam = 0;
  double z_stop = std::numeric_limits<double>::infinity();  // no building rises above this
  bool shadow_only = true;

  bool Seen(const Eigen::Vector2d& xy) const {
    if (std::isfinite(lidar->MaxZAt(xy))) return true;
    return city != nullptr && city->MaxZAt(xy) > z_cam;
  }
};

/// The lidar's volume rule: the scanned walls as a height field (1 m cells). A ray that passes a
/// wall cell below its top is inside the wall (a window, a gap between scan lines): blocked.
/// Cells farther than `full_reach_m` were seen only by the scanner's top beam, so their true top
/// is unknown: they count as tall as the tallest wall near the camera. A ray that passes over a
/// column whose top was not seen (`unseen`), less than `extra_m` above it, may be inside the
/// wall's unscanned upper floors. With `hulls` (GeometryLabelOptions::lidar_volume_hulls) the
/// walls' hulls say both, cell by cell (wall_hull_march.hpp): a ray is inside a wall only where it
/// meets the hull of the cell's points below their top, and over an unscanned top only where it
/// passes over the hull; beside it, it is neither.
WallVerdict LidarWallVerdict(const LidarHeightGrid& walls, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                             double full_reach_m, double max_range_m, double tallest_z, const UnscannedTops& unseen,
                             double extra_m, const ObservedGround& observed,
                             const fusion_internal::HullMarch* hulls = nullptr) {
  WallVerdict verdict;
  const double h = HorizontalNorm(d);
  if (h < 1e-6 || !std::isfinite(tallest_z)) return verdict;
  const double z_stop = tallest_z + (unseen.on || observed.lidar != nullptr ? extra_m : 0.0);
  if (hulls != nullptr) {
    const fusion_internal::HullVerdict walked = fusion_internal::WalkHulls(*hulls, c, d);
    verdict.blocked_m = walked.blocked_m;
    verdict.over_unscanned_top = walked.over_unscanned_top;
    if (!std::isnan(verdict.blocked_m)) return verdict;
  }
  const Eigen::Vector2d u = d.head<2>() / h;
  const double slope = d.z() / h;
  const double step = 0.5 * walls.cell_m;
  // The samples lie at t = k step. With a step of few binary digits (0.5 m on the 1 m walls),
  // k step is exactly the sum the march would accumulate, so a leap over empty cells lands on
  // the very samples it would have reached; otherwise step by step.
  const bool can_leap = step == std::ldexp(std::round(std::ldexp(step, 20)), -20) && max_range_m / step < 1e9;
  // With the hulls, the cell walk has said both; the samples are left to the unobserved pass.
  const double march_end_m = hulls != nullptr ? 0.0 : max_range_m;
  double t = step;
  for (long long k = 1; t <= march_end_m; t = can_leap ? static_cast<double>(++k) * step : t + step) {
    const double z = c.z() + t * slope;
    if (z > z_stop) break;
    const Eigen::Vector2d xy = c.head<2>() + t * u;
    const double top = walls.MaxZAt(xy);
    if (!std::isfinite(top)) {
      // Nothing happens at an empty sample: leap to the last one sure to be empty. z moves one
      // way, so checking its stop where the leap lands is checking it on every sample leapt.
      const double radius = can_leap ? walls.EmptyRadiusAt(xy) : 0.0;
      const auto leap = static_cast<long long>(radius / step);  // >= 0: truncation is floor
      if (leap > 0) {
        k += leap;
        t = static_cast<double>(k) * step;
        if (t > max_range_m || c.z() + t * slope > z_stop) break;
      }
      continue;
    }
    const double top_eff = t > full_reach_m ? std::max(top, tallest_z) : top;
    if (z < top_eff) {
      verdict.blocked_m = t / h;
      return verdict;
    }
    if (!verdict.over_unscanned_top && unseen.MissUnseen(top, t, xy, z)) {
      verdict.over_unscanned_top = true;
    }
  }
  // Not blocked: did the samples the march went through pass, beyond the full reach, over
  // ground that nothing observed? (The same samples and stops as above.)
  if (observed.lidar != nullptr) {
    bool shadowed = !observed.shadow_only;
    for (t = step; t <= max_range_m; t += step) {
      if (c.z() + t * slope > std::min(z_stop, observed.z_stop)) break;
      const Eigen::Vector2d xy = c.head<2>() + t * u;
      if (!shadowed && walls.MaxZAt(xy) > c.z()) shadowed = true;
      if (shadowed && t > observed.reach_m && !observed.Seen(xy)) {
        verdict.over_unobserved = true;
        break;
      }
    }
  }
  return verdict;
}

/// The up ray from the camera crosses the city meshes an odd number of times: inside a solid.
bool InsideCityMesh(const SegmentGeometry& geometry, const RayCaster& caster, const Eigen::Vector3d& c) {
  if (!geometry.has_city) return false;
  int crossings = 0;
  float t_near = 0.0f;
  for (int step = 0; step < 64; ++step) {
    Ray ray;
    ray.origin_enu = c;
    ray.direction = Eigen::Vector3f::UnitZ();
    ray.t_near = t_near;
    Hit hit;
    caster.Intersect(std::span<const Ray>(&ray, 1), std::span<Hit>(&hit, 1));
    if (!hit.hit()) break;
    if (geometry.is_lidar.at(hit.geometry_id) == 0) ++crossings;
    t_near = std::nextafter(hit.distance_m, std::numeric_limits<float>::infinity()) + 1e-4f;
  }
  return crossings % 2 == 1;
}

bool IsSolidClass(GeometryClass c) { return c != GeometryClass::kVegetation; }

GeometryLabel LabelOfClass(GeometryClass c) {
  switch (c) {
    case GeometryClass::kGround: return GeometryLabel::kGround;
    case GeometryClass::kOther: return GeometryLabel::kOther;
    case GeometryClass::kVegetation: return GeometryLabel::kVegetation;
    case GeometryClass::kBuilding: return GeometryLabel::kBuilding;
    case GeometryClass::kUnknown: break;
  }
  return GeometryLabel::kOther;
}

/// Finds, for each candidate direction, the first solid hit when tilting it toward (`sign` +1)
/// or away from (-1) the zenith by the probe angles; returns its horizontal distance or NaN.
std::vector<double> ProbeVertical(const SegmentGeometry& geometry, const RayCaster& caster, const Eigen::Vector3d& c,
                                  std::span<const Eigen::Vector3d> dirs, double sign, double max_angle_deg,
                                  std::size_t& probe_rays) {
  static constexpr double kAngleFractions[] = {0.125, 0.25, 0.4375, 0.6875, 1.0};
  std::vector<double> found(dirs.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<std::size_t> open(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i) open[i] = i;
  std::vector<Ray> rays;
  std::vector<Hit> hits;
  for (double fraction : kAngleFractions) {
    if (open.empty()) break;
    const double a = sign * fraction * max_angle_deg * kDegToRad;
    rays.assign(open.size(), Ray{});
    for (std::size_t j = 0; j < open.size(); ++j) {
      const Eigen::Vector3d& d = dirs[open[j]];
      Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - d.z() * d;
      up.normalize();
      rays[j].origin_enu = c;
      rays[j].direction = (std::cos(a) * d + std::sin(a) * up).cast<float>();
    }
    hits.assign(rays.size(), Hit{});
    caster.Intersect(rays, hits);
    probe_rays += rays.size();
    std::vector<std::size_t> still;
    for (std::size_t j = 0; j < open.size(); ++j) {
      if (hits[j].hit() && IsSolidClass(hits[j].cls)) {
        const Eigen::Vector3d dir = rays[j].direction.cast<double>().normalized();
        found[open[j]] = hits[j].distance_m * HorizontalNorm(dir);
      } else {
        still.push_back(open[j]);
      }
    }
    open.swap(still);
  }
  (void)geometry;
  return found;
}

// `hits[k]` belongs to pixel `cast[k]`; every solid pixel is a cast one.
void PaintMargin(GeometryLabels& out, std::span<const std::size_t> cast, const std::vector<PixelHits>& hits,
                 const GeometryLabelOptions& options, double px_per_rad) {
  const int w = out.width_px, h = out.height_px;
  const std::vector<std::uint8_t> before = out.labels;
  auto soft = [&](std::size_t i) {
    const auto l = static_cast<GeometryLabel>(before[i]);
    return l == GeometryLabel::kOpenSky || l == GeometryLabel::kUnknown || l == GeometryLabel::kFoliage;
  };
  for (std::size_t k = 0; k < cast.size(); ++k) {
    const std::size_t i = cast[k];
    const int x = static_cast<int>(i % static_cast<std::size_t>(w)), y = static_cast<int>(i / static_cast<std::size_t>(w));
    if (!IsSolid(static_cast<GeometryLabel>(before[i]))) continue;
    const bool edge = (x > 0 && soft(i - 1)) || (x + 1 < w && soft(i + 1)) || (y > 0 && soft(i - w)) ||
                      (y + 1 < h && soft(i + w));
    if (!edge) continue;
    const PixelHits& p = hits[k];
    // The two parts add linearly, not in quadrature: the margin's outer ring still holds edges
    // (docs/geometry_masks.md, "The safety margin"), and the dome is better with it.
    double angle = options.margin_deg * kDegToRad;
    const double m = p.nearest_is_lidar ? options.lidar_margin_m : options.city_margin_m;
    if (std::isfinite(p.nearest_solid_m) && p.nearest_solid_m > 0.0f) angle += std::atan(m / p.nearest_solid_m);
    const double r = angle * px_per_rad;
    const int ri = static_cast<int>(std::floor(r));
    for (int dy = -ri; dy <= ri; ++dy) {
      const int yy = y + dy;
      if (yy < 0 || yy >= h) continue;
      for (int dx = -ri; dx <= ri; ++dx) {
        const int xx = x + dx;
        if (xx < 0 || xx >= w || dx * dx + dy * dy > r * r) continue;
        const std::size_t j = static_cast<std::size_t>(yy) * w + xx;
        if (soft(j)) out.labels[j] = static_cast<std::uint8_t>(GeometryLabel::kMargin);
      }
    }
  }
}

// The edge rays (geometry_edge_rays.hpp): the pixels at a solidity boundary of the centre rays'
// hits are cast again with 4 sub-rays (`make_rays4`), which replace their hits.
void CastEdgeRays(std::span<const std::size_t> cast, int w, int h, const RayCaster& caster,
                  const fusion_internal::SubRayMaker& make_rays4, std::vector<PixelHits>& hits,
                  const fusion_internal::SubHitSink& reduce, GeometryLabels& out) {
  std::vector<std::uint8_t> solid(hits.size());
  for (std::size_t k = 0; k < hits.size(); ++k) solid[k] = hits[k].solid > 0;
  const std::vector<std::size_t> edge = fusion_internal::SolidityBoundaryPixels(cast, solid, w, h);
  for (std::size_t k : edge) hits[k] = PixelHits{};
  out.rays_edge = fusion_internal::CastPixels(caster, make_rays4, edge, 4, reduce);
  out.rays_cast += out.rays_edge;
}

}  // namespace

bool CameraInsideCityMesh(const SegmentGeometry& geometry, const Eigen::Vector3d& c_world) {
  return InsideCityMesh(geometry, RayCaster(geometry.scene, {}), c_world);
}

GeometryLabels ComputeGeometryLabels(const SegmentGeometry& geometry, const Camera& camera, const Pose& pose,
                                     const GeometryLabelOptions& options, const std::string& where) {
  return ComputeGeometryLabels(geometry, camera, {}, pose, options, where);
}

GeometryLabels ComputeGeometryLabels(const SegmentGeometry& geometry, const Camera& camera,
                                     const CameraCentreRays& centre_rays, const Pose& pose,
                                     const GeometryLabelOptions& options, const std::string& where) {
  options.Check();
  GeometryLabels out;
  const int w = camera.width_px(), h = camera.height_px();
  const std::size_t n = static_cast<std::size_t>(w) * h;
  out.width_px = w;
  out.height_px = h;
  out.labels.assign(n, static_cast<std::uint8_t>(GeometryLabel::kNotCast));
  out.sky_coverage.assign(n, std::numeric_limits<float>::quiet_NaN());
  const double px_per_rad = PixelsPerRadianAtCentre(camera);
  out.margin_px_at_centre = options.margin_deg * kDegToRad * px_per_rad;
  out.open_sky_city_only = geometry.has_city && !geometry.has_lidar;
  out.lidar_and_city = geometry.has_city && geometry.has_lidar;

  // Which pixels can see sky: a ray, above the horizon.
  std::vector<Eigen::Vector3d> own_rays;
  std::vector<std::uint8_t> own_valid;
  std::span<const Eigen::Vector3d> centre_camera = centre_rays.rays_camera;
  std::span<const std::uint8_t> valid = centre_rays.valid;
  if (centre_camera.empty()) {
    camera.UnprojectImage(own_rays, own_valid);
    centre_camera = own_rays;
    valid = own_valid;
  } else if (centre_camera.size() != n || valid.size() != n) {
    throw InputError(where + ": " + std::to_string(centre_camera.size()) + " given centre rays for " +
                     std::to_string(n) + " pixels");
  }
  const BelowHorizon below_horizon(options.horizon_deg * kDegToRad);
  std::vector<std::size_t> cast;
  std::vector<Eigen::Vector3d> centre_world;
  cast.reserve(n);  // address space only: no copy as they grow, pages touched as filled
  centre_world.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid[i]) continue;
    const Eigen::Vector3d d = pose.WorldFromCameraDirection(centre_camera[i]).normalized();
    if (below_horizon(d)) continue;
    cast.push_back(i);
    centre_world.push_back(d);
  }
  if (cast.empty()) return out;

  // Sub-pixel rays, S per cast pixel, made only for the pixels the casting asks for (every one
  // unless coarse-to-fine: geometry_coarse_to_fine.hpp).
  const std::size_t s = SubPixelOffsets(options.rays_per_pixel).size();
  const auto rays_at = [&](int rays_per_pixel) {
    return SubRayMakerFor(camera, pose, cast, centre_world, SubPixelOffsets(rays_per_pixel));
  };
  const fusion_internal::SubRayMaker make_rays = rays_at(options.rays_per_pixel);
  RayCasterOptions caster_options;
  caster_options.threads = options.threads;
  const RayCaster caster(geometry.scene, caster_options);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<PixelHits> hits(cast.size());
  std::size_t near_rays = 0;
  const auto reduce = [&](std::size_t k, std::span<const fusion_internal::SubRayHit> sub_hits) {
    PixelHits& p = hits[k];
    for (const fusion_internal::SubRayHit& hit : sub_hits) {
      if (!hit.hit()) {
        ++p.miss;
        continue;
      }
      if (hit.distance_m < options.inside_distance_m) ++near_rays;
      if (hit.cls == GeometryClass::kVegetation) {
        ++p.vegetation;
        continue;
      }
      ++p.solid;
      if (hit.distance_m < p.nearest_solid_m) {
        p.nearest_solid_m = hit.distance_m;
        p.nearest_is_lidar = geometry.is_lidar.at(hit.geometry_id) != 0;
        p.nearest_class = hit.cls == GeometryClass::kUnknown && !p.nearest_is_lidar ? GeometryClass::kBuilding
                                                                                      : hit.cls;
      }
    }
  };
  const fusion_internal::CoarseToFineCount count = fusion_internal::CastCoarseToFine(
      caster, make_rays, cast, w, h, s, options.coarse_step_px, reduce);
  out.rays_cast = count.cast;
  out.rays_copied = count.copied;
  const std::size_t sub_rays = cast.size() * s;

  // A camera inside a solid sees nothing but it: give the colour the word, and say so.
  if (InsideCityMesh(geometry, caster, pose.C_world) ||
      static_cast<double>(near_rays) > options.inside_hit_share * static_cast<double>(sub_rays)) {
    out.camera_inside = true;
    out.warnings.push_back(where + ": the camera at (" + std::to_string(pose.C_world.x()) + ", " +
                           std::to_string(pose.C_world.y()) + ", " + std::to_string(pose.C_world.z()) +
                           ") m ENU lies inside the geometry; its mask uses the colour tests alone");
    for (std::size_t i : cast) out.labels[i] = static_cast<std::uint8_t>(GeometryLabel::kUnknown);
    out.cast_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (auto l : out.labels) ++out.counts[l];
    return out;
  }

  // After the inside test, which counts the centre rays alone (its share is of them).
  if (options.edge_rays && s == 1) CastEdgeRays(cast, w, h, caster, rays_at(4), hits, reduce, out);

  TrustRules trust;
  trust.has_lidar = geometry.has_lidar;
  trust.has_city = geometry.has_city;
  trust.c = pose.C_world;
  trust.city_only = options.city_only_miss;
  if (geometry.has_lidar) {
    const double top = geometry.lidar_heights.MaxZWithin(pose.C_world.head<2>(), options.lidar_max_range_m);
    if (std::isfinite(top)) {
      // With a city model the lidar vouches as before, within its full reach; alone, it vouches
      // out to its range (GeometryLabelOptions::lidar_alone_trust_reach_m).
      const double reach = geometry.has_city ? options.lidar_full_reach_m : options.lidar_alone_trust_reach_m;
      trust.lidar_min_tan = (top + options.lidar_top_allowance_m - pose.C_world.z()) / reach;
    }
  }
  if (geometry.has_city && !geometry.city_bounds_enu.isEmpty()) {
    trust.city_box = Eigen::AlignedBox2d(geometry.city_bounds_enu.min().head<2>(),
                                         geometry.city_bounds_enu.max().head<2>());
    trust.city_top_z = geometry.city_bounds_enu.max().z();
  }

  // Labels from the sub-rays; the all-miss pixels wait for the hole test and the trust rules.
  std::vector<std::size_t> all_miss;
  for (std::size_t k = 0; k < cast.size(); ++k) {
    const std::size_t i = cast[k];
    const PixelHits& p = hits[k];
    out.sky_coverage[i] = p.SkyCoverage();
    GeometryLabel label;
    if (p.solid > 0) {
      label = LabelOfClass(p.nearest_class);
    } else if (p.vegetation > 0) {
      label = out.sky_coverage[i] < options.foliage_min_sky ? GeometryLabel::kVegetation : GeometryLabel::kFoliage;
    } else {
      label = GeometryLabel::kUnknown;
      all_miss.push_back(k);
    }
    out.labels[i] = static_cast<std::uint8_t>(label);
  }

  // Holes in scanned surfaces (glass): solid above and below at one depth.
  std::vector<std::uint8_t> hole(all_miss.size(), 0);
  std::vector<double> hole_depth(all_miss.size(), 0.0);
  if (geometry.has_lidar && options.close_lidar_holes && !all_miss.empty()) {
    std::vector<Eigen::Vector3d> dirs;
    std::vector<std::size_t> which;
    for (std::size_t m = 0; m < all_miss.size(); ++m) {
      const Eigen::Vector3d& d = centre_world[all_miss[m]];
      if (std::abs(d.z()) < 0.985) {  // within ~80 deg of the horizon: "up" is defined
        dirs.push_back(d);
        which.push_back(m);
      }
    }
    const std::vector<double> up =
        ProbeVertical(geometry, caster, pose.C_world, dirs, +1.0, options.hole_max_angle_deg, out.probe_rays);
    std::vector<Eigen::Vector3d> down_dirs;
    std::vector<std::size_t> down_which;
    for (std::size_t q = 0; q < dirs.size(); ++q) {
      if (!std::isnan(up[q])) {
        down_dirs.push_back(dirs[q]);
        down_which.push_back(q);
      }
    }
    const std::vector<double> down = ProbeVertical(geometry, caster, pose.C_world, down_dirs, -1.0,
                                                   options.hole_max_angle_deg, out.probe_rays);
    for (std::size_t q = 0; q < down_dirs.size(); ++q) {
      if (std::isnan(down[q])) continue;
      const double hu = up[down_which[q]], hd = down[q];
      if (std::abs(hu - hd) <= options.hole_depth_tolerance * std::max(hu, hd) + 0.5) {
        const std::size_t m = which[down_which[q]];
        hole[m] = 1;
        hole_depth[m] = 0.5 * (hu + hd) / std::max(1e-6, HorizontalNorm(centre_world[all_miss[m]]));
      }
    }
  }
  const double tallest_wall =
      geometry.has_lidar ? geometry.building_heights.MaxZWithin(pose.C_world.head<2>(), options.lidar_max_range_m)
                         : -std::numeric_limits<double>::infinity();
  UnscannedTops unseen;
  unseen.on = options.lidar_unscanned_tops;
  unseen.z_cam = pose.C_world.z();
  unseen.tan_beam = std::tan(options.lidar_beam_top_deg * kDegToRad);
  unseen.tolerance_m = options.lidar_beam_tolerance_m;
  unseen.tan_profiled = std::tan(std::min(89.0, options.lidar_beam_top_deg + options.lidar_profiled_above_deg) * kDegToRad);
  unseen.extra_m = options.lidar_unscanned_extra_m;
  unseen.city = geometry.has_city ? &geometry.city_heights : nullptr;
  unseen.city_band_m = options.lidar_unscanned_city_band ? options.lidar_unscanned_city_band_m : -1.0;
  std::optional<fusion_internal::HeightWithinBounds> city_bounds;
  if (unseen.on && unseen.city != nullptr && geometry.has_lidar && options.lidar_volume) {
    unseen.city_bounds = &city_bounds.emplace(geometry.city_heights, UnscannedTops::kFootprintRadiusM);
  }
  ObservedGround observed;
  if (options.lidar_unobserved_unknown && (!geometry.has_city || options.lidar_unobserved_with_city)) {
    observed.lidar = &geometry.lidar_heights;
    observed.city = geometry.has_city ? &geometry.city_heights : nullptr;
    observed.reach_m = options.lidar_full_reach_m;
    observed.z_cam = pose.C_world.z();
    observed.shadow_only = geometry.has_city || options.lidar_alone_unobserved_shadow_only;
    if (geometry.has_city) {
      // A building the model dropped is one of the city's: no taller than the tallest the model
      // or the scanner knows within the scanner's range, plus lidar_unobserved_city_allowance_m.
      const double city_top = geometry.city_heights.MaxZWithin(pose.C_world.head<2>(), options.lidar_max_range_m);
      observed.z_stop = std::max(tallest_wall, city_top) + options.lidar_unobserved_city_allowance_m;
    }
  }
  // The wall march and the trust rules, for the all-miss pixels that are not holes.
  std::vector<std::size_t> ruled, ruled_px;  // index m into all_miss, and its pixel
  for (std::size_t m = 0; m < all_miss.size(); ++m) {
    if (hole[m]) continue;
    ruled.push_back(m);
    ruled_px.push_back(cast[all_miss[m]]);
  }
  std::optional<fusion_internal::HullMarch> hull_march;
  if (geometry.has_lidar && options.lidar_volume && options.lidar_volume_hulls) {
    hull_march.emplace(fusion_internal::HullMarch{
        .walls = geometry.building_heights,
        .hulls = geometry.building_hulls,
        // With a city model, it knows the far walls' heights: no extrusion (as below).
        .full_reach_m = geometry.has_city || !options.lidar_alone_extrude_far_walls
                            ? std::numeric_limits<double>::infinity()
                            : options.lidar_full_reach_m,
        .max_range_m = options.lidar_max_range_m,
        .tallest_z = tallest_wall,
        .tolerance_m = options.lidar_volume_hull_tolerance_m,
        .unseen = {},
        .unseen_z_stop = tallest_wall + options.lidar_unscanned_extra_m});
    if (unseen.on) {
      hull_march->unseen = [&unseen](double top, double t, const Eigen::Vector2d& xy, double z) {
        return unseen.MissUnseen(top, t, xy, z);
      };
    }
  }
  const auto decide = [&](std::size_t r) {
    const std::size_t k = all_miss[ruled[r]];
    const WallVerdict wall =
        geometry.has_lidar && options.lidar_volume
            ? LidarWallVerdict(geometry.building_heights, pose.C_world, centre_world[k],
                               // With a city model, it knows the far walls' heights: no extrusion.
                               geometry.has_city || !options.lidar_alone_extrude_far_walls
                                   ? std::numeric_limits<double>::infinity()
                                   : options.lidar_full_reach_m,
                               options.lidar_max_range_m, tallest_wall, unseen, options.lidar_unscanned_extra_m,
                               observed, hull_march ? &*hull_march : nullptr)
            : WallVerdict{};
    fusion_internal::MissVerdict v;
    if (!std::isnan(wall.blocked_m)) {
      v.kind = fusion_internal::MissVerdict::kBlocked;
      v.blocked_m = static_cast<float>(wall.blocked_m);
    } else if (wall.over_unscanned_top || wall.over_unobserved) {
      v.kind = fusion_internal::MissVerdict::kUnscannedTop;
    } else if (trust.OpenSky(centre_world[k])) {
      v.kind = fusion_internal::MissVerdict::kOpenSky;
    }
    return v;
  };
  std::vector<fusion_internal::MissVerdict> verdicts(ruled.size());
  out.misses_decided = fusion_internal::DecideMisses(
      ruled_px, w, h, options.coarse_miss_rules ? options.coarse_step_px : 1, decide, verdicts);
  for (std::size_t m = 0; m < all_miss.size(); ++m) {
    if (!hole[m]) continue;
    const std::size_t k = all_miss[m];
    out.labels[cast[k]] = static_cast<std::uint8_t>(GeometryLabel::kBuilding);
    hits[k].nearest_solid_m = static_cast<float>(hole_depth[m]);
    hits[k].nearest_is_lidar = true;
  }
  for (std::size_t r = 0; r < ruled.size(); ++r) {
    const std::size_t k = all_miss[ruled[r]];
    const fusion_internal::MissVerdict& v = verdicts[r];
    switch (v.kind) {
      case fusion_internal::MissVerdict::kBlocked:
        out.labels[cast[k]] = static_cast<std::uint8_t>(GeometryLabel::kBuilding);
        hits[k].nearest_solid_m = v.blocked_m;
        hits[k].nearest_is_lidar = true;
        ++out.volume_blocked;
        break;
      case fusion_internal::MissVerdict::kUnscannedTop: ++out.unscanned_top; break;  // stays unknown
      case fusion_internal::MissVerdict::kOpenSky:
        out.labels[cast[k]] = static_cast<std::uint8_t>(GeometryLabel::kOpenSky);
        break;
      case fusion_internal::MissVerdict::kUnknown: break;
    }
  }
  out.cast_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  PaintMargin(out, cast, hits, options, px_per_rad);
  for (auto l : out.labels) ++out.counts[l];
  return out;
}

}  // namespace skydome
