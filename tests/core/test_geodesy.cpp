// Geodesy checked against published control values (EPSG Guidance Note 7-2, IGN NTG_71, the
// GeographicLib GeoConvert documentation) and against closed forms written here, independent of
// GeographicLib: geodetic->ECEF, ENU rotation, Snyder's LCC, IGN's LCC with its published
// Lambert-93 constants, and Krüger's series for UTM.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/core/geodesy.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kWgs84A = 6378137.0;
constexpr double kWgs84F = 1.0 / 298.257223563;
constexpr double kUsSurveyFoot_m = 1200.0 / 3937.0;

double Dms(double d, double m, double s) { return d + m / 60.0 + s / 3600.0; }

// --- Closed forms (EPSG 7-2 method 9602 and 9836) ---------------------------------------------
Eigen::Vector3d EcefClosedForm(double lat_deg, double lon_deg, double h) {
  const double e2 = kWgs84F * (2 - kWgs84F);
  const double phi = lat_deg * kDeg, lam = lon_deg * kDeg;
  const double nu = kWgs84A / std::sqrt(1 - e2 * std::sin(phi) * std::sin(phi));
  return {(nu + h) * std::cos(phi) * std::cos(lam), (nu + h) * std::cos(phi) * std::sin(lam),
          ((1 - e2) * nu + h) * std::sin(phi)};
}

Eigen::Vector3d EnuClosedForm(const Geodetic& o, const Eigen::Vector3d& ecef) {
  const Eigen::Vector3d d = ecef - EcefClosedForm(o.lat_deg, o.lon_deg, o.height_m);
  const double sp = std::sin(o.lat_deg * kDeg), cp = std::cos(o.lat_deg * kDeg);
  const double sl = std::sin(o.lon_deg * kDeg), cl = std::cos(o.lon_deg * kDeg);
  return {-sl * d.x() + cl * d.y(), -sp * cl * d.x() - sp * sl * d.y() + cp * d.z(),
          cp * cl * d.x() + cp * sl * d.y() + sp * d.z()};
}

// --- Snyder, Map Projections: A Working Manual, eq. 15-7..15-10, 14-15 ------------------------
struct SnyderLcc {
  double a, e, n, F, rho0, lon0, fe, fn;
  double T(double phi) const {
    const double es = e * std::sin(phi);
    return std::tan(kPi / 4 - phi / 2) / std::pow((1 - es) / (1 + es), e / 2);
  }
  static double M(double phi, double e) {
    return std::cos(phi) / std::sqrt(1 - e * e * std::sin(phi) * std::sin(phi));
  }
  SnyderLcc(double a_m, double inv_f, double lat1, double lat2, double lat0, double lon0_deg,
            double fe_m, double fn_m)
      : a(a_m), lon0(lon0_deg * kDeg), fe(fe_m), fn(fn_m) {
    const double f = 1 / inv_f;
    e = std::sqrt(f * (2 - f));
    const double p1 = lat1 * kDeg, p2 = lat2 * kDeg;
    n = (std::log(M(p1, e)) - std::log(M(p2, e))) / (std::log(T(p1)) - std::log(T(p2)));
    F = M(p1, e) / (n * std::pow(T(p1), n));
    rho0 = a * F * std::pow(T(lat0 * kDeg), n);
  }
  Eigen::Vector2d Forward(double lat_deg, double lon_deg) const {
    const double rho = a * F * std::pow(T(lat_deg * kDeg), n);
    const double theta = n * (lon_deg * kDeg - lon0);
    return {fe + rho * std::sin(theta), fn + rho0 - rho * std::cos(theta)};
  }
};

// --- IGN NTG_71 ALG0001 (isometric latitude) and ALG0003 (geographic -> Lambert) ---------------
double IsometricLatitude(double phi, double e) {
  const double es = e * std::sin(phi);
  return std::log(std::tan(kPi / 4 + phi / 2) * std::pow((1 - es) / (1 + es), e / 2));
}

Eigen::Vector2d IgnAlg0003(double e, double n, double c, double lambda_c, double xs, double ys,
                           double lambda, double phi) {
  const double r = c * std::exp(-n * IsometricLatitude(phi, e));
  const double gamma = n * (lambda - lambda_c);
  return {xs + r * std::sin(gamma), ys - r * std::cos(gamma)};
}

