// The unscanned-top rule with lidar and a city model together, where the scan stands out of the
// model's envelope (GeometryLabelOptions::lidar_unscanned_city_band; docs/geometry_masks.md,
// "Both sources: the model's envelope over an unscanned top"), on a constructed street whose
// answers follow from the geometry.
//
// The camera stands at (0, 0, 1.5) looking north (pinhole, f = 100 px, 200 x 150). East of it
// stands a building, [4.5, 14.5] x [0, 60] x [0, 10] m, in the model as a plain box (LoD2). The
// true building has balconies on its west face, a stack 1 m deep: [3.5, 4.5] x [5, 30] x
// [0, 9.9]. The scanner rode with the camera: its 15 deg top beam met the balconies' fronts
// (x = 3.5) at 1.5 + d tan(15 deg), d the horizontal distance, and it scanned them up to 0.3 m
// below that (the unscanned-top rule's "top at the beam"); their upper part is in neither source,
// so it is not in the scene, and the test says what the labels must not claim there. Rays that
// pass the balconies above what was scanned and then clear the model's roof (the ray at x = 3.5
// at most 9.9 m up, at x = 4.5 at least 10 m) are the canyon's false sky: a real balcony taken
// for open sky because the model's height vouched for the miss beside its wall.
//
// Why every such ray must come out unknown, if its path over x in [3.5, 4] lies within the scanned
// y, [5.5, 29.5] (OverTheScan; the march samples the 1 m cells of the scan, which start at its
// corner, (3.5, 5)): the first 0.5 m sample past x = 3.5 lies over the scanned column (the path
// over [3.5, 4) is 0.5 / sin(azimuth) >= 0.5 m long), in a 1 m cell of the model's footprint
// grid that only its ground touches (its west wall, x = 4.5, touches [4, 5)), at most
// 0.5 tan(e) < 0.3 m above the 9.9 m or less where the ray crossed x = 3.5: below the model's
// height (10 m) plus the 1 m band.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "fusion/geometry_test_scenes.hpp"
#include "lidar/ray_test_shapes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_labels.hpp"

namespace skydome {
namespace {

constexpr double kF = 100.0;
constexpr int kW = 200, kH = 150;
constexpr double kCx = (kW - 1) / 2.0, kCy = (kH - 1) / 2.0;
const Eigen::Vector3d kCamera(0, 0, 1.5);
constexpr double kBeamTan = 0.26794919243112270;  // tan(15 deg)

struct Box {
  Eigen::Vector3d lo, hi;
};
const Box kModelBox{{4.5, 0, 0}, {14.5, 60, 10}};
const Box kBalconies{{3.5, 5, 0}, {4.5, 30, 9.9}};

// The world direction of pixel (u, v) of the level camera looking north: east, north, up.
Eigen::Vector3d Direction(int u, int v) { return Eigen::Vector3d(u - kCx, kF, kCy - v).normalized(); }

// The slab test, written here: does the ray from the camera along d meet the closed box?
bool Meets(const Eigen::Vector3d& d, const Box& b) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (kCamera[a] < b.lo[a] || kCamera[a] > b.hi[a]) return false;
      continue;
    }
    double ta = (b.lo[a] - kCamera[a]) / d[a], tb = (b.hi[a] - kCamera[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

// The ray's height where it crosses the vertical plane x = x_m, and the y there (d.x() > 0).
double HeightAtX(const Eigen::Vector3d& d, double x_m) { return kCamera.z() + (x_m / d.x()) * d.z(); }
double NorthAtX(const Eigen::Vector3d& d, double x_m) { return (x_m / d.x()) * d.y(); }

TriangleMesh Ground() {
  TriangleMesh g;
  g.vertices = {{-300, -300, -2}, {300, -300, -2}, {300, 300, -2}, {-300, 300, -2}};
  g.triangles = {{0, 1, 2}, {0, 2, 3}};
  g.geometry_class = {GeometryClass::kGround, GeometryClass::kGround};
  return g;
}

// A scanned front at x = x_m, y in [5, 30], on a 0.1 m grid, up to 0.3 m below where the top
// beam fired from the camera meets each column (building points, LAS 6).
PointCloud ScannedToTheBeam(double x_m) {
  PointCloud c;
  for (int i = 0; i <= 250; ++i) {
    const double y = 5.0 + 0.1 * i;
    const double top = kCamera.z() + std::hypot(x_m, y) * kBeamTan - 0.3;
    for (int j = 0; 0.1 * j <= top + 1e-9; ++j) {
      c.xyz.emplace_back(x_m, y, 0.1 * j);
      c.las_class.push_back(6);
    }
  }
  return c;
}

GeometryLabelOptions Exact(bool band) {
  GeometryLabelOptions o;
  o.rays_per_pixel = 1;
  o.margin_deg = 0;
  o.city_margin_m = 0;
  o.lidar_margin_m = 0;
  // Nothing was scanned beyond the building: the unobserved rule would leave the rays over its
  // roof unknown for that alone (test_geometry_labels_unobserved.cpp tests it).
  o.lidar_unobserved_unknown = false;
  o.lidar_unscanned_city_band = band;
  o.lidar_unscanned_city_band_m = 1.0;
  return o;
}

GeometryLabels Label(const std::vector<TriangleMesh>& city, const PointCloud& lidar, bool band) {
  SegmentGeometryOptions so;
  so.sources = GeometrySources::kBoth;
  const SegmentGeometry g = MakeSegmentGeometry(city, {lidar}, so);
  return ComputeGeometryLabels(g, test::Pinhole(kW, kH, kF), test::LookingNorth(kCamera), Exact(band));
}

// The ray's path over x in [3.5, 4] lies within the scanned y (above).
bool OverTheScan(const Eigen::Vector3d& d) {
  return d.x() > 0.05 && NorthAtX(d, 3.5) >= 5.5 && NorthAtX(d, 4.0) <= 29.5;
}

// The pixels whose centre ray passes the balconies over the scan and clears the model: what the
// camera sees of them against the sky the model claims.
std::vector<std::pair<int, int>> BalconyPixelsBesideTheModel() {
  std::vector<std::pair<int, int>> out;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const Eigen::Vector3d d = Direction(u, v);
      if (OverTheScan(d) && Meets(d, kBalconies) && !Meets(d, kModelBox)) out.emplace_back(u, v);
    }
  }
  return out;
}

TEST(GeometryLabelsCityBand, BalconiesTheModelLacksAboveTheScanAreNeverOpenSky) {
  const std::vector<std::pair<int, int>> balcony = BalconyPixelsBesideTheModel();
  ASSERT_GE(balcony.size(), 20u);  // the case exists in this camera
  const std::vector<TriangleMesh> city = {test::MakeBox(kModelBox.lo, kModelBox.hi), Ground()};
  const PointCloud scan = ScannedToTheBeam(3.5);
  const GeometryLabels with = Label(city, scan, true);
  const GeometryLabels without = Label(city, scan, false);
  std::size_t unknown = 0, open_before = 0;
  for (const auto& [u, v] : balcony) {
    EXPECT_NE(with.At(u, v), GeometryLabel::kOpenSky) << u << "," << v;
    unknown += with.At(u, v) == GeometryLabel::kUnknown;
    open_before += without.At(u, v) == GeometryLabel::kOpenSky;
  }
  // Most are above the scan (the rest hit its discs: building), and without the band the model's
  // height vouched for them: the fault this rule is for.
  EXPECT_GE(unknown, balcony.size() / 2);
  EXPECT_GE(open_before, balcony.size() / 2);
}

TEST(GeometryLabelsCityBand, RaysAboveTheBandStayOpenSky) {
  // A ray over the balcony column 11.3 m up or higher at x = 3.5 is above the model's 10 m plus
  // the 1 m band over the whole column (z only rises along it): the model's height
  // vouches, as it did before. Every ray there misses the model (above its 10 m roof) and the
  // model's extent ends 300 m out, far above its top: the city trusts it.
  const std::vector<TriangleMesh> city = {test::MakeBox(kModelBox.lo, kModelBox.hi), Ground()};
  const GeometryLabels labels = Label(city, ScannedToTheBeam(3.5), true);
  std::size_t checked = 0;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const Eigen::Vector3d d = Direction(u, v);
      if (!OverTheScan(d) || HeightAtX(d, 3.5) < 11.3) continue;
      EXPECT_EQ(labels.At(u, v), GeometryLabel::kOpenSky) << u << "," << v;
      ++checked;
    }
  }
  EXPECT_GE(checked, 50u);
}

