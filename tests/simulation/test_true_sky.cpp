// The tabulated true sky: symmetry about the solar vertical, blue zenith, aureole, clouds and
// overcast, parallax, determinism; and (disabled by default) PNG previews written to /tmp.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/core/time.hpp"
#include "skydome/simulation/true_sky.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

double Luminance(const Eigen::Vector3d& rgb) {
  return 0.2126 * rgb.x() + 0.7152 * rgb.y() + 0.0722 * rgb.z();
}

TrueSkyOptions SmallOptions(int height = 64) {
  TrueSkyOptions o;
  o.grid = DomeGrid::FromHeight(height);
  o.atmosphere.view_steps = 32;
  o.atmosphere.sun_steps = 12;
  return o;
}

Eigen::Vector3d Sun(double elevation_deg, double azimuth_deg) {
  return EnuFromZenithAzimuth((90 - elevation_deg) * kDeg, azimuth_deg * kDeg);
}

// sRGB-encoded, exposed so that the median sky pixel is 0.25 (linear), clipped at 1.
void WritePreview(const TrueSky& sky, const std::string& path) {
  const DomeGrid& g = sky.dome().grid;
  std::vector<double> luminance;
  for (int y = 0; y < g.height_px / 2; ++y) {
    for (int x = 0; x < g.width_px; ++x) luminance.push_back(Luminance(sky.dome().At(x, y).cast<double>()));
  }
  std::nth_element(luminance.begin(), luminance.begin() + luminance.size() / 2, luminance.end());
  const double exposure = 0.25 / std::max(1e-12, luminance[luminance.size() / 2]);
  cv::Mat image(g.height_px / 2, g.width_px, CV_8UC3);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const Eigen::Vector3d l = sky.RadianceWithSunRgb(g.DirectionEnu(x, y)) * exposure;
      cv::Vec3b& px = image.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) {
        const double v = std::clamp(l[c], 0.0, 1.0);
        const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
        px[2 - c] = cv::saturate_cast<uchar>(255 * s);
      }
    }
  }
  cv::imwrite(path, image);
}


// Luminance-weighted sums over the tabulated upper hemisphere.
double HorizontalSkyIrradiance(const TrueSky& sky) {
  const DomeGrid& g = sky.dome().grid;
  double e = 0;
  for (int y = 0; y < g.height_px; ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      const double up = std::max(0.0, g.DirectionEnu(x, y).z());
      e += Luminance(sky.dome().At(x, y).cast<double>()) * up * g.PixelSolidAngleSr(x, y) *
           g.UpperHemisphereShare(y);
    }
  }
  return e;
}

double GlobalHorizontalIrradiance(const TrueSky& sky) {
  return HorizontalSkyIrradiance(sky) +
         Luminance(sky.DirectIrradianceRgb()) * std::max(0.0, sky.sun_direction_enu().z());
}

TEST(TrueSky, SymmetricAboutTheSolarVertical) {
  TrueSkyOptions o = SmallOptions();
  const Eigen::Vector3d sun = Sun(35, 100);
  const TrueSkyModel model(o, sun);
  for (double zenith_deg : {10.0, 40.0, 70.0, 88.0}) {
    for (double delta_deg : {5.0, 30.0, 90.0, 150.0}) {
      const Spectrum a = model.Evaluate(Eigen::Vector3d::Zero(),
                                        EnuFromZenithAzimuth(zenith_deg * kDeg, (100 + delta_deg) * kDeg))
                             .radiance;
      const Spectrum b = model.Evaluate(Eigen::Vector3d::Zero(),
                                        EnuFromZenithAzimuth(zenith_deg * kDeg, (100 - delta_deg) * kDeg))
                             .radiance;
      for (int k = 0; k < kBandCount; ++k) {
        EXPECT_NEAR(a[k] / b[k], 1.0, 1e-9) << zenith_deg << " " << delta_deg;
      }
    }
  }
}