// IGN's published constants of Lambert-93 (GRS80).
constexpr double kL93N = 0.7256077650;
constexpr double kL93C = 11754255.426;
constexpr double kL93Xs = 700000.0;
constexpr double kL93Ys = 12655612.050;

double Grs80E() {
  const double f = 1 / 298.257222101;
  return std::sqrt(f * (2 - f));
}

// --- Krüger's series for the transverse Mercator (to n^4), UTM k0 = 0.9996 ---------------------
Eigen::Vector2d UtmKruger(int zone, bool north, double lat_deg, double lon_deg) {
  const double f = kWgs84F, n = f / (2 - f), n2 = n * n, n3 = n2 * n, n4 = n3 * n;
  const double A = kWgs84A / (1 + n) * (1 + n2 / 4 + n4 / 64);
  const double alpha[4] = {n / 2 - 2 * n2 / 3 + 5 * n3 / 16 + 41 * n4 / 180,
                           13 * n2 / 48 - 3 * n3 / 5 + 557 * n4 / 1440,
                           61 * n3 / 240 - 103 * n4 / 140, 49561 * n4 / 161280};
  const double phi = lat_deg * kDeg;
  const double dlam = (lon_deg - (zone * 6 - 183)) * kDeg;
  const double k = 2 * std::sqrt(n) / (1 + n);
  const double t = std::sinh(std::atanh(std::sin(phi)) - k * std::atanh(k * std::sin(phi)));
  const double xi = std::atan2(t, std::cos(dlam));
  const double eta = std::atanh(std::sin(dlam) / std::sqrt(1 + t * t));
  double e_sum = eta, n_sum = xi;
  for (int j = 1; j <= 4; ++j) {
    e_sum += alpha[j - 1] * std::cos(2 * j * xi) * std::sinh(2 * j * eta);
    n_sum += alpha[j - 1] * std::sin(2 * j * xi) * std::cosh(2 * j * eta);
  }
  const double k0 = 0.9996;
  return {500000 + k0 * A * e_sum, (north ? 0.0 : 10000000.0) + k0 * A * n_sum};
}

// ------------------------------------------------------------------------------------------------

TEST(Ecef, MatchesEpsgGuidanceNoteExample) {
  // EPSG GN 7-2, method 9602: 53°48'33.820"N 2°07'46.380"E 73.0 m (WGS84) -> X, Y, Z. The
  // angles are given to 0.001" (1.5 cm), hence the tolerance.
  const Eigen::Vector3d x = EcefFromGeodetic({Dms(53, 48, 33.820), Dms(2, 7, 46.380), 73.0});
  EXPECT_NEAR(x.x(), 3771793.968, 0.02);
  EXPECT_NEAR(x.y(), 140253.342, 0.02);
  EXPECT_NEAR(x.z(), 5124304.349, 0.02);
}

TEST(Ecef, MatchesClosedFormEverywhere) {
  for (double lat : {-90.0, -60.0, -1e-9, 0.0, 33.3, 48.8443, 78.2, 90.0}) {
    for (double lon : {-180.0, -105.1786, 0.0, 2.4237, 179.99}) {
      for (double h : {-100.0, 0.0, 35.0, 8848.0}) {
        const Eigen::Vector3d got = EcefFromGeodetic({lat, lon, h});
        EXPECT_LT((got - EcefClosedForm(lat, lon, h)).norm(), 1e-6) << lat << " " << lon;
        const Geodetic back = GeodeticFromEcef(got);
        EXPECT_NEAR(back.lat_deg, lat, 1e-11);
        EXPECT_NEAR(back.height_m, h, 1e-6);
      }
    }
  }
}

TEST(Enu, MatchesEpsgTopocentricExample) {
  // EPSG GN 7-2, method 9836: origin Xo, Yo, Zo = 3652755.3058, 319574.6799, 5201547.3536 m
  // (55 N 5 E 200 m, method 9837); point X, Y, Z below -> U, V, W.
  const Eigen::Vector3d origin_ecef = EcefFromGeodetic({55.0, 5.0, 200.0});
  EXPECT_NEAR(origin_ecef.x(), 3652755.3058, 1e-3);
  EXPECT_NEAR(origin_ecef.y(), 319574.6799, 1e-3);
  EXPECT_NEAR(origin_ecef.z(), 5201547.3536, 1e-3);
  const EnuFrame frame({55.0, 5.0, 200.0});
  const Eigen::Vector3d enu = frame.EnuFromEcef({3771793.968, 140253.342, 5124304.349});
  EXPECT_NEAR(enu.x(), -189013.869, 1e-3);
  EXPECT_NEAR(enu.y(), -128642.040, 1e-3);
  EXPECT_NEAR(enu.z(), -4220.171, 1e-3);
  const Eigen::Vector3d ecef = frame.EcefFromEnu(enu);
  EXPECT_NEAR(ecef.x(), 3771793.968, 1e-6);
  EXPECT_NEAR(ecef.z(), 5124304.349, 1e-6);
}

