// Coarse-to-fine casting of the geometry labels (coarse_step_px > 1) against full casting, the
// independent reference: the labels agree except within one step of a boundary of the full
// labels, and fewer rays are cast (counted).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "fusion/geometry_test_scenes.hpp"
#include "lidar/ray_test_shapes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_labels.hpp"

namespace skydome {
namespace {

using test::LookingNorth;
using test::Pinhole;

constexpr int kW = 240, kH = 180;
constexpr double kF = 120.0;

// Pixels where the full labels change between 4-neighbours: the boundaries.
std::vector<std::uint8_t> Boundaries(const GeometryLabels& g) {
  std::vector<std::uint8_t> b(g.labels.size(), 0);
  for (int y = 0; y < g.height_px; ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      const GeometryLabel l = g.At(x, y);
      if ((x + 1 < g.width_px && g.At(x + 1, y) != l) || (y + 1 < g.height_px && g.At(x, y + 1) != l)) {
        b[static_cast<std::size_t>(y) * g.width_px + x] = 1;
        if (x + 1 < g.width_px && g.At(x + 1, y) != l) b[static_cast<std::size_t>(y) * g.width_px + x + 1] = 1;
        if (y + 1 < g.height_px && g.At(x, y + 1) != l) b[static_cast<std::size_t>(y + 1) * g.width_px + x] = 1;
      }
    }
  }
  return b;
}

// Chebyshev distance from (x, y) to the nearest boundary pixel, capped at `cap` + 1.
int DistanceToBoundary(const std::vector<std::uint8_t>& b, int w, int h, int x, int y, int cap) {
  for (int r = 0; r <= cap; ++r) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        const int xx = x + dx, yy = y + dy;
        if (xx >= 0 && yy >= 0 && xx < w && yy < h && b[static_cast<std::size_t>(yy) * w + xx]) return r;
      }
    }
  }
  return cap + 1;
}

struct Comparison {
  std::size_t differing = 0;
  int farthest_from_boundary = 0;
};

Comparison Compare(const GeometryLabels& full, const GeometryLabels& coarse, int step) {
  const std::vector<std::uint8_t> b = Boundaries(full);
  Comparison c;
  for (int y = 0; y < full.height_px; ++y) {
    for (int x = 0; x < full.width_px; ++x) {
      if (full.At(x, y) == coarse.At(x, y)) continue;
      ++c.differing;
      c.farthest_from_boundary =
          std::max(c.farthest_from_boundary, DistanceToBoundary(b, full.width_px, full.height_px, x, y, 2 * step));
    }
  }
  return c;
}

// Three boxes at different depths (the far one taller, overlapping the near one in view) on a
// ground slab 600 m across (so that the city model vouches for the sky above 5.5 deg), looking
// north and 20 deg up: building, margins and open sky in one image.
SegmentGeometry TwoBoxCity() {
  SegmentGeometryOptions o;
  o.sources = GeometrySources::kCity;
  return MakeSegmentGeometry({test::MakeBox({-6, 20, -2}, {4, 28, 9}), test::MakeBox({2, 45, -2}, {20, 60, 30}),
                              test::MakeBox({-40, 30, -2}, {-22, 36, 14}),
                              test::MakeBox({-300, -300, -3}, {300, 300, -2})},
                             {}, o);
}

Pose LookingNorthAndUp(const Eigen::Vector3d& c, double pitch_deg) {
  Pose p = LookingNorth(c);
  const double a = pitch_deg * std::numbers::pi / 180.0;
  p.R_world_from_camera = Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX())) * p.R_world_from_camera;
  return p;
}

TEST(GeometryCoarseToFine, StepOneCastsEveryRayAndCopiesNone) {
  const SegmentGeometry city = TwoBoxCity();
  GeometryLabelOptions o;
  const GeometryLabels g = ComputeGeometryLabels(city, Pinhole(kW, kH, kF), LookingNorthAndUp({0, 0, 1.5}, 20), o);
  EXPECT_EQ(g.rays_copied, 0u);
  std::size_t cast_pixels = 0;
  for (auto l : g.labels) cast_pixels += static_cast<GeometryLabel>(l) != GeometryLabel::kNotCast;
  EXPECT_EQ(g.rays_cast, 4 * cast_pixels);
}

