// The mobile-mapping lidar on the true world. References: the range-noise and misregistration
// statistics on the flat ground (z = 0: the range error is z / cos of the beam to the vertical),
// the closed-form top of what a multi-beam scanner can reach (sensor height + horizontal distance
// * tan(top beam + tilt)), the LAS 1.4 header read at the specification's byte offsets, and the
// project's LAS and PLY readers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "skydome/core/error.hpp"
#include "support/scratch.hpp"
#include "skydome/lidar/las_writer.hpp"
#include "skydome/lidar/point_cloud_reader.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/simulation/lidar_scanner.hpp"
#include "skydome/simulation/ply_writer.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string TempPath(const std::string& name) { return test::ScratchPath(name); }
// Previews for a person to look at, under a fixed name in the build folder (one test writes each).
std::string PreviewPath(const std::string& name) {
  return (std::filesystem::path(SKYDOME_BINARY_DIR) / ("test_lidar_scanner_" + name)).string();
}

struct ScanRun {
  StreetScene scene;
  RayScene world;
  Trajectory trajectory;
  LidarOptions options;
  LidarScan scan;
};

ScanRun* MakeRun(const StreetSceneOptions& so, const TrajectoryOptions& to, LidarOptions lo) {
  StreetScene scene = BuildStreetScene(so);
  RayScene world = MakeRayScene(scene);
  Trajectory trajectory = Trajectory::AlongStreet(scene, to);
  lo.keep_sensor_positions = true;
  auto* run = new ScanRun{std::move(scene), std::move(world), trajectory, lo, {}};
  run->scan = ScanStreet(run->scene, run->world, run->trajectory, lo);
  return run;
}

// A tall, narrow street, a short drive: the multi-beam's reach stays below most rooflines.
const ScanRun& Canyon() {
  static const ScanRun* run = [] {
    TrajectoryOptions to;
    to.start_along_m = -10;
    to.length_m = 20;
    return MakeRun(StreetSceneOptions::Canyon(), to, LidarOptions::Light());
  }();
  return *run;
}

// The default street with trees, crossroads and the whole drive.
const ScanRun& Street() {
  static const ScanRun* run = [] {
    StreetSceneOptions so;
    so.crossroads = true;
    TrajectoryOptions to;
    to.start_along_m = -45;
    to.length_m = 90;
    return MakeRun(so, to, LidarOptions::Light());
  }();
  return *run;
}