TEST(Enu, MatchesClosedFormRotationNearParis) {
  const Geodetic origin{48.8443, 2.4237, 35.0};
  const EnuFrame frame(origin);
  for (const Geodetic& g : {Geodetic{48.8443, 2.4237, 35.0}, Geodetic{48.85, 2.43, 60.0},
                            Geodetic{48.80, 2.35, -20.0}, Geodetic{49.5, 3.5, 1000.0}}) {
    const Eigen::Vector3d want =
        EnuClosedForm(origin, EcefClosedForm(g.lat_deg, g.lon_deg, g.height_m));
    EXPECT_LT((frame.EnuFromGeodetic(g) - want).norm(), 1e-6);
    const Geodetic back = frame.GeodeticFromEnu(want);
    EXPECT_NEAR(back.lat_deg, g.lat_deg, 1e-11);
    EXPECT_NEAR(back.lon_deg, g.lon_deg, 1e-11);
    EXPECT_NEAR(back.height_m, g.height_m, 1e-6);
  }
  EXPECT_LT(frame.EnuFromGeodetic(origin).norm(), 1e-9);
  // 1 km north along the meridian is ~1 km of ENU y (meridian radius ~6.37e6 m at 48.8 N).
  const Eigen::Vector3d north = frame.EnuFromGeodetic({48.8443 + 0.009, 2.4237, 35.0});
  EXPECT_NEAR(north.y(), 1000.6, 1.0);
  EXPECT_NEAR(north.x(), 0.0, 1e-6);
}

TEST(Enu, CopiesAreIndependentAndEqual) {
  EnuFrame a({10, 20, 30});
  EnuFrame b({-10, -20, 0});
  b = a;
  const EnuFrame c(a);
  const Eigen::Vector3d p = c.EnuFromGeodetic({10.01, 20.01, 5});
  EXPECT_LT((b.EnuFromGeodetic({10.01, 20.01, 5}) - p).norm(), 1e-12);
  EXPECT_EQ(c.origin().lat_deg, 10);
}

TEST(Enu, RejectsBadOrigins) {
  EXPECT_THROW(EnuFrame({95.0, 0.0, 0.0}), InputError);
  EXPECT_THROW(EnuFrame({-90.5, 0.0, 0.0}), InputError);
  EXPECT_THROW(EnuFrame({0.0, 181.0, 0.0}), InputError);
  EXPECT_THROW(EnuFrame({std::nan(""), 0.0, 0.0}), InputError);
  EXPECT_THROW(EnuFrame({0.0, 0.0, INFINITY}), InputError);
  const EnuFrame frame({48, 2, 0});
  EXPECT_THROW(frame.EnuFromGeodetic({91, 2, 0}), InputError);
  EXPECT_THROW(frame.EnuFromEcef({NAN, 0, 0}), InputError);
}

TEST(Lcc, SnyderFormulasReproduceEpsgTexasExample) {
  // EPSG GN 7-2, method 9802: NAD27 / Texas South Central, Clarke 1866 (a = 6378206.4 m,
  // b = 6356583.8 m); 28°30'N 96°W -> E 2963503.91 ftUS, N 254759.80 ftUS. This validates the
  // closed form used as the independent reference below.
  const double a = 6378206.4, b = 6356583.8;
  const double fe = 2000000.0 * kUsSurveyFoot_m;
  const SnyderLcc snyder(a, a / (a - b), Dms(28, 23, 0), Dms(30, 17, 0), Dms(27, 50, 0), -99.0, fe,
                         0.0);
  const Eigen::Vector2d en = snyder.Forward(28.5, -96.0) / kUsSurveyFoot_m;
  EXPECT_NEAR(en.x(), 2963503.91, 0.01);
  EXPECT_NEAR(en.y(), 254759.80, 0.01);
}

