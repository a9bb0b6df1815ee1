// Discs no cast ray can reach are not made (CastRays, MaskRaysReach): the reach against its
// closed form, the discs and hits that remain against those of the full cloud, and the cases
// where nothing may be left out (no LAS classes, thin-structure candidates, rays below the
// horizon).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fusion/geometry_test_scenes.hpp"
#include "skydome/core/camera.hpp"
#include "skydome/fusion/geometry_scene.hpp"
#include "skydome/fusion/mask_rays_reach.hpp"
#include "skydome/lidar/point_discs.hpp"
#include "skydome/lidar/ray_caster.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::Vector3d kCamera(0.0, 0.0, 2.5);

// A street: ground (class 2) on a 0.2 m grid, z = 0, and a 10 m wall (class 6) 15 m away.
PointCloud Street() {
  PointCloud c = test::WallGrid(-10, 10, 0, 10, 15, 0.1);
  for (int i = 0; i <= 100; ++i) {
    for (int j = 0; j <= 70; ++j) {
      c.xyz.emplace_back(-10.0 + 0.2 * i, 0.2 * j, 0.0);
      c.las_class.push_back(2);
    }
  }
  return c;
}

CastRays Level(double min_elevation_deg) {
  CastRays cast;
  cast.origins_enu = {kCamera};
  cast.min_elevation_rad = min_elevation_deg * kDeg;
  return cast;
}

TEST(CastRays, ReachIsTheLowestRayFromAnyOrigin) {
  // Level rays: a disc reaches them where its top (z + extent, plus 1 cm of slack) is at 2.5 m.
  const CastRays level = Level(0.0);
  EXPECT_TRUE(level.CanReach({5, 0, 1.895}, 0.6));
  EXPECT_FALSE(level.CanReach({5, 0, 1.885}, 0.6));
  EXPECT_FALSE(level.CanReach({500, 0, 1.885}, 0.6));  // however far
  // Rays dipping 1 deg: 100 m out (100.6 to the disc's far edge) they are 1.756 m lower.
  const CastRays dipping = Level(-1.0);
  const double floor = 2.5 - 100.6 * std::tan(1.0 * kDeg);
  EXPECT_TRUE(dipping.CanReach({100, 0, floor - 0.605}, 0.6));
  EXPECT_FALSE(dipping.CanReach({100, 0, floor - 0.615}, 0.6));
  // A second origin lower down reaches what the first does not.
  CastRays two = level;
  two.origins_enu.emplace_back(50, 0, 1.0);
  EXPECT_TRUE(two.CanReach({5, 0, 1.0}, 0.6));
  // Rays that may go straight down reach everything.
  EXPECT_TRUE(Level(-90.0).CanReach({0, 0, -100}, 0.0));
}

TEST(CastRays, PointsBelowEveryRayGetNoDiscAndTheOthersKeepTheirs) {
  const PointCloud street = Street();
  const CastRays cast = Level(0.0);
  const PointDiscs all = MakePointDiscs(street);
  const PointDiscs cut = MakePointDiscs(street, {}, "street", &cast);
  // Closed form: the ground and the wall's rows at z <= 1.8 (1.8 + 0.6 + 0.01 < 2.5).
  std::size_t below = 0;
  for (const Eigen::Vector3d& p : street.xyz) below += p.z() < 1.85 ? 1 : 0;
  EXPECT_EQ(cut.unreached_points, below);
  EXPECT_EQ(below, 101u * 71u + 201u * 19u);
  for (std::size_t i = 0; i < street.size(); ++i) {
    EXPECT_EQ(cut.classes[i], all.classes[i]) << i;
    if (street.xyz[i].z() < 1.85) continue;
    // Their neighbours are searched among all points, the rows below included.
    EXPECT_EQ(cut.spacing_m[i], all.spacing_m[i]) << i;
    EXPECT_EQ(cut.radius_m[i], all.radius_m[i]) << i;
  }
  EXPECT_EQ(cut.oriented_centres_enu.size() + cut.facing_centres_enu.size() + below,
            all.oriented_centres_enu.size() + all.facing_centres_enu.size());
}

TEST(CastRays, TheDiscsLeftOutAreThoseNoOriginReachesWhateverTheirNumber) {
  // A trajectory of 60 images at 1.5-2.7 m along the street and rays dipping 2 deg: the points
  // left out are those CanReach, looping over every origin, says no ray reaches.
  CastRays cast;
  for (int k = 0; k < 60; ++k) cast.origins_enu.emplace_back(-9.0 + 0.3 * k, 3.0 + 0.1 * (k % 7), 1.5 + 0.02 * k);
  cast.min_elevation_rad = -2.0 * kDeg;
  const PointCloud street = Street();
  std::size_t expected = 0;
  for (const Eigen::Vector3d& p : street.xyz) expected += cast.CanReach(p, PointDiscOptions{}.max_radius_m) ? 0 : 1;
  EXPECT_GT(expected, 1000u);
  EXPECT_LT(expected, street.size());
  EXPECT_EQ(MakePointDiscs(street, {}, "street", &cast).unreached_points, expected);
}