Eigen::Vector3d Unregistered(const Trajectory& t, const LidarOptions& o, const Eigen::Vector3d& p) {
  const Eigen::Vector3d pivot = t.At(0).position_enu;
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(o.misregistration_yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return rot.transpose() * (p - o.misregistration_m - pivot) + pivot;
}
Eigen::Vector3d Unregistered(const ScanRun& r, const Eigen::Vector3d& p) {
  return Unregistered(r.trajectory, r.options, p);
}

TEST(LidarScanner, ManyPointsFromBothScannersAndTheRightClasses) {
  const LidarScan& s = Street().scan;
  ASSERT_GT(s.cloud.size(), 100000u);
  std::size_t multi = 0;
  std::map<std::uint8_t, std::size_t> codes;
  for (std::size_t i = 0; i < s.cloud.size(); ++i) {
    multi += s.source[i] == LidarSource::kMultiBeam;
    ++codes[s.cloud.las_class[i]];
    ASSERT_EQ(s.cloud.las_class[i], LasCodeOf(s.material[i]));
    ASSERT_NE(s.material[i], MaterialKind::kWindow);  // glass gives no return
  }
  EXPECT_GT(multi, s.cloud.size() / 5);
  EXPECT_LT(multi, s.cloud.size() * 4 / 5);
  for (std::uint8_t c : {1, 2, 5, 6}) EXPECT_GT(codes[c], 100u) << int(c);
  EXPECT_EQ(codes.size(), 4u);
  EXPECT_GT(s.glass, 1000u);
  EXPECT_GT(s.leaf_passes, 100u);  // pulses going on through the crowns
  EXPECT_EQ(s.cloud.size() + s.lost, s.pulses);
}

TEST(LidarScanner, RangeLimitRespected) {
  const ScanRun& r = Street();
  double longest = 0;
  for (std::size_t i = 0; i < r.scan.cloud.size(); ++i) {
    const double d = (Unregistered(r, r.scan.cloud.xyz[i]) - r.scan.sensor_enu[i]).norm();
    longest = std::max(longest, d);
    ASSERT_GE(d, r.options.min_range_m - 0.06);
  }
  EXPECT_LE(longest, r.options.max_range_m + 0.06);  // 6 sigma of the range noise
  EXPECT_GT(longest, 0.8 * r.options.max_range_m);   // the ground far along the street
  // A shorter limit is a hard limit too.
  LidarOptions lo = LidarOptions::Light();
  lo.max_range_m = 25;
  lo.end_time_s = 1.0;
  lo.keep_sensor_positions = true;
  lo.range_noise_m = 0;
  const LidarScan s = ScanStreet(r.scene, r.world, r.trajectory, lo);
  ASSERT_GT(s.cloud.size(), 1000u);
  for (std::size_t i = 0; i < s.cloud.size(); ++i) {
    const double d = (Unregistered(r.trajectory, lo, s.cloud.xyz[i]) - s.sensor_enu[i]).norm();
    ASSERT_LE(d, 25.0 + 1e-3);
  }
}

// Every return lies on a surface: a ray from its sensor towards the (unregistered) point meets the
// world within the noise of the point. So nothing comes from the sky.
TEST(LidarScanner, EveryPointLiesOnASurface) {
  const ScanRun& r = Street();
  const RayCaster caster(r.world);
  std::vector<Ray> rays;
  std::vector<double> expected;
  for (std::size_t i = 0; i < r.scan.cloud.size(); i += 97) {
    const Eigen::Vector3d p = Unregistered(r, r.scan.cloud.xyz[i]);
    Ray ray;
    ray.origin_enu = r.scan.sensor_enu[i];
    ray.direction = (p - ray.origin_enu).cast<float>();
    ray.t_near = 0.5f;
    rays.push_back(ray);
    expected.push_back((p - ray.origin_enu).norm());
  }
  std::vector<Hit> hits(rays.size());
  caster.Intersect(rays, hits);
  std::size_t before = 0;
  for (std::size_t k = 0; k < rays.size(); ++k) {
    ASSERT_TRUE(hits[k].hit());
    // Behind a leaf it went through, the first hit may be nearer; never farther than the noise.
    EXPECT_LT(hits[k].distance_m, expected[k] + 0.06);
    before += hits[k].distance_m < expected[k] - 0.06;
  }
  EXPECT_LT(before, rays.size() / 20);
}

TEST(LidarScanner, GroundShowsTheRangeNoiseAndTheMisregistration) {
  const ScanRun& r = Street();
  double sum = 0, sum_n = 0, sum_n2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.scan.cloud.size(); ++i) {
    if (r.scan.material[i] != MaterialKind::kRoad) continue;
    const Eigen::Vector3d& p = r.scan.cloud.xyz[i];
    const Eigen::Vector3d dir = (p - r.scan.sensor_enu[i]).normalized();
    if (dir.z() > -0.3) continue;
    sum += p.z();
    const double noise = (p.z() - r.options.misregistration_m.z()) / dir.z();  // the road is at z = 0
    sum_n += noise;
    sum_n2 += noise * noise;
    ++n;
  }
  ASSERT_GT(n, 5000u);
  EXPECT_NEAR(sum / n, r.options.misregistration_m.z(), 0.002);
  EXPECT_NEAR(sum_n / n, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(sum_n2 / n), r.options.range_noise_m, 0.001);
}

double Bound(const ScanRun& r, const Building& b, double sensor_z) {
  double d_max = 0;
  for (double t : {0.0, r.trajectory.duration_s()}) {
    const Eigen::Vector2d at = r.trajectory.At(t).position_enu.head<2>();
    for (const auto& c : b.footprint_enu) d_max = std::max(d_max, (c - at).norm());
  }
  d_max = std::min(d_max, r.options.max_range_m);
  const double tilt_deg = 3 * r.trajectory.options().sway_sigma_deg * std::sqrt(2.0 / 3.0) * std::sqrt(2.0);
  return sensor_z + d_max * std::tan((r.options.multi_beam.max_elevation_deg + tilt_deg) * kDeg) + 0.06 +
         r.options.misregistration_m.z();
}

bool InFootprint(const ScanRun& r, const Building& b, const Eigen::Vector3d& p) {
  const Eigen::Vector2d s = r.scene.StreetFromEnu(p);
  double lo_x = 1e9, hi_x = -1e9;
  for (const auto& c : b.footprint_enu) {
    const double x = r.scene.StreetFromEnu({c.x(), c.y(), 0}).x();
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
  }
  return s.x() > lo_x - 0.3 && s.x() < hi_x + 0.3 && s.y() > b.along_min_m - 0.3 && s.y() < b.along_max_m + 0.3;
}