TEST(Lcc, LibraryReproducesEpsgTexasExample) {
  const double a = 6378206.4, b = 6356583.8;
  const LambertConic2SP texas{a,
                              a / (a - b),
                              Dms(28, 23, 0),
                              Dms(30, 17, 0),
                              Dms(27, 50, 0),
                              -99.0,
                              2000000.0 * kUsSurveyFoot_m,
                              0.0};
  const Eigen::Vector2d en = LccFromGeodetic(texas, 28.5, -96.0) / kUsSurveyFoot_m;
  EXPECT_NEAR(en.x(), 2963503.91, 0.01);
  EXPECT_NEAR(en.y(), 254759.80, 0.01);
  const Eigen::Vector2d ll =
      GeodeticFromLcc(texas, 2963503.91 * kUsSurveyFoot_m, 254759.80 * kUsSurveyFoot_m);
  EXPECT_NEAR(ll.x(), 28.5, 1e-7);  // 0.01 ft is ~3e-8 deg
  EXPECT_NEAR(ll.y(), -96.0, 1e-7);
}

TEST(Lambert93, IgnAlgorithmReproducesItsPublishedTestCase) {
  // NTG_71 ALG0003 test data (a Lambert I-like projection on Clarke 1880 IGN):
  // -> X = 1029705.0818 m, Y = 272723.8510 m.
  const Eigen::Vector2d xy = IgnAlg0003(0.0824832568, 0.760405966, 11603796.9767, 0.04079234433,
                                        600000.0, 5657616.674, 0.145512099, 0.872664626);
  EXPECT_NEAR(xy.x(), 1029705.0818, 1e-3);
  EXPECT_NEAR(xy.y(), 272723.8510, 1e-3);
}

TEST(Lambert93, MatchesSnyderAndIgnConstantsAcrossFrance) {
  const SnyderLcc snyder(6378137.0, 298.257222101, 44, 49, 46.5, 3, 700000, 6600000);
  for (double lat = 41.0; lat <= 51.5; lat += 0.75) {
    for (double lon = -5.5; lon <= 10.0; lon += 1.25) {
      const Eigen::Vector2d got = Lambert93FromGeodetic(lat, lon);
      EXPECT_LT((got - snyder.Forward(lat, lon)).norm(), 1e-3) << lat << " " << lon;
      // IGN's constants are published to 1 mm (c) and 1e-10 (n); they agree to ~0.2 mm.
      const Eigen::Vector2d ign =
          IgnAlg0003(Grs80E(), kL93N, kL93C, 3 * kDeg, kL93Xs, kL93Ys, lon * kDeg, lat * kDeg);
      EXPECT_LT((got - ign).norm(), 1e-3) << lat << " " << lon;
      const Eigen::Vector2d back = GeodeticFromLambert93(got.x(), got.y());
      EXPECT_NEAR(back.x(), lat, 1e-10);
      EXPECT_NEAR(back.y(), lon, 1e-10);
    }
  }
}

TEST(Lambert93, FalseOriginAndRealMagnitudes) {
  const Eigen::Vector2d origin = Lambert93FromGeodetic(46.5, 3.0);
  EXPECT_NEAR(origin.x(), 700000.0, 1e-6);
  EXPECT_NEAR(origin.y(), 6600000.0, 1e-6);
  // Paris, east (the contract's example origin): easting ~6.6e5, northing ~6.86e6.
  const Eigen::Vector2d paris = Lambert93FromGeodetic(48.8443, 2.4237);
  const SnyderLcc snyder(6378137.0, 298.257222101, 44, 49, 46.5, 3, 700000, 6600000);
  EXPECT_LT((paris - snyder.Forward(48.8443, 2.4237)).norm(), 1e-3);
  EXPECT_GT(paris.x(), 6.5e5);
  EXPECT_LT(paris.x(), 6.6e5);
  EXPECT_GT(paris.y(), 6.85e6);
  EXPECT_LT(paris.y(), 6.87e6);
  EXPECT_THROW(Lambert93FromGeodetic(90.5, 3), InputError);
  EXPECT_THROW(GeodeticFromLambert93(NAN, 6.8e6), InputError);
}

