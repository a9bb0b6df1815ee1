// Sources into the ENU frame. The Berlin CityGML's origin is computed here with GeographicLib's
// UTMUPS directly (not through skydome's geodesy); distances are checked against the UTM grid
// distance over the point scale factor GeographicLib reports.
#include <gtest/gtest.h>

#include <GeographicLib/UTMUPS.hpp>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>

#include "las_test_bytes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/las_writer.hpp"
#include "skydome/lidar/source_to_enu.hpp"

namespace skydome {
namespace {

const std::string kBerlin = std::string(SKYDOME_SHARED_DATA_DIR) + "/citygml/berlin_open_data_sample_data.citygml";
// The envelope of the file (gml:boundedBy), read from its text.
const Eigen::Vector3d kBerlinLow(390477.994899531, 5819214.18602785, 27.5200004577637);
const Eigen::Vector3d kBerlinHigh(390703.083850149, 5819552.649, 64.2225904352854);

Geodetic BerlinCentre(double height_m) {
  const Eigen::Vector3d c = 0.5 * (kBerlinLow + kBerlinHigh);
  double lat = 0, lon = 0;
  GeographicLib::UTMUPS::Reverse(33, true, c.x(), c.y(), lat, lon);
  return {lat, lon, height_m};
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SourceToEnu, CrsFromEpsgCodes) {
  EXPECT_EQ(CrsFromEpsg(4978)->kind, Crs::Kind::kEcef);
  EXPECT_EQ(CrsFromEpsg(4326)->kind, Crs::Kind::kWgs84);
  EXPECT_EQ(CrsFromEpsg(4979)->kind, Crs::Kind::kWgs84);
  EXPECT_EQ(CrsFromEpsg(2154)->kind, Crs::Kind::kLambert93);
  EXPECT_EQ(CrsFromEpsg(25833)->ToString(), "utm:33N");
  EXPECT_EQ(CrsFromEpsg(32631)->ToString(), "utm:31N");
  EXPECT_EQ(CrsFromEpsg(32760)->ToString(), "utm:60S");
  EXPECT_EQ(CrsFromEpsg(32701)->ToString(), "utm:1S");
  EXPECT_FALSE(CrsFromEpsg(2180).has_value());  // Poland CS92: not a contract crs
  EXPECT_FALSE(CrsFromEpsg(0).has_value());
  EXPECT_FALSE(CrsFromEpsg(32661).has_value());
}

TEST(SourceToEnu, BerlinCityGmlLandsAtTheOrigin) {
  const EnuFrame frame(BerlinCentre(40.0));
  std::vector<std::string> warnings;
  const double height_offset_m = 40.0;  // DHHN heights + ~40 m geoid: about ellipsoidal
  const TriangleMesh m = LoadMeshEnu(kBerlin, Crs::Parse("utm:33N"), height_offset_m, frame, &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo, sum = Eigen::Vector3d::Zero();
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
    sum += v;
  }
  const Eigen::Vector3d centroid = sum / static_cast<double>(m.vertices.size());
  EXPECT_LT(centroid.norm(), 1000.0);
  // The envelope's centre is the origin: its ENU box is about centred (grid convergence in zone
  // 33 at 13.3 E is ~1.4 deg, which tilts the box a little: allow 5 m).
  EXPECT_NEAR(lo.x() + hi.x(), 0.0, 5.0);
  EXPECT_NEAR(lo.y() + hi.y(), 0.0, 5.0);
  // Heights: the file's z plus the offset minus the origin's height, less the Earth's drop over
  // < 250 m (< 5 mm).
  EXPECT_NEAR(lo.z(), kBerlinLow.z() + height_offset_m - 40.0, 0.05);
  EXPECT_NEAR(hi.z(), kBerlinHigh.z() + height_offset_m - 40.0, 0.05);
}

TEST(SourceToEnu, DistancesAgreeWithTheUtmScaleFactor) {
  // Two points ~400 m apart: ENU horizontal distance = grid distance / k (GeographicLib's point
  // scale), to the flattening of the tangent plane (a few mm).
  const EnuFrame frame(BerlinCentre(0.0));
  const Crs utm = Crs::Parse("utm:33N");
  const Eigen::Vector3d a(kBerlinLow.x(), kBerlinLow.y(), 0.0), b(kBerlinHigh.x(), kBerlinHigh.y(), 0.0);
  std::vector<Eigen::Vector3d> xyz = {a, b};
  ConvertToEnu("two points", xyz, utm, 0.0, frame, 0, nullptr);
  double lat = 0, lon = 0, gamma = 0, k = 0;
  int zone = 0;
  bool north = true;
  const Eigen::Vector3d mid = 0.5 * (a + b);
  GeographicLib::UTMUPS::Reverse(33, true, mid.x(), mid.y(), lat, lon, gamma, k);
  (void)zone;
  (void)north;
  const double grid_m = (b - a).head<2>().norm();
  EXPECT_NEAR((xyz[1] - xyz[0]).head<2>().norm(), grid_m / k, 0.01);
}

TEST(SourceToEnu, WrongCrsNamesTheLikelyOne) {
  const EnuFrame frame(BerlinCentre(40.0));
  const std::string msg = ErrorOf([&] { LoadMeshEnu(kBerlin, Crs::Parse("lambert93"), 0.0, frame); });
  EXPECT_NE(msg.find("berlin_open_data_sample_data.citygml"), std::string::npos) << msg;
  EXPECT_NE(msg.find(" km from the origin"), std::string::npos) << msg;
  EXPECT_NE(msg.find("probably are in crs 'utm:33N'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("EPSG:25833"), std::string::npos) << msg;
  // A neighbouring UTM zone is wrong by hundreds of km, and the message still points at 33N.
  const std::string msg32 = ErrorOf([&] { LoadMeshEnu(kBerlin, Crs::Parse("utm:32N"), 0.0, frame); });
  EXPECT_NE(msg32.find("probably are in crs 'utm:33N'"), std::string::npos) << msg32;
  std::cout << msg << "\n";
}

TEST(SourceToEnu, LambertNumbersAreRecognised) {
  // Lambert-93 numbers of a point in Paris given as utm:31N: the error suggests lambert93.
  const Geodetic paris{48.8443, 2.4237, 35.0};
  const EnuFrame frame(paris);
  const Eigen::Vector2d en = Lambert93FromGeodetic(paris.lat_deg, paris.lon_deg);
  std::vector<Eigen::Vector3d> xyz = {{en.x() - 10, en.y() - 10, 30}, {en.x() + 10, en.y() + 10, 40}};
  const std::string msg = ErrorOf([&] { ConvertToEnu("scan", xyz, Crs::Parse("utm:31N"), 0.0, frame, 0, nullptr); });
  EXPECT_NE(msg.find("probably are in crs 'lambert93'"), std::string::npos) << msg;
  // And with lambert93 it lands.
  ConvertToEnu("scan", xyz, Crs::Parse("lambert93"), 0.0, frame, 0, nullptr);
  EXPECT_LT(((xyz[0] + xyz[1]) / 2).head<2>().norm(), 0.5);
}

TEST(SourceToEnu, CoordinatesOutsideTheDomainSuggestToo) {
  // UTM numbers given as wgs84 (latitude 5.8e6 degrees) are outside the domain.
  const EnuFrame frame(BerlinCentre(40.0));
  std::vector<Eigen::Vector3d> xyz = {{390500.0, 5819300.0, 40.0}};
  const std::string msg = ErrorOf([&] { ConvertToEnu("pts", xyz, Crs::Parse("wgs84"), 0.0, frame, 0, nullptr); });
  EXPECT_NE(msg.find("outside the crs's domain"), std::string::npos) << msg;
  EXPECT_NE(msg.find("utm:33N"), std::string::npos) << msg;
}

PointCloud LocalCloud() {
  PointCloud c;
  c.xyz = {{-10.0, 5.0, 1.0}, {20.0, -5.0, 3.0}, {0.5, 0.25, -2.0}};
  c.las_class = {2, 6, 5};
  return c;
}

TEST(SourceToEnu, EnuLasWithHeightOffsetAndWarning) {
  const EnuFrame frame(Geodetic{48.8443, 2.4237, 35.0});
  const std::string path = las_test::TempPath("enu_source.las");
  LasWriteOptions o;
  o.wkt = R"(GEOCCS["WGS 84",DATUM["WGS_1984"],AUTHORITY["EPSG","4978"]])";  // a file that claims ECEF
  WriteLas(path, LocalCloud(), o);
  std::vector<std::string> warnings;
  const PointCloud c = LoadPointCloudEnu(path, Crs::Parse("enu"), 2.5, frame, &warnings);
  ASSERT_EQ(c.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d expected = LocalCloud().xyz[i] + Eigen::Vector3d(0, 0, 2.5);
    EXPECT_LT((c.xyz[i] - expected).norm(), 1e-3) << i;  // 1 mm LAS quantisation
  }
  EXPECT_EQ(c.las_class[1], 6);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("EPSG:4978 (ecef)"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("'enu'"), std::string::npos) << warnings[0];
}

TEST(SourceToEnu, WarsawAsEnuIsFarAndSaysSo) {
  // Poland CS92 numbers (x ~6.4e5, y ~4.9e5): as enu they are ~800 km out.
  const EnuFrame frame(Geodetic{52.23, 21.01, 100.0});
  const std::string path = std::string(SKYDOME_SHARED_DATA_DIR) + "/las/warsaw_small.las";
  const std::string msg = ErrorOf([&] { LoadPointCloudEnu(path, Crs::Parse("enu"), 0.0, frame); });
  EXPECT_NE(msg.find("warsaw_small.las"), std::string::npos) << msg;
  EXPECT_NE(msg.find("km from the origin"), std::string::npos) << msg;
  std::cout << msg << "\n";
}

TEST(SourceToEnu, NormalsFollowTheConversion) {
  const std::string path = las_test::WriteFile("normals.ply",
                                               "ply\nformat ascii 1.0\nelement vertex 2\n"
                                               "property double x\nproperty double y\nproperty double z\n"
                                               "property float nx\nproperty float ny\nproperty float nz\nend_header\n"
                                               "390500 5819300 40 0 0 1\n390600 5819400 40 1 0 0\n");
  const EnuFrame frame(BerlinCentre(0.0));
  const PointCloud c = LoadPointCloudEnu(path, Crs::Parse("utm:33N"), 0.0, frame);
  ASSERT_EQ(c.normals.size(), 2u);
  EXPECT_NEAR(c.normals[0].z(), 1.0, 1e-6);
  // Grid east is rotated from true east by the meridian convergence. GeographicLib's gamma is the
  // bearing of grid north clockwise from true north, so grid east lies at -gamma counter-clockwise.
  double lat = 0, lon = 0, gamma_deg = 0, k = 0;
  GeographicLib::UTMUPS::Reverse(33, true, 390600, 5819400, lat, lon, gamma_deg, k);
  const double angle_deg = std::atan2(c.normals[1].y(), c.normals[1].x()) * 180.0 / M_PI;
  EXPECT_NEAR(angle_deg, -gamma_deg, 0.01);
  EXPECT_NEAR(c.normals[1].norm(), 1.0, 1e-6);
}

TEST(SourceToEnu, BadHeightOffset) {
  const EnuFrame frame(Geodetic{48.0, 2.0, 0.0});
  std::vector<Eigen::Vector3d> xyz = {{0, 0, 0}};
  EXPECT_THROW(ConvertToEnu("x", xyz, Crs::Parse("enu"), std::nan(""), frame, 0, nullptr), InputError);
}

}  // namespace
}  // namespace skydome