TEST(GeometryLabelsCityBand, AScanOnTheModelsFacadeLeavesTheModelsAnswer) {
  // No balconies: the true building is the model's box, and the scan lies on its west wall
  // (x = 4.5, in the 1 m cells the model's footprint touches). A ray that clears the roof is
  // open sky with the band as without it, right over the eaves too (10 to 11 m up at x = 4.5).
  const std::vector<TriangleMesh> city = {test::MakeBox(kModelBox.lo, kModelBox.hi), Ground()};
  const PointCloud scan = ScannedToTheBeam(4.5);
  const GeometryLabels with = Label(city, scan, true);
  const GeometryLabels without = Label(city, scan, false);
  std::size_t eaves = 0;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      EXPECT_EQ(with.At(u, v), without.At(u, v)) << u << "," << v;
      const Eigen::Vector3d d = Direction(u, v);
      if (d.x() <= 0.05 || Meets(d, kModelBox)) continue;
      const double z = HeightAtX(d, 4.5), y = NorthAtX(d, 4.5);
      if (y < 6 || y > 29 || z < 10.0 || z > 11.0) continue;
      EXPECT_EQ(with.At(u, v), GeometryLabel::kOpenSky) << u << "," << v;
      ++eaves;
    }
  }
  EXPECT_GE(eaves, 5u);
}

TEST(GeometryLabelsCityBand, ABuildingTheModelDroppedIsUnknownAboveTheScan) {
  // The model lacks the building altogether (ground only): nothing explains the scanned top, so
  // every ray through the true building (box and balconies) that passes over the scan is unknown
  // above it, band or not (the unscanned-top rule as with lidar alone; below it, the scan's
  // discs and the volume rule make it building).
  const std::vector<TriangleMesh> city = {Ground()};
  const PointCloud scan = ScannedToTheBeam(3.5);
  for (bool band : {true, false}) {
    const GeometryLabels labels = Label(city, scan, band);
    std::size_t through = 0;
    for (int v = 0; v < kH; ++v) {
      for (int u = 0; u < kW; ++u) {
        const Eigen::Vector3d d = Direction(u, v);
        if (!OverTheScan(d) || (!Meets(d, kModelBox) && !Meets(d, kBalconies))) continue;
        EXPECT_NE(labels.At(u, v), GeometryLabel::kOpenSky) << u << "," << v << " band " << band;
        through += labels.At(u, v) == GeometryLabel::kUnknown;
      }
    }
    EXPECT_GE(through, 20u);
  }
}

TEST(GeometryLabelsCityBand, Defaults) {
  EXPECT_TRUE(GeometryLabelOptions{}.lidar_unscanned_city_band);
  EXPECT_EQ(GeometryLabelOptions{}.lidar_unscanned_city_band_m, 1.0);
  GeometryLabelOptions o;
  o.lidar_unscanned_city_band_m = -0.5;
  EXPECT_THROW(o.Check(), InputError);
}

}  // namespace
}  // namespace skydome