TEST(LidarScanner, MultiBeamNeverReachesTheRooflinesTheProfilerDoes) {
  const ScanRun& r = Canyon();
  double sensor_z = 0;
  for (std::size_t i = 0; i < r.scan.cloud.size(); ++i)
    if (r.scan.source[i] == LidarSource::kMultiBeam) sensor_z = std::max(sensor_z, r.scan.sensor_enu[i].z());
  EXPECT_NEAR(sensor_z, 2.3, 0.05);
  const double start_y = r.trajectory.At(0).position_enu.y(),
               end_y = r.trajectory.At(r.trajectory.duration_s()).position_enu.y();
  int tall = 0, seen_by_profiler = 0;
  for (const Building& b : r.scene.buildings) {
    const double bound = Bound(r, b, sensor_z);
    if (b.eave_height_m < bound + 1.0) continue;
    ++tall;
    double multi_top = 0, profiler_top = 0;
    for (std::size_t i = 0; i < r.scan.cloud.size(); ++i) {
      const Eigen::Vector3d& p = r.scan.cloud.xyz[i];
      if (!InFootprint(r, b, p)) continue;
      (r.scan.source[i] == LidarSource::kMultiBeam ? multi_top : profiler_top) =
          std::max(r.scan.source[i] == LidarSource::kMultiBeam ? multi_top : profiler_top, p.z());
    }
    EXPECT_LE(multi_top, bound) << b.id;
    EXPECT_LT(multi_top, b.eave_height_m - 1.0) << b.id;
    if (b.along_min_m < end_y && b.along_max_m > start_y) {  // abeam of the drive: the profiler sweeps it
      EXPECT_GT(profiler_top, b.eave_height_m - 0.5) << b.id;
      ++seen_by_profiler;
    }
  }
  EXPECT_GE(tall, 4);
  EXPECT_GE(seen_by_profiler, 2);
}

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <typename T>
T At(const std::string& bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}

TEST(LidarScanner, LasReadsBackByTheReaderAndByTheSpecOffsets) {
  const LidarScan& s = Canyon().scan;
  const std::string path = TempPath("scan.las");
  WriteLas(path, s.cloud);
  const PointCloud read = ReadPointCloud(path);
  ASSERT_EQ(read.size(), s.cloud.size());
  EXPECT_EQ(read.las_class, s.cloud.las_class);
  for (std::size_t i = 0; i < read.size(); i += 101)
    EXPECT_LT((read.xyz[i] - s.cloud.xyz[i]).cwiseAbs().maxCoeff(), 0.0006);
  // LAS 1.4 header (ASPRS R15): version at 24, header size 94, point offset 96, format 104,
  // record length 105, bounds 179..226, point count (uint64) 247; format 6: class at byte 16.
  const std::string b = Bytes(path);
  ASSERT_EQ(b.substr(0, 4), "LASF");
  EXPECT_EQ(At<std::uint8_t>(b, 24), 1);
  EXPECT_EQ(At<std::uint8_t>(b, 25), 4);
  EXPECT_EQ(At<std::uint8_t>(b, 104) & 0x3F, 6);
  const auto record = At<std::uint16_t>(b, 105);
  EXPECT_GE(record, 30);
  const auto count = At<std::uint64_t>(b, 247);
  EXPECT_EQ(count, s.cloud.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& p : s.cloud.xyz) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  EXPECT_NEAR(At<double>(b, 179), hi.x(), 0.001);
  EXPECT_NEAR(At<double>(b, 187), lo.x(), 0.001);
  EXPECT_NEAR(At<double>(b, 211), hi.z(), 0.001);
  EXPECT_NEAR(At<double>(b, 219), lo.z(), 0.001);
  const auto offset = At<std::uint32_t>(b, 96);
  ASSERT_EQ(b.size(), offset + count * record);
  std::map<std::uint8_t, std::size_t> by_spec, by_scan;
  for (std::size_t i = 0; i < count; ++i) ++by_spec[At<std::uint8_t>(b, offset + i * record + 16)];
  for (auto c : s.cloud.las_class) ++by_scan[c];
  EXPECT_EQ(by_spec, by_scan);
}

TEST(LidarScanner, PlyReadsBackThroughPcl) {
  const LidarScan& s = Canyon().scan;
  const std::string path = TempPath("scan.ply");
  WritePly(path, s.cloud);
  const PointCloud read = ReadPointCloud(path);
  ASSERT_EQ(read.size(), s.cloud.size());
  EXPECT_EQ(read.las_class, s.cloud.las_class);
  EXPECT_EQ(read.intensity, s.cloud.intensity);
  for (std::size_t i = 0; i < read.size(); i += 7) ASSERT_EQ(read.xyz[i], s.cloud.xyz[i]);
  PointCloud bad = s.cloud;
  bad.las_class.pop_back();
  EXPECT_THROW(WritePly(TempPath("bad.ply"), bad), InputError);
}