TEST(Lambert93, SourceCoordinatesLandInEnuAtMillimetreLevel) {
  // A Lambert-93 point cloud near the origin: EnuFromCrs agrees with the closed forms
  // (IGN inverse not needed: forward the geodetic point with Snyder, then compare ENU).
  const Geodetic origin{48.8443, 2.4237, 35.0};
  const EnuFrame frame(origin);
  const SnyderLcc snyder(6378137.0, 298.257222101, 44, 49, 46.5, 3, 700000, 6600000);
  const Geodetic p{48.8451, 2.4249, 41.5};
  const Eigen::Vector2d en = snyder.Forward(p.lat_deg, p.lon_deg);
  const Eigen::Vector3d want =
      EnuClosedForm(origin, EcefClosedForm(p.lat_deg, p.lon_deg, 41.5 + 2.0));
  const Eigen::Vector3d got =
      EnuFromCrs(frame, Crs::Parse("lambert93"), {en.x(), en.y(), 41.5}, 2.0);
  EXPECT_LT((got - want).norm(), 1e-3);
}

TEST(Utm, MatchesGeoConvertDocumentationExample) {
  // GeographicLib GeoConvert(1): 33.3 N 44.4 E is "38N 444140.54 3684706.36".
  const Eigen::Vector2d en = UtmFromGeodetic(38, true, 33.3, 44.4);
  EXPECT_NEAR(en.x(), 444140.54, 0.006);
  EXPECT_NEAR(en.y(), 3684706.36, 0.006);
  const Eigen::Vector2d ll = GeodeticFromUtm(38, true, 444140.54, 3684706.36);
  EXPECT_NEAR(ll.x(), 33.3, 1e-7);
  EXPECT_NEAR(ll.y(), 44.4, 1e-7);
}

TEST(Utm, MatchesKrugerSeriesInBothHemispheres) {
  struct Case {
    int zone;
    bool north;
    double lat, lon;
  };
  for (const Case& c :
       {Case{31, true, 48.8443, 2.4237}, Case{33, true, 60.0, 12.0},
        Case{13, true, 39.742476, -105.1786}, Case{56, false, -33.8688, 151.2093},
        Case{19, false, -54.8, -68.3}, Case{1, true, 0.5, -179.5}, Case{60, false, -0.5, 179.5}}) {
    const Eigen::Vector2d got = UtmFromGeodetic(c.zone, c.north, c.lat, c.lon);
    EXPECT_LT((got - UtmKruger(c.zone, c.north, c.lat, c.lon)).norm(), 1e-3) << c.lat;
  }
}

TEST(Utm, ZoneAndHemisphereLogic) {
  const Crs paris = UtmCrsFor(48.8443, 2.4237);
  EXPECT_EQ(paris.utm_zone, 31);
  EXPECT_TRUE(paris.utm_north);
  EXPECT_EQ(UtmCrsFor(60.4, 5.3).utm_zone, 32);   // Norway exception (would be 31)
  EXPECT_EQ(UtmCrsFor(78.2, 15.6).utm_zone, 33);  // Svalbard exception
  EXPECT_EQ(UtmCrsFor(-33.87, 151.21).ToString(), "utm:56S");
  EXPECT_EQ(UtmCrsFor(0.0, -180.0).utm_zone, 1);
  EXPECT_EQ(UtmCrsFor(0.0, 179.99).utm_zone, 60);
  EXPECT_THROW(UtmCrsFor(85.0, 0.0), InputError);
  // The same point written in the southern convention is 10000 km further north.
  const Eigen::Vector2d n = UtmFromGeodetic(31, true, -0.1, 3.0);
  const Eigen::Vector2d s = UtmFromGeodetic(31, false, -0.1, 3.0);
  EXPECT_NEAR(s.y() - n.y(), 10000000.0, 1e-6);
  const Eigen::Vector2d ll = GeodeticFromUtm(31, false, s.x(), s.y());
  EXPECT_NEAR(ll.x(), -0.1, 1e-10);
  EXPECT_THROW(UtmFromGeodetic(0, true, 10, 10), InputError);
  EXPECT_THROW(UtmFromGeodetic(61, true, 10, 10), InputError);
  EXPECT_THROW(GeodeticFromUtm(31, true, NAN, 5e6), InputError);
  EXPECT_THROW(GeodeticFromUtm(31, true, 5e6, 5e6), InputError);  // easting out of range
}

