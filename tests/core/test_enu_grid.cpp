// The grid conversion of projected clouds to ENU (core/src/enu_grid.hpp): against the exact
// per-point conversion and the closed-form ECEF -> ENU rotation, at the extremes (high latitude,
// large extents and heights), and its refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "../../core/src/enu_grid.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/geodesy.hpp"

namespace skydome {
namespace {

using core_internal::EnuGrid;

constexpr double kDeg = std::numbers::pi / 180.0;

// WGS84 closed forms (EPSG Guidance Note 7-2, 2.2.1 and 4.1.2), independent of GeographicLib.
Eigen::Vector3d EcefClosedForm(double lat_deg, double lon_deg, double h) {
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2 - f);
  const double p = lat_deg * kDeg, l = lon_deg * kDeg;
  const double n = a / std::sqrt(1 - e2 * std::sin(p) * std::sin(p));
  return {(n + h) * std::cos(p) * std::cos(l), (n + h) * std::cos(p) * std::sin(l), (n * (1 - e2) + h) * std::sin(p)};
}
Eigen::Vector3d EnuClosedForm(const Geodetic& o, const Eigen::Vector3d& ecef) {
  const double p = o.lat_deg * kDeg, l = o.lon_deg * kDeg;
  const Eigen::Vector3d d = ecef - EcefClosedForm(o.lat_deg, o.lon_deg, o.height_m);
  return {-std::sin(l) * d.x() + std::cos(l) * d.y(),
          -std::sin(p) * std::cos(l) * d.x() - std::sin(p) * std::sin(l) * d.y() + std::cos(p) * d.z(),
          std::cos(p) * std::cos(l) * d.x() + std::cos(p) * std::sin(l) * d.y() + std::sin(p) * d.z()};
}

struct Cloud {
  std::vector<Eigen::Vector3d> source;  // easting, northing, height
  std::vector<Geodetic> geodetic;       // where each point truly is (the height without the offset)
};

// Points drawn in geodetic coordinates around `centre` and projected by the crs's forward map.
Cloud RandomCloud(const Crs& crs, const Geodetic& centre, double half_extent_m, double h_min, double h_max,
                  std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), h(h_min, h_max);
  const double dlat = half_extent_m / 111000.0, dlon = dlat / std::cos(centre.lat_deg * kDeg);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    const Geodetic g{centre.lat_deg + dlat * u(rng), centre.lon_deg + dlon * u(rng), h(rng)};
    const Eigen::Vector2d en = crs.kind == Crs::Kind::kLambert93
                                   ? Lambert93FromGeodetic(g.lat_deg, g.lon_deg)
                                   : UtmFromGeodetic(crs.utm_zone, crs.utm_north, g.lat_deg, g.lon_deg);
    c.source.emplace_back(en.x(), en.y(), g.height_m);
    c.geodetic.push_back(g);
  }
  return c;
}

void ExpectGridMatches(const Crs& crs, const Geodetic& origin, double half_extent_m, double h_min, double h_max) {
  const EnuFrame frame(origin);
  const double offset = 47.25;
  const Cloud cloud = RandomCloud(crs, origin, half_extent_m, h_min, h_max, 60000, 7);
  double checked = 0;
  const auto grid = EnuGrid::Build(frame, crs, cloud.source, offset, 4096, &checked);
  ASSERT_TRUE(grid.has_value()) << crs.ToString() << " checked error " << checked;
  std::printf("%s: cell %.0f m, checked error %.3g m\n", crs.ToString().c_str(), grid->cell_m(), checked);
  EXPECT_LE(checked, EnuGrid::kMaxErrorM);
  double worst_exact = 0, worst_closed = 0;
  for (std::size_t i = 0; i < cloud.source.size(); ++i) {
    const Eigen::Vector3d got = grid->Enu(cloud.source[i]);
    worst_exact = std::max(worst_exact, (got - EnuFromCrs(frame, crs, cloud.source[i], offset)).norm());
    const Geodetic& g = cloud.geodetic[i];
    const Eigen::Vector3d closed = EnuClosedForm(origin, EcefClosedForm(g.lat_deg, g.lon_deg, g.height_m + offset));
    worst_closed = std::max(worst_closed, (got - closed).norm());
  }
  EXPECT_LT(worst_exact, 1.5 * EnuGrid::kMaxErrorM) << crs.ToString();
  // The closed form stands on the forward projection alone (no inverse, no LocalCartesian).
  EXPECT_LT(worst_closed, 2.0 * EnuGrid::kMaxErrorM) << crs.ToString();
}

TEST(EnuGrid, Lambert93CityBlockWithinTheBound) {
  ExpectGridMatches(Crs::Parse("lambert93"), {48.8443, 2.4237, 35.0}, 200.0, -40.0, 400.0);
}

TEST(EnuGrid, UtmAtSeventyNorthFarFromTheMeridianAndHigh) {
  // 33N's central meridian is 15 E: at 17.8 E and 70 N the convergence changes fastest.
  ExpectGridMatches(Crs::Parse("utm:33N"), {70.0, 17.8, 10.0}, 200.0, -100.0, 3000.0);
}

TEST(EnuGrid, UtmSouthernHemisphere) {
  ExpectGridMatches(Crs::Parse("utm:56S"), {-33.87, 151.21, 20.0}, 200.0, 0.0, 250.0);
}

