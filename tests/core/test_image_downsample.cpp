// Images and cameras at 1/F of their size: the downsampled camera sees each point where the full
// camera does, in the downsampled pixel grid (u = F u' + o, the pixel convention's closed form),
// each block keeps its picked pixel's values exactly, and a clipped pixel clips its block.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <stdexcept>
#include <string>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/image_downsample.hpp"
#include "skydome/core/image_io.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

CameraIntrinsics Perspective(CameraModel model, std::vector<double> distortion) {
  CameraIntrinsics in;
  in.model = model;
  in.width_px = 2048;
  in.height_px = 1537;  // an odd height: the last row belongs to no block at F = 2
  in.fx_px = 1100.0;
  in.fy_px = 1090.0;
  in.cx_px = 1021.3;
  in.cy_px = 770.6;
  in.distortion = std::move(distortion);
  return in;
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Full-size pixel u of a point, and u' of the downsampled camera: u = F u' + floor(F / 2).
void ExpectBlockCentres(const CameraIntrinsics& full, int factor, double max_angle_rad) {
  const Camera big = Camera::Create(full, "full");
  const Camera small = Camera::Create(DownsampledIntrinsics(full, factor, "small"), "small");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, max_angle_rad), azimuth(-M_PI, M_PI);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const double t = angle(rng), p = azimuth(rng);
    const Eigen::Vector3d ray(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
    const auto u = big.Project(ray);
    const auto u_small = small.Project(ray);
    ASSERT_EQ(u.has_value(), u_small.has_value());
    if (!u) continue;
    const Eigen::Vector2d expected = (*u - Eigen::Vector2d::Constant(factor / 2)) / factor;
    EXPECT_NEAR((*u_small - expected).norm(), 0.0, 1e-9) << ToString(full.model) << " F " << factor;
    const auto back = small.Unproject(expected);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR((*back - ray.normalized()).norm(), 0.0, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(DownsampledIntrinsics, EveryModelSeesAPointWhereTheFullCameraDoes) {
  EXPECT_EQ(BlockPixelOffset(1), 0);
  EXPECT_EQ(BlockPixelOffset(2), 1);
  EXPECT_EQ(BlockPixelOffset(3), 1);  // the centre
  EXPECT_EQ(BlockPixelOffset(4), 2);
  for (int factor : {1, 2, 3, 4}) {
    ExpectBlockCentres(Perspective(CameraModel::kPinhole, {}), factor, 0.7);
    ExpectBlockCentres(Perspective(CameraModel::kOpenCV, {-0.06, 0.01, 0.001, -0.0005, 0.002}), factor, 0.7);
    ExpectBlockCentres(Perspective(CameraModel::kFisheye, {0.02, -0.003, 0.001, 0.0}), factor, 1.2);
  }
}

TEST(DownsampledIntrinsics, SizesDropThePartialBlocks) {
  const CameraIntrinsics small = DownsampledIntrinsics(Perspective(CameraModel::kPinhole, {}), 2, "c");
  EXPECT_EQ(small.width_px, 1024);
  EXPECT_EQ(small.height_px, 768);
  EXPECT_EQ(DownsampledSize(1537, 4), 384);
}

TEST(DownsampledIntrinsics, BadFactorsAndImagesNameTheProblem) {
  const CameraIntrinsics in = Perspective(CameraModel::kPinhole, {});
  EXPECT_NE(MessageOf([&] { DownsampledIntrinsics(in, 0, "cameras.left"); }).find("--image-downsample 0 is outside 1..8"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] { DownsampledIntrinsics(in, 9, "cameras.left"); }).find("outside 1..8"), std::string::npos);
  CameraIntrinsics tiny = in;
  tiny.width_px = 3;
  EXPECT_NE(MessageOf([&] { DownsampledIntrinsics(tiny, 4, "cameras.left"); }).find("cameras.left: the image, 3 x 1537"),
            std::string::npos);
  CameraIntrinsics pano;
  pano.model = CameraModel::kEquirectangular;
  pano.width_px = 2 * 720;
  pano.height_px = 720;
  EXPECT_NE(MessageOf([&] { DownsampledIntrinsics(pano, 2, "cameras.pano"); }).find("cameras.pano: an equirectangular"),
            std::string::npos);
  EXPECT_EQ(DownsampledIntrinsics(pano, 1, "cameras.pano").width_px, 1440);
}

TEST(DownsampleForPixelAngle, TheLargestFactorWhosePixelsSpanAtMostTheAngle) {
  // Two processed pixels per row of a 512-row dome: pi / 1024 rad. F <= angle * fx.
  const double angle = M_PI / 1024.0;
  CameraIntrinsics in = Perspective(CameraModel::kOpenCV, {-0.06, 0.01, 0, 0, 0});
  in.fx_px = in.fy_px = 1024.0;  // 3.14 -> 3
  EXPECT_EQ(DownsampleForPixelAngle(in, angle), 3);
  in.fx_px = in.fy_px = 320.0;  // 0.98 -> 1 (never below)
  EXPECT_EQ(DownsampleForPixelAngle(in, angle), 1);
  in.fx_px = 2000.0;  // max(fx, fy): 6.1 -> 6
  in.fy_px = 1900.0;
  EXPECT_EQ(DownsampleForPixelAngle(in, angle), 6);
  in.fx_px = in.fy_px = 1e5;  // clamped
  EXPECT_EQ(DownsampleForPixelAngle(in, angle), kMaxImageDownsample);
  CameraIntrinsics pano;
  pano.model = CameraModel::kEquirectangular;
  pano.width_px = 8192;
  pano.height_px = 4096;
  EXPECT_EQ(DownsampleForPixelAngle(pano, angle), 1);
  EXPECT_THROW(DownsampleForPixelAngle(in, 0.0), InputError);
  EXPECT_THROW(DownsampleForPixelAngle(in, std::nan("")), InputError);
}

TEST(DownsampleBlocks, EachBlockKeepsItsPickedPixelExactly) {
  LinearImage full(13, 7);
  for (int y = 0; y < 7; ++y) {
    for (int x = 0; x < 13; ++x) {
      for (int c = 0; c < 3; ++c) full.At(x, y, c) = 0.5f + 0.25f * x - 0.125f * y + c;
    }
  }
  for (int factor : {2, 3}) {
    const LinearImage small = DownsampleBlocks(full, factor);
    ASSERT_EQ(small.width_px, 13 / factor);
    ASSERT_EQ(small.height_px, 7 / factor);
    for (int y = 0; y < small.height_px; ++y) {
      for (int x = 0; x < small.width_px; ++x) {
        const int xp = factor * x + factor / 2, yp = factor * y + factor / 2;
        for (int c = 0; c < 3; ++c) EXPECT_EQ(small.At(x, y, c), full.At(xp, yp, c));
      }
    }
  }
}

TEST(DownsampleBlocks, AClippedPixelClipsItsBlockInItsChannel) {
  LinearImage full(4, 4);
  full.saturated[full.PixelIndex(3, 0)] = kSaturatedG;
  full.saturated[full.PixelIndex(2, 1)] = kSaturatedR;
  full.saturated[full.PixelIndex(0, 3)] = kSaturatedB;
  const LinearImage small = DownsampleBlocks(full, 2);
  EXPECT_EQ(small.saturated[small.PixelIndex(1, 0)], kSaturatedG | kSaturatedR);
  EXPECT_EQ(small.saturated[small.PixelIndex(0, 0)], 0);
  EXPECT_EQ(small.saturated[small.PixelIndex(0, 1)], kSaturatedB);
  EXPECT_EQ(small.saturated[small.PixelIndex(1, 1)], 0);
}

TEST(DownsampleBlocks, TheFlatFieldIsPickedAtTheSamePixels) {
  FlatField full;
  full.width_px = 4;
  full.height_px = 2;
  full.rgb = {1, 1, 1, 3, 3, 3, 2, 2, 2, 2, 2, 2, 1, 1, 1, 3, 3, 3, 4, 4, 4, 8, 8, 8};
  const FlatField small = DownsampleBlocks(full, 2);
  ASSERT_EQ(small.rgb.size(), 6u);
  EXPECT_FLOAT_EQ(small.rgb[0], 3.0f);  // pixel (1, 1) of block 0
  EXPECT_FLOAT_EQ(small.rgb[3], 8.0f);  // pixel (3, 1) of block 1
}

// Reading at 1/F while copying the decoded values gives what picking from the full-size image
// gives, to the bit; the bit-depth check still covers the pixels of no block.
TEST(ReadImageDownsampled, IsTheFullSizeImagePickedAndTheMarginIsStillChecked) {
  cv::Mat bgr(9, 11, CV_16UC3);
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) bgr.at<cv::Vec3w>(y, x) = cv::Vec3w(37 * x + y, 100 + 13 * y, 7 * x * y % 4000);
  }
  bgr.at<cv::Vec3w>(2, 5) = cv::Vec3w(4095, 10, 10);  // clipped blue, not at a picked pixel of F = 2
  const std::filesystem::path path = test::ScratchDir() / "downsampled_read.png";
  ASSERT_TRUE(cv::imwrite(path.string(), bgr));
  ReadImageOptions options;
  options.bit_depth = 12;
  const RawImage full = ReadImage(path, options);
  for (int factor : {2, 3, 4}) {
    options.downsample = factor;
    const RawImage small = ReadImage(path, options);
    const LinearImage picked = DownsampleBlocks(full.stored, factor);
    ASSERT_EQ(small.stored.width_px, picked.width_px);
    ASSERT_EQ(small.stored.height_px, picked.height_px);
    EXPECT_EQ(small.stored.rgb, picked.rgb) << factor;
    EXPECT_EQ(small.stored.saturated, picked.saturated) << factor;
  }
  const RawImage by4 = ReadImage(path, options);  // F = 4: pixel (5, 2) is in block (1, 0)
  EXPECT_EQ(by4.stored.saturated[1], kSaturatedB);
  EXPECT_EQ(by4.stored.saturated[0], 0);
  options.downsample = 2;  // block (2, 1) of a 5-block row
  EXPECT_EQ(ReadImage(path, options).stored.saturated[1 * 5 + 2], kSaturatedB);
  bgr.at<cv::Vec3w>(8, 10) = cv::Vec3w(5000, 0, 0);  // above 12 bits, in the last row: no block
  ASSERT_TRUE(cv::imwrite(path.string(), bgr));
  EXPECT_THROW(ReadImage(path, options), InputError);
  options.downsample = 0;
  EXPECT_THROW(ReadImage(path, options), InputError);
}

TEST(UpsampleLabels, EveryPixelTakesItsBlocksLabelAndTheMarginIsNotSky) {
  const std::vector<std::uint8_t> small = {1, 2, 3, 4, 5, 6};  // 3 x 2 at F = 2 of 7 x 5
  const std::vector<std::uint8_t> full = UpsampleLabels(small, 2, 7, 5);
  ASSERT_EQ(full.size(), 35u);
  EXPECT_EQ(full[0], 1);
  EXPECT_EQ(full[1 * 7 + 1], 1);
  EXPECT_EQ(full[0 * 7 + 5], 3);
  EXPECT_EQ(full[3 * 7 + 2], 5);
  EXPECT_EQ(full[0 * 7 + 6], 0);  // column 6 belongs to no block
  EXPECT_EQ(full[4 * 7 + 0], 0);  // nor does row 4
  EXPECT_THROW(UpsampleLabels(small, 2, 8, 5), std::invalid_argument);
}

}  // namespace
}  // namespace skydome