TEST(TrueSky, ZenithBluerThanTheHorizonAndAureoleBrighter) {
  for (double elevation : {20.0, 45.0, 70.0}) {
    const TrueSkyModel model(SmallOptions(), Sun(elevation, 180));
    const auto rgb = [&](double zenith_deg, double azimuth_deg) {
      return model.atmosphere().rgb_map().Rgb(
          model.Evaluate(Eigen::Vector3d::Zero(),
                         EnuFromZenithAzimuth(zenith_deg * kDeg, azimuth_deg * kDeg))
              .radiance);
    };
    const Eigen::Vector3d zenith = rgb(0, 0);
    const Eigen::Vector3d horizon = rgb(85, 90);  // 90 deg of azimuth away from the sun
    EXPECT_GT(zenith.z() / zenith.x(), 1.1 * horizon.z() / horizon.x()) << elevation;
    std::printf("sun %.0f deg: B/R zenith %.2f, 85 deg %.2f\n", elevation, zenith.z() / zenith.x(),
                horizon.z() / horizon.x());
    EXPECT_GT(zenith.z(), zenith.x()) << elevation;  // blue
    // The aureole: 5 deg above the sun against 90 deg from it at the same zenith angle.
    const double sun_zenith = 90 - elevation;
    const double near_sun = Luminance(rgb(sun_zenith - 5, 180));
    const double away = Luminance(rgb(sun_zenith, 90));
    EXPECT_GT(near_sun, 3 * away) << elevation;
  }
}

TEST(TrueSky, ClearCloudyAndOvercast) {
  TrueSkyOptions o = SmallOptions();
  const Eigen::Vector3d sun = Sun(40, 200);
  const TrueSky clear(o, sun, Eigen::Vector3d::Zero());
  CloudParams broken;
  broken.cover = 0.5;
  o.clouds = broken;
  const TrueSky cloudy(o, sun, Eigen::Vector3d::Zero());
  CloudParams deck;
  deck.cover = 1;
  deck.optical_depth_floor = 40;
  deck.optical_depth_max = 80;
  o.clouds = deck;
  const TrueSky overcast(o, sun, Eigen::Vector3d::Zero());
  const DomeGrid& g = o.grid;
  double cloudy_share = 0, total = 0, min_l = 1e300, max_l = 0;
  double max_cloud = 0, clear_sky_mean = 0, clear_sky_w = 0;
  for (int y = 0; y < g.height_px / 2; ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      const std::size_t i = std::size_t(y) * g.width_px + x;
      const Eigen::Vector3d d = g.DirectionEnu(x, y);
      const double w = g.PixelSolidAngleSr(x, y);
      EXPECT_EQ(clear.cloud_optical_depth()[i], 0.0f);
      EXPECT_GT(overcast.cloud_optical_depth()[i], 0.0f);
      cloudy_share += w * (cloudy.cloud_optical_depth()[i] > 0);
      total += w;
      const double angle_to_sun = std::acos(std::clamp(d.dot(sun), -1.0, 1.0)) / kDeg;
      const double l = Luminance(cloudy.dome().At(x, y).cast<double>());
      if (cloudy.cloud_optical_depth()[i] > 0 && angle_to_sun > 3) max_cloud = std::max(max_cloud, l);
      if (angle_to_sun > 60 && d.z() > std::sin(20 * kDeg)) {
        clear_sky_mean += w * Luminance(clear.dome().At(x, y).cast<double>());
        clear_sky_w += w;
      }
      if (d.z() > std::sin(15 * kDeg)) {
        const double lo = Luminance(overcast.dome().At(x, y).cast<double>());
        min_l = std::min(min_l, lo);
        max_l = std::max(max_l, lo);
      }
    }
  }
  EXPECT_NEAR(cloudy_share / total, 0.5, 0.2);
  // Lit cloud edges outshine the blue sky away from the sun.
  EXPECT_GT(max_cloud, 2 * clear_sky_mean / clear_sky_w);
  // Overcast: grey, nearly uniform above 15 deg, no direct sun, much darker on the ground.
  const Eigen::Vector3d zenith = overcast.RadianceRgb({0, 0, 1});
  EXPECT_NEAR(zenith.z() / zenith.x(), 1.0, 0.15);
  EXPECT_LT(max_l / min_l, 3.0);
  EXPECT_LT(overcast.DirectIrradianceRgb().maxCoeff(), 1e-12);
  EXPECT_LT(GlobalHorizontalIrradiance(overcast), 0.5 * GlobalHorizontalIrradiance(clear));
  // The clear sky is blue at the zenith; the overcast one is not.
  const Eigen::Vector3d clear_zenith = clear.RadianceRgb({0, 0, 1});
  EXPECT_GT(clear_zenith.z() / clear_zenith.x(), 1.5);
  std::printf("cloud share %.3f, brightest cloud / blue sky %.2f, overcast max/min %.2f, "
              "GHI overcast/clear %.3f\n",
              cloudy_share / total, max_cloud / (clear_sky_mean / clear_sky_w), max_l / min_l,
              GlobalHorizontalIrradiance(overcast) / GlobalHorizontalIrradiance(clear));
}

