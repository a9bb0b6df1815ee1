// The edge rays (GeometryLabelOptions::edge_rays): with one ray per pixel, the pixels at a
// solidity boundary are cast again with the 4 sub-rays of rays_per_pixel 4. Checked on a wall
// whose silhouette runs through a pixel column at a place worked out by hand, so that the centre
// ray misses it and exactly one sub-ray hits, and on a boundary map written out by hand.
#include <gtest/gtest.h>

#include <vector>

#include "../../fusion/src/geometry_edge_rays.hpp"
#include "fusion/geometry_test_scenes.hpp"
#include "lidar/ray_test_shapes.hpp"
#include "skydome/fusion/geometry_labels.hpp"

namespace skydome {
namespace {

using test::LookingNorth;
using test::Pinhole;

// A 40 x 30 pinhole of focal 100 px at the origin looking north: pixel column u sees the
// vertical plane of slope x / y = (u - 19.5) / 100, whatever its row. Rows 0..14 lie above the
// horizon (row 14 at +0.29 deg, its sub-rays at +-0.375 px still above), rows 15..29 below: not cast.
constexpr int kW = 40, kH = 30, kCastRows = 15;
constexpr double kF = 100.0, kCx = 19.5;

// The wall's west silhouette lies at column 25.25: a quarter pixel right of column 25's centre,
// so that its centre ray (25.0) passes west of the wall, as do its sub-rays at 24.625, 24.875 and
// 25.125 (offsets -3/8, -1/8, +1/8), while the one at 25.375 (+3/8) hits.
constexpr double kEdgeColumn = 25.25;

// A slab 0.5 m deep from y = 10 m, 20 m wide, from below the horizon to 78 deg up. Seen from
// x = 0, west of it, its silhouette is the far west corner (x0, 10.5): x0 = 10.5 * slope.
SegmentGeometry WallEastOfCentre() {
  const double x0 = 10.5 * (kEdgeColumn - kCx) / kF;
  SegmentGeometryOptions o;
  o.sources = GeometrySources::kCity;
  return MakeSegmentGeometry({test::MakeBox({x0, 10.0, -5.0}, {x0 + 20.0, 10.5, 50.0})}, {}, o);
}

GeometryLabelOptions OneRayNoMargin() {
  GeometryLabelOptions o;
  o.rays_per_pixel = 1;
  o.margin_deg = 0.0;  // the margin would paint over the pixels under test
  o.city_margin_m = 0.0;
  return o;
}

GeometryLabels Labels(const GeometryLabelOptions& o) {
  return ComputeGeometryLabels(WallEastOfCentre(), Pinhole(kW, kH, kF), LookingNorth({0, 0, 0}), o);
}

TEST(GeometryEdgeRays, TheColumnTheEdgeCrossesBecomesSolidWithItsOneSubRayOfSky) {
  const GeometryLabels one = Labels(OneRayNoMargin());
  GeometryLabelOptions o = OneRayNoMargin();
  o.edge_rays = true;
  const GeometryLabels edge = Labels(o);
  for (int y = 0; y < kCastRows; ++y) {
    // One ray: the centre of column 25 misses the wall, column 26 hits it.
    EXPECT_FALSE(IsSolid(one.At(25, y))) << "row " << y;
    EXPECT_TRUE(IsSolid(one.At(26, y))) << "row " << y;
    // Edge rays: column 25's sub-ray at 25.375 hits: solid, 3 of 4 sub-rays escape.
    EXPECT_TRUE(IsSolid(edge.At(25, y))) << "row " << y;
    EXPECT_FLOAT_EQ(edge.sky_coverage[static_cast<std::size_t>(y) * kW + 25], 0.75f) << "row " << y;
    EXPECT_FLOAT_EQ(edge.sky_coverage[static_cast<std::size_t>(y) * kW + 26], 0.0f) << "row " << y;
    // Away from the edge nothing changes.
    for (int x = 0; x < kW; ++x) {
      if (x == 25) continue;
      EXPECT_EQ(edge.At(x, y), one.At(x, y)) << "pixel " << x << ", " << y;
    }
  }
  for (int y = kCastRows; y < kH; ++y) EXPECT_EQ(edge.At(25, y), GeometryLabel::kNotCast);
}

TEST(GeometryEdgeRays, RaysCountedByHand) {
  GeometryLabelOptions o = OneRayNoMargin();
  o.edge_rays = true;
  const GeometryLabels edge = Labels(o);
  // 40 x 15 centre rays; the boundary is columns 25 and 26 in each of the 15 rows, 4 rays each.
  EXPECT_EQ(edge.rays_edge, 2u * kCastRows * 4);
  EXPECT_EQ(edge.rays_cast, static_cast<std::size_t>(kW) * kCastRows + edge.rays_edge);
  EXPECT_EQ(Labels(OneRayNoMargin()).rays_edge, 0u);
}

TEST(GeometryEdgeRays, SolidityEqualsFourRaysEverywhere) {
  GeometryLabelOptions o = OneRayNoMargin();
  o.edge_rays = true;
  const GeometryLabels edge = Labels(o);
  GeometryLabelOptions four = OneRayNoMargin();
  four.rays_per_pixel = 4;
  const GeometryLabels full = Labels(four);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      EXPECT_EQ(IsSolid(edge.At(x, y)), IsSolid(full.At(x, y))) << "pixel " << x << ", " << y;
    }
  }
  // The edge pixels' coverage is four rays' too.
  for (int y = 0; y < kCastRows; ++y) {
    for (int x : {25, 26}) {
      const std::size_t i = static_cast<std::size_t>(y) * kW + x;
      EXPECT_EQ(edge.sky_coverage[i], full.sky_coverage[i]) << "pixel " << x << ", " << y;
    }
  }
}

