// MaskInputs from a manifest's camera and image: full scale by the contract's rules.
#include <gtest/gtest.h>

#include <cmath>

#include "skydome/core/error.hpp"
#include "skydome/segmentation/camera_mask_inputs.hpp"

namespace skydome {
namespace {

TEST(CameraMaskInputs, FullScaleFollowsBitDepthSaturationAndStorage) {
  CameraSpec camera;
  camera.bit_depth = 12;
  EXPECT_DOUBLE_EQ(FullScaleDnOf(camera, StoredType::kUint16), 4095.0);
  camera.bit_depth = 0;  // the container's own depth
  EXPECT_DOUBLE_EQ(FullScaleDnOf(camera, StoredType::kUint8), 255.0);
  EXPECT_DOUBLE_EQ(FullScaleDnOf(camera, StoredType::kUint16), 65535.0);
  EXPECT_DOUBLE_EQ(FullScaleDnOf(camera, StoredType::kUint32), 4294967295.0);
  camera.bit_depth = 32;  // float
  EXPECT_DOUBLE_EQ(FullScaleDnOf(camera, StoredType::kFloat), 1.0);
  EXPECT_DOUBLE_EQ(FullScaleDnOf(camera, StoredType::kHalf), 1.0);
  camera.saturation = 3.5;
  EXPECT_DOUBLE_EQ(FullScaleDnOf(camera, StoredType::kFloat), 3.5);
  camera.bit_depth = 12;
  camera.saturation = 4000.0;
  EXPECT_DOUBLE_EQ(FullScaleDnOf(camera, StoredType::kUint16), 4000.0);
  camera.saturation = -1.0;
  EXPECT_THROW(FullScaleDnOf(camera, StoredType::kUint16), InputError);
}

TEST(CameraMaskInputs, ScaleIsWhiteBalanceTimesExposureTimesGain) {
  CameraSpec camera;
  camera.bit_depth = 10;
  camera.white_balance = {1.9, 1.0, 1.6};
  ImageEntry image;
  image.exposure_s = 0.004;
  image.gain = 2.0;
  const MaskInputs inputs = MaskInputsFor(camera, image, StoredType::kUint16, nullptr);
  EXPECT_DOUBLE_EQ(inputs.full_scale_dn, 1023.0);
  EXPECT_NEAR(inputs.dn_per_radiance[0], 1.9 * 0.008, 1e-15);
  EXPECT_NEAR(inputs.dn_per_radiance[1], 0.008, 1e-15);
  EXPECT_NEAR(inputs.dn_per_radiance[2], 1.6 * 0.008, 1e-15);
  // The colour tests read radiance times the camera's gains (the manifest's white_balance).
  EXPECT_DOUBLE_EQ(inputs.white_balance[0], 1.9);
  EXPECT_DOUBLE_EQ(inputs.white_balance[1], 1.0);
  EXPECT_DOUBLE_EQ(inputs.white_balance[2], 1.6);
  EXPECT_TRUE(inputs.flat_field_rgb.empty());
  EXPECT_TRUE(inputs.elevation_deg.empty());
  FlatField flat;
  flat.width_px = 1;
  flat.height_px = 1;
  flat.rgb = {0.5f, 0.6f, 0.7f};
  EXPECT_EQ(MaskInputsFor(camera, image, StoredType::kUint16, &flat).flat_field_rgb.size(), 3u);
}

}  // namespace
}  // namespace skydome