TEST(TrueSky, DeterministicWhateverTheThreadCount) {
  TrueSkyOptions o = SmallOptions(32);
  CloudParams c;
  c.cover = 0.6;
  c.seed = 42;
  o.clouds = c;
  o.threads = 1;
  const TrueSky one(o, Sun(30, 250), {3, 4, 1.5});
  o.threads = 2;
  const TrueSky two(o, Sun(30, 250), {3, 4, 1.5});
  o.threads = 0;
  const TrueSky any(o, Sun(30, 250), {3, 4, 1.5});
  ASSERT_EQ(one.dome().rgb.size(), two.dome().rgb.size());
  EXPECT_EQ(std::memcmp(one.dome().rgb.data(), two.dome().rgb.data(),
                        one.dome().rgb.size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(one.dome().rgb.data(), any.dome().rgb.data(),
                        one.dome().rgb.size() * sizeof(float)), 0);
  EXPECT_EQ(one.cloud_optical_depth(), two.cloud_optical_depth());
  // Another seed gives another sky.
  c.seed = 43;
  o.clouds = c;
  const TrueSky other(o, Sun(30, 250), {3, 4, 1.5});
  EXPECT_NE(one.cloud_optical_depth(), other.cloud_optical_depth());
}

TEST(TrueSky, ParallaxBetweenObservers50mApart) {
  TrueSkyOptions o = SmallOptions(32);
  CloudParams c;
  c.cover = 0.5;
  c.height_m = 1000;
  o.clouds = c;
  const TrueSky a(o, Sun(50, 90), Eigen::Vector3d::Zero());
  const TrueSky b(o, Sun(50, 90), Eigen::Vector3d(50, 0, 0));
  int differ = 0;
  for (std::size_t i = 0; i < a.cloud_optical_depth().size(); ++i) {
    differ += (a.cloud_optical_depth()[i] > 0) != (b.cloud_optical_depth()[i] > 0);
  }
  EXPECT_GT(differ, 5);
  // Without clouds the two see the same sky (an atmosphere has no parallax over 50 m).
  o.clouds.reset();
  const TrueSky ca(o, Sun(50, 90), Eigen::Vector3d::Zero());
  const TrueSky cb(o, Sun(50, 90), Eigen::Vector3d(50, 0, 0));
  const Eigen::Vector3d d = EnuFromZenithAzimuth(30 * kDeg, 1.0);
  EXPECT_NEAR(ca.RadianceRgb(d).z() / cb.RadianceRgb(d).z(), 1.0, 1e-3);
}

TEST(TrueSky, TruthDomeLeavesTheSunDiskOut) {
  TrueSkyOptions o = SmallOptions(32);
  const Eigen::Vector3d sun = Sun(45, 120);
  const TrueSky sky(o, sun, Eigen::Vector3d::Zero());
  const Eigen::Vector3d without = sky.RadianceRgb(sun);
  const Eigen::Vector3d with = sky.RadianceWithSunRgb(sun);
  // At the disk's centre the sun's radiance is E / (Omega (1 - u/3)).
  const Eigen::Vector3d disk = with - without;
  const double expected =
      sky.DirectIrradianceRgb().y() / (o.sun_disk.SolidAngleSr() * (1 - o.sun_disk.limb_darkening_u / 3));
  EXPECT_NEAR(disk.y() / expected, 1.0, 1e-9);
  EXPECT_GT(disk.y(), 1e3 * without.y());
  EXPECT_EQ(sky.RadianceWithSunRgb(EnuFromZenithAzimuth(45 * kDeg, 121 * kDeg)),
            sky.RadianceRgb(EnuFromZenithAzimuth(45 * kDeg, 121 * kDeg)));
  // Lower hemisphere zero.
  for (int y = o.grid.height_px / 2; y < o.grid.height_px; ++y) {
    for (int x = 0; x < o.grid.width_px; ++x) EXPECT_EQ(sky.dome().At(x, y), Eigen::Vector3f::Zero());
  }
  EXPECT_EQ(sky.RadianceWithSunRgb({0, 0.3, -1}), Eigen::Vector3d::Zero());
}

TEST(TrueSky, SunFromSpaForSiteAndTime) {
  TrueSkyOptions o = SmallOptions(16);
  const Geodetic paris{48.8443, 2.4237, 35};
  const UtcTime t = ParseIso8601("2011-07-19T09:12:31Z");
  const TrueSky sky = TrueSky::ForSiteAndTime(o, paris, t, Eigen::Vector3d::Zero());
  const SolarPosition spa = ComputeSolarPosition(t, paris);
  EXPECT_LT((sky.sun_direction_enu() - SunDirectionEnu(spa)).norm(), 1e-12);
  // July morning in Paris: the sun in the east-south-east, ~40 deg up.
  const ZenithAzimuth za = ZenithAzimuthFromEnu(sky.sun_direction_enu());
  EXPECT_GT(za.azimuth_rad / kDeg, 90);
  EXPECT_LT(za.azimuth_rad / kDeg, 130);
  EXPECT_NEAR(za.zenith_rad / kDeg, 50, 8);
  // July: the Earth near aphelion (1.0167 AU), the sun 3 % weaker than at 1 AU.
  EXPECT_NEAR(sky.model().atmosphere().params().sun_distance_au, 1.0163, 0.001);
}

TEST(TrueSky, RejectsBadInput) {
  TrueSkyOptions o = SmallOptions(16);
  EXPECT_THROW(TrueSkyModel(o, Eigen::Vector3d::Zero()), InputError);
  EXPECT_THROW(TrueSkyModel(o, Eigen::Vector3d(NAN, 0, 1)), InputError);
  EXPECT_THROW(TrueSky(o, {0, 0, 1}, Eigen::Vector3d(INFINITY, 0, 0)), InputError);
  o.grid = {10, 4};
  EXPECT_THROW(TrueSkyModel(o, {0, 0, 1}), InputError);
  o = SmallOptions(16);
  o.threads = -1;
  EXPECT_THROW(TrueSkyModel(o, {0, 0, 1}), InputError);
}

TEST(TrueSkyPreview, DISABLED_WritePngPreviews) {
  struct Case {
    const char* name;
    double cover;
    double elevation_deg;
  };
  for (const Case c : {Case{"clear", 0.0, 30}, Case{"clear", 0.0, 80}, Case{"cloudy50", 0.5, 30},
                       Case{"cloudy50", 0.5, 80}, Case{"overcast", 1.0, 30},
                       Case{"overcast", 1.0, 80}, Case{"clear", 0.0, 4},
                       Case{"cloudy50", 0.5, 4}}) {
    TrueSkyOptions o;
    o.grid = DomeGrid::FromHeight(256);
    if (c.cover > 0) {
      CloudParams clouds;
      clouds.cover = c.cover;
      if (c.cover >= 1) {
        clouds.optical_depth_floor = 40;
        clouds.optical_depth_max = 80;
      }
      o.clouds = clouds;
    }
    const TrueSky sky(o, Sun(c.elevation_deg, 135), Eigen::Vector3d::Zero());
    const std::string path = std::string("/tmp/truesky_") + c.name + "_" +
                             std::to_string(int(c.elevation_deg)) + ".png";
    WritePreview(sky, path);
    const Eigen::Vector3d zenith = sky.RadianceRgb({0, 0, 1});
    std::printf("%s: zenith rgb %.4f %.4f %.4f, direct %.3f %.3f %.3f\n", path.c_str(), zenith.x(),
                zenith.y(), zenith.z(), sky.DirectIrradianceRgb().x(),
                sky.DirectIrradianceRgb().y(), sky.DirectIrradianceRgb().z());
    EXPECT_GT(zenith.sum(), 0.0);
  }
}

}  // namespace
}  // namespace skydome