TEST(GeometryEdgeRays, IgnoredWithFourRays) {
  GeometryLabelOptions o = OneRayNoMargin();
  o.rays_per_pixel = 4;
  const GeometryLabels plain = Labels(o);
  o.edge_rays = true;
  const GeometryLabels edge = Labels(o);
  EXPECT_EQ(edge.rays_edge, 0u);
  EXPECT_EQ(edge.rays_cast, plain.rays_cast);
  EXPECT_EQ(edge.labels, plain.labels);
}

// A 5 x 3 image, pixel (0, 1) not cast (outside the lens); solid S, not solid ., not cast -:
//     . . S S S
//     - . . S S
//     . . . . S
// At the boundary (a cast 4-neighbour of the other kind): (1,0) (2,0) (2,1) (3,1) (3,2) (4,2).
// Not: (0,0), whose other neighbour is not cast, and (3,0) (4,0) (4,1), solid all round.
TEST(GeometryEdgeRays, BoundaryPixelsOfAHandMap) {
  const std::vector<std::size_t> pixels = {0, 1, 2, 3, 4, 6, 7, 8, 9, 10, 11, 12, 13, 14};
  const std::vector<std::uint8_t> solid = {0, 0, 1, 1, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1};
  const std::vector<std::size_t> edge = fusion_internal::SolidityBoundaryPixels(pixels, solid, 5, 3);
  // As indices into `pixels`: (1,0) 1, (2,0) 2, (2,1) 6, (3,1) 7, (3,2) 12, (4,2) 13.
  EXPECT_EQ(edge, (std::vector<std::size_t>{1, 2, 6, 7, 12, 13}));
}

TEST(GeometryEdgeRays, NoBoundaryInAUniformImage) {
  const std::vector<std::size_t> pixels = {0, 1, 2, 3};
  EXPECT_TRUE(fusion_internal::SolidityBoundaryPixels(pixels, std::vector<std::uint8_t>(4, 1), 2, 2).empty());
  EXPECT_TRUE(fusion_internal::SolidityBoundaryPixels(pixels, std::vector<std::uint8_t>(4, 0), 2, 2).empty());
}

}  // namespace
}  // namespace skydome