TEST(CastRays, RaysAboveTheHorizonHitWhatTheyHitInTheWholeCloud) {
  SegmentGeometryOptions full_options, cut_options;
  full_options.sources = cut_options.sources = GeometrySources::kLidar;
  cut_options.cast_rays = Level(0.0);
  const SegmentGeometry full = MakeSegmentGeometry({}, {Street()}, full_options);
  const SegmentGeometry cut = MakeSegmentGeometry({}, {Street()}, cut_options);
  EXPECT_GT(cut.points_unreached, 0u);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> azimuth(30 * kDeg, 150 * kDeg), elevation(0.0, 40 * kDeg);
  std::vector<Ray> rays(20000);
  for (Ray& r : rays) {
    const double a = azimuth(rng), e = elevation(rng);
    r.origin_enu = kCamera;
    r.direction = Eigen::Vector3f(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
  }
  std::vector<Hit> full_hits(rays.size()), cut_hits(rays.size());
  RayCaster(full.scene).Intersect(rays, full_hits);
  RayCaster(cut.scene).Intersect(rays, cut_hits);
  int hits = 0;
  for (std::size_t k = 0; k < rays.size(); ++k) {
    ASSERT_EQ(full_hits[k].hit(), cut_hits[k].hit()) << k;
    if (!full_hits[k].hit()) continue;
    ++hits;
    EXPECT_EQ(full_hits[k].distance_m, cut_hits[k].distance_m) << k;
  }
  EXPECT_GT(hits, 5000);  // the wall, 15 m away and 10 m tall, meets the lower rays
}

TEST(CastRays, NothingIsLeftOutWithoutClassesOrForThinCandidates) {
  const CastRays cast = Level(0.0);
  PointCloud unclassified = Street();
  unclassified.las_class.clear();
  EXPECT_EQ(MakePointDiscs(unclassified, {}, "street", &cast).unreached_points, 0u);
  // Unclassified (LAS 1) points may be a post's or a cable's: their chains run along a line.
  PointCloud posts = Street();
  for (auto& code : posts.las_class) code = 1;
  EXPECT_EQ(MakePointDiscs(posts, {}, "street", &cast).unreached_points, 0u);
}

TEST(MaskRaysReach, BelowTheHorizonLessASubRaysOffset) {
  SegmentManifest manifest;
  ImageEntry image;
  image.pose.C_world = kCamera;
  manifest.images = {image};
  CameraIntrinsics pinhole;
  pinhole.model = CameraModel::kPinhole;
  pinhole.width_px = 640;
  pinhole.height_px = 480;
  pinhole.fx_px = pinhole.fy_px = 320;
  pinhole.cx_px = 319.5;
  pinhole.cy_px = 239.5;
  // A pinhole pixel subtends most at the principal point: 1 / f.
  EXPECT_NEAR(MaxPixelAngleRad(Camera::Create(pinhole, "test")), std::atan(1.0 / 320.0), 1e-6);
  MaskSettings mask;
  mask.colour.horizon_deg = 0.0;
  mask.geometry_labels.rays_per_pixel = 1;  // centre rays: none below the horizon
  auto reach = MaskRaysReach(manifest, mask, {{"c", pinhole}});
  ASSERT_TRUE(reach);
  EXPECT_EQ(reach->min_elevation_rad, 0.0);
  ASSERT_EQ(reach->origins_enu.size(), 1u);
  EXPECT_EQ(reach->origins_enu[0], kCamera);
  mask.geometry_labels.rays_per_pixel = 4;
  reach = MaskRaysReach(manifest, mask, {{"c", pinhole}});
  EXPECT_NEAR(reach->min_elevation_rad, -std::atan(1.0 / 320.0), 1e-6);
  mask.geometry_labels.close_lidar_holes = true;  // probes tilted down by up to 8 deg
  reach = MaskRaysReach(manifest, mask, {{"c", pinhole}});
  EXPECT_NEAR(reach->min_elevation_rad, -std::atan(1.0 / 320.0) - 8.0 * kDeg, 1e-6);
  mask.cast_below_horizon = true;
  EXPECT_FALSE(MaskRaysReach(manifest, mask, {{"c", pinhole}}));
}

}  // namespace
}  // namespace skydome