TEST(EnuGrid, SparseTenKilometreCloudFallsBackToTheExactConversion) {
  // 60,000 points over 10 km: cells coarse enough for them would be off by more than the bound.
  const Geodetic origin{48.8443, 2.4237, 35.0};
  const EnuFrame frame(origin);
  const Crs crs = Crs::Parse("lambert93");
  const Cloud cloud = RandomCloud(crs, origin, 5000.0, 0.0, 100.0, 60000, 13);
  double checked = 0;
  EXPECT_FALSE(EnuGrid::Build(frame, crs, cloud.source, 0.0, 4096, &checked).has_value());
  EXPECT_GT(checked, EnuGrid::kMaxErrorM);
  std::vector<Eigen::Vector3d> out;
  EnuFromCrs(frame, crs, cloud.source, 0.0, out);
  for (std::size_t i = 0; i < out.size(); i += 101) EXPECT_EQ(out[i], EnuFromCrs(frame, crs, cloud.source[i], 0.0));
}

TEST(EnuGrid, BatchConversionUsesItAndStaysWithinTheBound) {
  const Geodetic origin{48.8443, 2.4237, 35.0};
  const EnuFrame frame(origin);
  const Crs crs = Crs::Parse("lambert93");
  const Cloud cloud = RandomCloud(crs, origin, 100.0, 0.0, 60.0, 20000, 11);
  std::vector<Eigen::Vector3d> out;
  EnuFromCrs(frame, crs, cloud.source, 1.5, out);
  ASSERT_EQ(out.size(), cloud.source.size());
  std::vector<Eigen::Vector3d> in_place = cloud.source;
  EnuFromCrs(frame, crs, in_place, 1.5, in_place);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_LT((out[i] - EnuFromCrs(frame, crs, cloud.source[i], 1.5)).norm(), 1.5 * EnuGrid::kMaxErrorM);
    EXPECT_EQ(out[i], in_place[i]);
  }
}

TEST(EnuGrid, RefusesWhereTheExactConversionMustBeUsed) {
  const Geodetic origin{48.8443, 2.4237, 35.0};
  const EnuFrame frame(origin);
  const Crs lambert = Crs::Parse("lambert93");
  Cloud cloud = RandomCloud(lambert, origin, 100.0, 0.0, 60.0, 10000, 3);
  EXPECT_TRUE(EnuGrid::Build(frame, lambert, cloud.source, 0.0).has_value());
  // Other crs: exact (or already affine) conversions.
  for (const char* other : {"enu", "ecef", "wgs84"}) {
    EXPECT_FALSE(EnuGrid::Build(frame, Crs::Parse(other), cloud.source, 0.0).has_value()) << other;
  }
  // Too few points to pay for a grid.
  EXPECT_FALSE(EnuGrid::Build(frame, lambert, std::span(cloud.source).first(100), 0.0).has_value());
  // A non-finite offset or coordinate: the exact path names it.
  EXPECT_FALSE(EnuGrid::Build(frame, lambert, cloud.source, NAN).has_value());
  Cloud bad = cloud;
  bad.source[5000].y() = INFINITY;
  EXPECT_FALSE(EnuGrid::Build(frame, lambert, bad.source, 0.0).has_value());
  std::vector<Eigen::Vector3d> out;
  try {
    EnuFromCrs(frame, lambert, bad.source, 0.0, out);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point 5000"), std::string::npos) << e.what();
  }
  // Two clusters 200 km apart: a grid over the gap would hold more nodes than points.
  Cloud far = RandomCloud(lambert, {47.0, 2.4237, 35.0}, 100.0, 0.0, 60.0, 10000, 5);
  std::vector<Eigen::Vector3d> both = cloud.source;
  both.insert(both.end(), far.source.begin(), far.source.end());
  EXPECT_FALSE(EnuGrid::Build(frame, lambert, both, 0.0).has_value());
  EnuFromCrs(frame, lambert, both, 0.0, out);  // the exact path, bit for bit
  for (std::size_t i = 0; i < both.size(); i += 997) EXPECT_EQ(out[i], EnuFromCrs(frame, lambert, both[i], 0.0));
}

TEST(EnuGrid, HeightEntersExactly) {
  // Points stacked on one (easting, northing): their ENU lie on one line, the ellipsoid normal,
  // at the heights' distances (the grid's per-metre vector is that normal).
  const Geodetic origin{45.76, 4.84, 170.0};
  const EnuFrame frame(origin);
  const Crs crs = Crs::Parse("lambert93");
  Cloud cloud = RandomCloud(crs, origin, 100.0, 0.0, 100.0, 8000, 9);
  const Eigen::Vector3d base = cloud.source[17];
  for (double h : {-400.0, 0.0, 8848.0}) cloud.source.emplace_back(base.x(), base.y(), h);
  const auto grid = EnuGrid::Build(frame, crs, cloud.source, 0.0);
  ASSERT_TRUE(grid.has_value());
  const Eigen::Vector3d low = grid->Enu({base.x(), base.y(), -400.0});
  const Eigen::Vector3d high = grid->Enu({base.x(), base.y(), 8848.0});
  EXPECT_NEAR((high - low).norm(), 9248.0, 1e-6);
  const Eigen::Vector3d exact_low = EnuFromCrs(frame, crs, {base.x(), base.y(), -400.0}, 0.0);
  const Eigen::Vector3d exact_high = EnuFromCrs(frame, crs, {base.x(), base.y(), 8848.0}, 0.0);
  EXPECT_LT((low - exact_low).norm(), 1.5 * EnuGrid::kMaxErrorM);
  EXPECT_LT((high - exact_high).norm(), 1.5 * EnuGrid::kMaxErrorM);
}

}  // namespace
}  // namespace skydome
