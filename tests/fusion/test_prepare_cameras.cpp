// PrepareCameras (the cameras in parallel, shared rays and flat-field reads) against the serial
// path it replaces, computed here per camera: Camera::Create + UnprojectImage + PixelSolidAnglesSr
// on the downsampled intrinsics and LoadFlatField + DownsampleBlocks; on any number of threads.
// And the error of the first failing camera in the manifest's order, whatever the threads.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "../../fusion/src/image_stage.hpp"
#include "../../fusion/src/same_file_bytes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/image_downsample.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/fusion/image_sky_samples.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

using fusion_internal::CameraTable;
using fusion_internal::PrepareCameras;
using test::MessageOf;

class PrepareCamerasTest : public test::ScratchFolderTest {
 protected:
  // A flat-field of the camera's size, > 0, different per `seed`.
  std::filesystem::path Flat(const std::string& name, int w, int h, float seed) {
    LinearImage flat(w, h);
    for (std::size_t i = 0; i < flat.rgb.size(); ++i) flat.rgb[i] = 0.5f + seed * float(i % 97) / 97.0f;
    WriteExr(Path(name), flat);
    return Path(name);
  }
};

CameraSpec Camera(const std::string& name, double fx, std::vector<double> distortion) {
  CameraSpec c;
  c.name = name;
  c.intrinsics.model = CameraModel::kOpenCV;
  c.intrinsics.width_px = 64;
  c.intrinsics.height_px = 48;
  c.intrinsics.fx_px = fx;
  c.intrinsics.fy_px = fx;
  c.intrinsics.cx_px = 31.5;
  c.intrinsics.cy_px = 23.5;
  c.intrinsics.distortion = std::move(distortion);
  return c;
}

template <class T>
bool SameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// The serial path, one camera alone.
void ExpectAsAlone(const fusion_internal::CameraData& got, const CameraSpec& stored, int factor) {
  SCOPED_TRACE(stored.name);
  const CameraIntrinsics in = DownsampledIntrinsics(stored.intrinsics, factor, "test");
  const skydome::Camera camera = skydome::Camera::Create(in, "test");
  std::vector<Eigen::Vector3d> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  std::vector<Eigen::Vector3f> rays_float(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) rays_float[i] = rays[i].cast<float>();
  const std::vector<float> sr = PixelSolidAnglesSr(rays_float, in.width_px, in.height_px, valid);
  EXPECT_EQ(got.downsample, factor);
  EXPECT_EQ(got.spec.intrinsics.width_px, in.width_px);
  ASSERT_TRUE(got.rays);
  EXPECT_TRUE(SameBits(got.rays->rays_camera, rays));
  EXPECT_TRUE(SameBits(got.rays->valid, valid));
  EXPECT_TRUE(SameBits(got.rays->solid_angle_sr, sr));
  if (stored.flat_field.empty()) {
    EXPECT_FALSE(got.flat_field);
    return;
  }
  ASSERT_TRUE(got.flat_field);
  const FlatField flat = DownsampleBlocks(LoadFlatField(stored.flat_field), factor);
  EXPECT_EQ(got.flat_field->width_px, flat.width_px);
  EXPECT_TRUE(SameBits(got.flat_field->rgb, flat.rgb));
  EXPECT_EQ(got.flat_field->source, flat.source);
}

TEST_F(PrepareCamerasTest, SharedRaysAndFlatFieldsAreEachCameraAlone) {
  SegmentManifest m;
  const std::vector<double> k = {-0.06, 0.01, 0.0, 0.0, 0.0};
  m.cameras["a"] = Camera("a", 32, k);
  m.cameras["b"] = Camera("b", 32, k);                          // a's intrinsics
  m.cameras["c"] = Camera("c", 32, {-0.05, 0.01, 0.0, 0.0, 0.0});  // another lens
  m.cameras["d"] = Camera("d", 32, k);                          // a's, but downsampled
  m.cameras["e"] = Camera("e", 40, k);
  m.cameras["a"].flat_field = Flat("shared.exr", 64, 48, 0.3f);
  m.cameras["b"].flat_field = Flat("b.exr", 64, 48, 0.7f);
  m.cameras["c"].flat_field = m.cameras["a"].flat_field;  // one file for two cameras
  m.cameras["d"].flat_field = m.cameras["a"].flat_field;  // the same file at 1/2
  const std::map<std::string, int> factors = {{"d", 2}};
  for (int threads : {1, 2, 4}) {
    SCOPED_TRACE(threads);
    tbb::task_arena arena(threads);
    const CameraTable table = arena.execute([&] { return PrepareCameras(m, factors); });
    ASSERT_EQ(table.size(), m.cameras.size());
    for (const auto& [name, spec] : m.cameras) {
      ExpectAsAlone(*table.at(name), spec, name == "d" ? 2 : 1);
    }
    // Held once: a and b share their rays, c (another lens) and d (another size) do not; a and
    // c share their flat-field, d (the same file at 1/2) and b (another file) do not.
    EXPECT_EQ(table.at("a")->rays, table.at("b")->rays);
    EXPECT_NE(table.at("a")->rays, table.at("c")->rays);
    EXPECT_NE(table.at("a")->rays, table.at("d")->rays);
    EXPECT_EQ(table.at("a")->flat_field, table.at("c")->flat_field);
    EXPECT_NE(table.at("a")->flat_field, table.at("d")->flat_field);
    EXPECT_NE(table.at("a")->flat_field, table.at("b")->flat_field);
  }
}