TEST(LidarScanner, SameSeedGivesBitIdenticalFiles) {
  const ScanRun& r = Canyon();
  LidarOptions lo = r.options;
  lo.end_time_s = 0.5;
  const LidarScan a = ScanStreet(r.scene, r.world, r.trajectory, lo),
                  b = ScanStreet(r.scene, r.world, r.trajectory, lo);
  WriteLas(TempPath("a.las"), a.cloud);
  WriteLas(TempPath("b.las"), b.cloud);
  WritePly(TempPath("a.ply"), a.cloud);
  WritePly(TempPath("b.ply"), b.cloud);
  EXPECT_EQ(Bytes(TempPath("a.las")), Bytes(TempPath("b.las")));
  EXPECT_EQ(Bytes(TempPath("a.ply")), Bytes(TempPath("b.ply")));
  lo.threads = 1;  // one thread: the same points
  const LidarScan one = ScanStreet(r.scene, r.world, r.trajectory, lo);
  EXPECT_EQ(one.cloud.xyz, a.cloud.xyz);
  EXPECT_EQ(one.cloud.las_class, a.cloud.las_class);
  lo.threads = 0;
  lo.seed += 1;
  const LidarScan c = ScanStreet(r.scene, r.world, r.trajectory, lo);
  EXPECT_NE(c.cloud.xyz, a.cloud.xyz);
}

TEST(LidarScanner, BadOptionsAreInputErrors) {
  const ScanRun& r = Canyon();
  LidarOptions lo;
  lo.max_range_m = 0;
  EXPECT_THROW(ScanStreet(r.scene, r.world, r.trajectory, lo), InputError);
  lo = {};
  lo.multi_beam.beams = 0;
  EXPECT_THROW(ScanStreet(r.scene, r.world, r.trajectory, lo), InputError);
  lo = {};
  lo.leaf_return_probability = 2;
  EXPECT_THROW(ScanStreet(r.scene, r.world, r.trajectory, lo), InputError);
  lo = {};
  lo.range_noise_m = std::nan("");
  try {
    ScanStreet(r.scene, r.world, r.trajectory, lo);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("range_noise_m"), std::string::npos);
  }
}

// A top view of the accumulated cloud, coloured by class, for a person to look at.
TEST(LidarScanner, TopViewPreview) {
  const ScanRun& r = Street();
  const double half = 75.0, px = 0.15;  // metres per pixel
  const int size = static_cast<int>(2 * half / px);
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(25, 25, 25));
  const cv::Vec3b colour[] = {{150, 150, 150}, {160, 160, 160}, {70, 200, 70}, {230, 200, 120}};  // 1 2 5 6 (BGR)
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < r.scan.cloud.size(); ++i) {
    const Eigen::Vector3d& p = r.scan.cloud.xyz[i];
    const int x = static_cast<int>((p.x() + half) / px), y = static_cast<int>((half - p.y()) / px);
    if (x < 0 || y < 0 || x >= size || y >= size) continue;
    const std::uint8_t c = r.scan.cloud.las_class[i];
    cv::Vec3b v = c == 2 ? cv::Vec3b(90, 90, 90) : c == 5 ? colour[2] : c == 6 ? colour[3] : cv::Vec3b(0, 140, 255);
    if (r.scan.source[i] == LidarSource::kProfiler && c == 6) v = cv::Vec3b(255, 120, 60);
    img.at<cv::Vec3b>(y, x) = v;
    ++drawn;
  }
  EXPECT_GT(drawn, r.scan.cloud.size() / 2);
  EXPECT_TRUE(cv::imwrite(PreviewPath("top.png"), img));
}

// The right-hand facades of the canyon seen from the street (along, height): multi-beam points
// white, profiler points orange; the multi-beam's points stop well below the rooflines.
TEST(LidarScanner, SideViewPreview) {
  const ScanRun& r = Canyon();
  const double px = 0.1, half = 40.0, top = 45.0;
  const int w = static_cast<int>(2 * half / px), h = static_cast<int>(top / px);
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(25, 25, 25));
  std::size_t profiler_high = 0, multi_high = 0;
  for (std::size_t i = 0; i < r.scan.cloud.size(); ++i) {
    const Eigen::Vector3d& p = r.scan.cloud.xyz[i];
    const Eigen::Vector2d st = r.scene.StreetFromEnu(p);
    if (st.x() < 0.5 * r.scene.options.street_width_m - 0.5) continue;
    const int x = static_cast<int>((st.y() + half) / px), y = static_cast<int>((top - p.z()) / px);
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    const bool multi = r.scan.source[i] == LidarSource::kMultiBeam;
    (multi ? multi_high : profiler_high) += p.z() > 20.0;
    cv::Vec3b& v = img.at<cv::Vec3b>(y, x);
    if (multi)
      v = cv::Vec3b(235, 235, 235);
    else if (v[0] != 235)
      v = cv::Vec3b(0, 140, 255);
  }
  EXPECT_EQ(multi_high, 0u);
  EXPECT_GT(profiler_high, 100u);
  EXPECT_TRUE(cv::imwrite(PreviewPath("side.png"), img));
}

}  // namespace
}  // namespace skydome