TEST(GeometryCoarseToFine, CityLabelsAgreeExceptNearBoundariesWithFewerRays) {
  const SegmentGeometry city = TwoBoxCity();
  const Camera camera = Pinhole(kW, kH, kF);
  const Pose pose = LookingNorthAndUp({0, 0, 1.5}, 20);
  GeometryLabelOptions o;  // the defaults: 4 sub-rays, margins on
  const GeometryLabels full = ComputeGeometryLabels(city, camera, pose, o);
  ASSERT_GT(full.counts[static_cast<int>(GeometryLabel::kBuilding)], 2000u);
  ASSERT_GT(full.counts[static_cast<int>(GeometryLabel::kOpenSky)], 2000u);
  for (int step : {2, 4, 8}) {
    o.coarse_step_px = step;
    const GeometryLabels coarse = ComputeGeometryLabels(city, camera, pose, o);
    const Comparison c = Compare(full, coarse, step);
    EXPECT_LE(c.farthest_from_boundary, step) << "step " << step << ", " << c.differing << " pixels differ";
    // Straight edges of boxes always separate the corners of the blocks they cross.
    EXPECT_EQ(c.differing, 0u) << "step " << step;
    EXPECT_EQ(coarse.rays_cast + coarse.rays_copied, full.rays_cast) << "step " << step;
    EXPECT_LT(coarse.rays_cast, full.rays_cast * (step == 2 ? 0.6 : step == 4 ? 0.35 : 0.25)) << "step " << step;
  }
}

TEST(GeometryCoarseToFine, LidarLabelsAgreeExceptNearBoundaries) {
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kBoth;
  const SegmentGeometry g =
      MakeSegmentGeometry({test::MakeBox({-30, 25, 0}, {-15, 35, 20})}, {test::WallWithHoleAndCrown()}, so);
  const Camera camera = Pinhole(kW, kH, kF);
  const Pose pose = LookingNorthAndUp({0, 0, 1.5}, 10);
  GeometryLabelOptions o;
  const GeometryLabels full = ComputeGeometryLabels(g, camera, pose, o);
  ASSERT_GT(full.counts[static_cast<int>(GeometryLabel::kBuilding)], 2000u);
  for (int step : {4, 8}) {
    o.coarse_step_px = step;
    const GeometryLabels coarse = ComputeGeometryLabels(g, camera, pose, o);
    const Comparison c = Compare(full, coarse, step);
    EXPECT_LE(c.farthest_from_boundary, step) << "step " << step << ", " << c.differing << " pixels differ";
    EXPECT_LT(c.differing, full.labels.size() / 100) << "step " << step;
    EXPECT_LT(coarse.rays_cast, full.rays_cast) << "step " << step;
    EXPECT_EQ(coarse.rays_cast + coarse.rays_copied, full.rays_cast) << "step " << step;
  }
}

// The stated cost: a post narrower than the step, standing in open sky between agreeing
// corners, can vanish; at step 1 it is there.
TEST(GeometryCoarseToFine, APostNarrowerThanTheStepMayBeLost) {
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kCity;
  // 0.3 m wide at 40 m in front of a level camera: 0.9 px at f = 120, at u = 124.0..124.9,
  // between the step-8 columns 120 and 128 (whose sub-rays reach 120.375 and 127.625).
  const SegmentGeometry city =
      MakeSegmentGeometry({test::MakeBox({1.5, 40, -2}, {1.8, 40.3, 60})}, {}, so);
  const Camera camera = Pinhole(kW, kH, kF);
  const Pose pose = LookingNorth({0, 0, 1.5});
  GeometryLabelOptions o;
  o.margin_deg = 0;
  o.city_margin_m = 0;
  const GeometryLabels full = ComputeGeometryLabels(city, camera, pose, o);
  o.coarse_step_px = 8;
  const GeometryLabels coarse = ComputeGeometryLabels(city, camera, pose, o);
  const std::size_t full_post = full.counts[static_cast<int>(GeometryLabel::kBuilding)];
  EXPECT_GT(full_post, 100u);
  // Kept only in the block row at the horizon, where corners below it are not cast.
  EXPECT_LT(coarse.counts[static_cast<int>(GeometryLabel::kBuilding)], full_post / 4);
  EXPECT_LE(Compare(full, coarse, 8).farthest_from_boundary, 8);
}

TEST(GeometryCoarseToFine, StepOutOfRangeIsRefused) {
  GeometryLabelOptions o;
  o.coarse_step_px = 0;
  EXPECT_THROW(o.Check(), InputError);
  o.coarse_step_px = 33;
  EXPECT_THROW(o.Check(), InputError);
}

}  // namespace
}  // namespace skydome