// Cameras given copies of one flat-field file (a rig's, or a synthetic segment's: its six files
// hold the same bytes) share one decode: the values each camera's own decode gives, its own
// file's name kept (the flat-field's messages name it); another file of other bytes, a copy at
// another size or factor, and with the switch off, each camera decodes its own.
TEST_F(PrepareCamerasTest, CopiesOfOneFlatFieldFileShareItsDecode) {
  SegmentManifest m;
  const std::vector<double> k = {-0.06, 0.01, 0.0, 0.0, 0.0};
  for (const char* name : {"a", "b", "c", "d", "e"}) m.cameras[name] = Camera(name, 32, k);
  m.cameras["a"].flat_field = Flat("a.exr", 64, 48, 0.3f);
  std::filesystem::copy_file(Path("a.exr"), Path("b.exr"));
  m.cameras["b"].flat_field = Path("b.exr");                 // a's bytes
  m.cameras["c"].flat_field = Flat("c.exr", 64, 48, 0.7f);   // other bytes, the same size
  std::filesystem::copy_file(Path("a.exr"), Path("d.exr"));
  m.cameras["d"].flat_field = Path("d.exr");                 // a's bytes at 1/2
  m.cameras["e"].flat_field = Path("b.exr");                 // b's file
  const std::map<std::string, int> factors = {{"d", 2}};
  for (bool share : {true, false}) {
    for (int threads : {1, 2, 3}) {
      SCOPED_TRACE(std::to_string(threads) + (share ? " sharing" : " not sharing"));
      tbb::task_arena arena(threads);
      const CameraTable table = arena.execute([&] { return PrepareCameras(m, factors, share); });
      for (const auto& [name, spec] : m.cameras) ExpectAsAlone(*table.at(name), spec, name == "d" ? 2 : 1);
      // b's values are a's (a copy, named b.exr); e, naming b's file, shares b's object.
      EXPECT_NE(table.at("a")->flat_field, table.at("b")->flat_field);
      EXPECT_EQ(table.at("b")->flat_field, table.at("e")->flat_field);
      EXPECT_EQ(table.at("b")->flat_field->source, Path("b.exr"));
    }
  }
}

TEST_F(PrepareCamerasTest, SameFileBytesComparesEveryByte) {
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(Path(name), std::ios::binary) << bytes;
    return Path(name);
  };
  std::string big(3 << 20, 'x');  // over the 1 MiB chunks
  const auto a = write("a.bin", big), b = write("b.bin", big);
  big.back() = 'y';
  const auto last = write("last.bin", big);
  big.back() = 'x';
  big[(1 << 20) + 5] = 'z';
  const auto middle = write("middle.bin", big);
  const auto shorter = write("short.bin", big.substr(0, big.size() - 1));
  const auto empty1 = write("e1.bin", ""), empty2 = write("e2.bin", "");
  using fusion_internal::SameFileBytes;
  EXPECT_TRUE(SameFileBytes(a, b));
  EXPECT_TRUE(SameFileBytes(a, a));
  EXPECT_TRUE(SameFileBytes(empty1, empty2));
  EXPECT_FALSE(SameFileBytes(a, last));
  EXPECT_FALSE(SameFileBytes(a, middle));
  EXPECT_FALSE(SameFileBytes(a, shorter));
  EXPECT_FALSE(SameFileBytes(a, Path("missing.bin")));
  EXPECT_FALSE(SameFileBytes(Path("missing.bin"), Path("missing.bin")));
}

TEST_F(PrepareCamerasTest, TheFirstFailingCameraInTheManifestsOrderIsNamed) {
  SegmentManifest m;
  const std::vector<double> k = {-0.06, 0.01, 0.0, 0.0, 0.0};
  for (const char* name : {"a", "b", "c", "d"}) m.cameras[name] = Camera(name, 32, k);
  m.cameras["a"].flat_field = Flat("a.exr", 64, 48, 0.3f);
  m.cameras["b"].flat_field = Path("missing.exr");      // cannot be read
  m.cameras["c"].flat_field = Flat("small.exr", 32, 24, 0.3f);  // the wrong size
  m.cameras["d"].intrinsics.fx_px = -1;                  // a bad camera
  for (int threads : {1, 2, 4}) {
    tbb::task_arena arena(threads);
    for (int repeat = 0; repeat < 5; ++repeat) {
      const std::string message = arena.execute([&] { return MessageOf([&] { PrepareCameras(m); }); });
      EXPECT_NE(message.find("missing.exr"), std::string::npos) << threads << ": " << message;
    }
  }
  m.cameras["b"].flat_field.clear();
  const std::string message = MessageOf([&] { PrepareCameras(m); });
  EXPECT_NE(message.find("cameras.c.flat_field"), std::string::npos) << message;
  EXPECT_NE(message.find("32 x 24"), std::string::npos) << message;
  m.cameras["c"].flat_field.clear();
  EXPECT_NE(MessageOf([&] { PrepareCameras(m); }).find("cameras.d"), std::string::npos);
}

}  // namespace
}  // namespace skydome
