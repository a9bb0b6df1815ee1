#include <gtest/gtest.h>

#include "skydome/core/segment_summary.hpp"

namespace skydome {
namespace {

ImageEntry Shot(const std::string& camera, std::int64_t seconds, double fraction,
                const Eigen::Vector3d& c) {
  ImageEntry image;
  image.file = camera + std::to_string(seconds) + ".png";
  image.camera = camera;
  image.time.unix_seconds = seconds;
  image.time.fraction_s = fraction;
  image.pose.C_world = c;
  image.exposure_s = 0.001;
  return image;
}

SegmentManifest Example() {
  SegmentManifest m;
  m.name = "test-seg";
  m.origin = {48.8443, 2.4237, 35.0};
  m.time.unix_seconds = 1311066751;  // 2011-07-19T09:12:31Z
  CameraSpec front;
  front.name = "front";
  front.intrinsics.model = CameraModel::kFisheye;
  front.intrinsics.width_px = 64;
  front.intrinsics.height_px = 48;
  CameraSpec pano;
  pano.name = "pano";
  pano.intrinsics.model = CameraModel::kEquirectangular;
  pano.intrinsics.width_px = 200;
  pano.intrinsics.height_px = 100;
  m.cameras = {{"front", front}, {"pano", pano}};
  // front: listed out of time order; in time order its centres go (0,0,0) -> (3,4,0) -> (3,4,12):
  // 5 + 12 = 17 m. pano: one image, no path.
  m.images = {Shot("front", 1311066753, 0.5, {3, 4, 12}), Shot("front", 1311066751, 0.0, {0, 0, 0}),
              Shot("pano", 1311066750, 0.75, {-1, 2, 1}),
              Shot("front", 1311066752, 0.0, {3, 4, 0})};
  GeometrySource lidar;
  lidar.type = GeometrySource::Type::kPointCloud;
  lidar.file = "lidar/a.las";
  lidar.crs = Crs::Parse("utm:31N");
  lidar.height_offset_m = 44.5;
  m.geometry = {lidar};
  m.warnings = {"segment.json: foo: unknown key, ignored"};
  return m;
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(SegmentSummary, HandComputedSpanLengthAndBox) {
  const std::string s = SummariseSegment(Example());
  EXPECT_TRUE(Has(s, "segment: test-seg")) << s;
  EXPECT_TRUE(Has(s, "front: fisheye 64x48")) << s;
  EXPECT_TRUE(Has(s, "pano: equirectangular 200x100, bit_depth")) << s;  // no focal length
  EXPECT_TRUE(Has(s, "images: 3, trajectory 17.00 m")) << s;
  EXPECT_TRUE(Has(s, "images: 1, trajectory 0.00 m")) << s;
  EXPECT_TRUE(Has(s, "images: 4\n")) << s;
  // 09:12:30.750 .. 09:12:33.500: 2.75 s.
  EXPECT_TRUE(Has(s, "time span: 2011-07-19T09:12:30.750Z .. 2011-07-19T09:12:33.500Z (2.750 s)"))
      << s;
  EXPECT_TRUE(Has(s, "trajectory length: 17.00 m")) << s;
  EXPECT_TRUE(Has(s, "east -1.00 .. 3.00, north 0.00 .. 4.00, up 0.00 .. 12.00")) << s;
  EXPECT_TRUE(Has(s, "point_cloud lidar/a.las, crs utm:31N, height offset 44.500 m")) << s;
  EXPECT_TRUE(Has(s, "warnings: 1\n  segment.json: foo: unknown key, ignored\n")) << s;
}

}  // namespace
}  // namespace skydome