TEST(Crs, ParsesTheContractForms) {
  EXPECT_EQ(Crs::Parse("enu").kind, Crs::Kind::kEnu);
  EXPECT_EQ(Crs::Parse("ECEF").kind, Crs::Kind::kEcef);
  EXPECT_EQ(Crs::Parse("wgs84").kind, Crs::Kind::kWgs84);
  EXPECT_EQ(Crs::Parse("lambert93").kind, Crs::Kind::kLambert93);
  const Crs utm = Crs::Parse("utm:33N");
  EXPECT_EQ(utm.kind, Crs::Kind::kUtm);
  EXPECT_EQ(utm.utm_zone, 33);
  EXPECT_TRUE(utm.utm_north);
  const Crs south = Crs::Parse("utm:7s");
  EXPECT_EQ(south.utm_zone, 7);
  EXPECT_FALSE(south.utm_north);
  EXPECT_EQ(south.ToString(), "utm:7S");
  for (const char* s : {"enu", "ecef", "wgs84", "lambert93", "utm:60S", "utm:1N"}) {
    EXPECT_EQ(Crs::Parse(Crs::Parse(s).ToString()).ToString(), Crs::Parse(s).ToString());
  }
}

TEST(Crs, RejectsBadFormsNamingTheText) {
  for (const char* s : {"", "utm", "utm:", "utm:0N", "utm:61N", "utm:33", "utm:33X", "utm:N",
                        "utm:123N", "lambert2", "epsg:2154"}) {
    try {
      Crs::Parse(s);
      ADD_FAILURE() << "accepted '" << s << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + s + "'"), std::string::npos);
    }
  }
}

TEST(EnuFromCrs, EveryKindWithHeightOffset) {
  const Geodetic origin{48.8443, 2.4237, 35.0};
  const EnuFrame frame(origin);
  const Geodetic p{48.8460, 2.4210, 52.0};
  const double offset = 43.2;  // e.g. geoid undulation, orthometric -> ellipsoidal
  const Eigen::Vector3d want =
      EnuClosedForm(origin, EcefClosedForm(p.lat_deg, p.lon_deg, p.height_m + offset));

  const Eigen::Vector3d wgs =
      EnuFromCrs(frame, Crs::Parse("wgs84"), {p.lon_deg, p.lat_deg, p.height_m}, offset);
  EXPECT_LT((wgs - want).norm(), 1e-6);

  const Eigen::Vector3d ecef = EcefClosedForm(p.lat_deg, p.lon_deg, p.height_m);
  EXPECT_LT((EnuFromCrs(frame, Crs::Parse("ecef"), ecef, offset) - want).norm(), 1e-6);

  const Eigen::Vector2d utm = UtmKruger(31, true, p.lat_deg, p.lon_deg);
  EXPECT_LT(
      (EnuFromCrs(frame, Crs::Parse("utm:31N"), {utm.x(), utm.y(), p.height_m}, offset) - want)
          .norm(),
      2e-3);

  const Eigen::Vector3d enu(12.0, -4.0, 2.5);
  EXPECT_LT((EnuFromCrs(frame, Crs::Parse("enu"), enu, offset) -
             Eigen::Vector3d(12.0, -4.0, 2.5 + offset))
                .norm(),
            1e-12);

  std::vector<Eigen::Vector3d> in = {{p.lon_deg, p.lat_deg, p.height_m}, {2.4237, 48.8443, 35.0}};
  std::vector<Eigen::Vector3d> out;
  EnuFromCrs(frame, Crs::Parse("wgs84"), in, 0.0, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_LT(out[1].norm(), 1e-6);
}

TEST(EnuFromCrs, RejectsNonFiniteAndOutOfDomain) {
  const EnuFrame frame({48.8443, 2.4237, 35.0});
  EXPECT_THROW(EnuFromCrs(frame, Crs::Parse("lambert93"), {NAN, 6.86e6, 0}, 0), InputError);
  EXPECT_THROW(EnuFromCrs(frame, Crs::Parse("enu"), {1, 2, 3}, INFINITY), InputError);
  EXPECT_THROW(EnuFromCrs(frame, Crs::Parse("wgs84"), {2.4, 95.0, 0}, 0), InputError);
  EXPECT_THROW(EnuFromCrs(frame, Crs::Parse("wgs84"), {200.0, 48.0, 0}, 0), InputError);
  Crs bad;
  bad.kind = Crs::Kind::kUtm;
  bad.utm_zone = 0;
  EXPECT_THROW(EnuFromCrs(frame, bad, {450000, 5400000, 0}, 0), InputError);
  std::vector<Eigen::Vector3d> in = {{2.4, 48.8, 0}, {2.4, -91.0, 0}};
  std::vector<Eigen::Vector3d> out;
  try {
    EnuFromCrs(frame, Crs::Parse("wgs84"), in, 0.0, out);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point 1"), std::string::npos);
  }
}

}  // namespace
}  // namespace skydome
