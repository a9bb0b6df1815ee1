// The whole colour mask: labels by hand on a small scene, masks written as PNG and read back with
// OpenCV, determinism across thread counts, bad inputs, and the real HDR photo MtTamWest.exr.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/segmentation/horizon.hpp"
#include "skydome/segmentation/sky_mask.hpp"
#include "skydome/segmentation/sky_regime.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

void Fill(LinearImage& image, int x0, int y0, int x1, int y1, float r, float g, float b) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      image.At(x, y, 0) = r;
      image.At(x, y, 1) = g;
      image.At(x, y, 2) = b;
    }
}

// 8-bit values: blue sky on top, a white cloud, brick walls below with a 3x3 window reflection
// of sky colour, and a dark shadow.
LinearImage StreetScene() {
  LinearImage image(120, 90);
  Fill(image, 0, 0, 120, 40, 50.f, 100.f, 220.f);   // blue sky
  Fill(image, 70, 5, 110, 25, 230.f, 230.f, 230.f);  // cloud (grey)
  Fill(image, 0, 40, 120, 90, 150.f, 80.f, 50.f);    // brick
  Fill(image, 30, 60, 33, 63, 60.f, 110.f, 200.f);   // window reflecting the sky
  Fill(image, 80, 70, 100, 80, 2.f, 2.f, 3.f);       // shadow
  return image;
}

TEST(SkyMask, StreetSceneLabels) {
  const LinearImage image = StreetScene();
  const SkyMask mask = ComputeColourSkyMask(image, MaskInputs{});
  EXPECT_EQ(mask.LabelAt(10, 10), MaskLabel::kBlueSky);
  EXPECT_EQ(mask.LabelAt(90, 15), MaskLabel::kCloud);
  EXPECT_EQ(mask.LabelAt(10, 50), MaskLabel::kNotSky);
  EXPECT_EQ(mask.ReasonAt(10, 50), MaskReason::kColour);
  EXPECT_EQ(mask.ReasonAt(31, 61), MaskReason::kMorphology);
  EXPECT_EQ(mask.ReasonAt(90, 75), MaskReason::kDark);
  EXPECT_EQ(mask.label_counts[2], static_cast<std::size_t>(120 * 40 - 40 * 20));
  EXPECT_EQ(mask.label_counts[1], static_cast<std::size_t>(40 * 20));
  EXPECT_EQ(mask.reason_counts[static_cast<int>(MaskReason::kMorphology)], 9u);
  EXPECT_EQ(mask.reason_counts[static_cast<int>(MaskReason::kDark)], 200u);
  std::size_t total = 0;
  for (auto c : mask.reason_counts) total += c;
  EXPECT_EQ(total, image.PixelCount());
}

TEST(SkyMask, BlueLightCountsForTheRegimeSwitch) {
  LinearImage image = StreetScene();
  Fill(image, 80, 70, 100, 80, 2.f, 4.f, 10.f);  // the shadow, blue but below the 5 % floor (12.75)
  for (int x = 0; x < 10; ++x) image.saturated[x] = 1;  // ten clipped blue-sky pixels
  SkyMaskOptions options;
  const SkyMask mask = ComputeColourSkyMask(image, MaskInputs{}, options);
  // Lit: every pixel (no elevations given) but the clipped ones. Blue light: the blue sky (less
  // the cloud and the clipped pixels) and the window, whatever c_min, bloom and the opening did.
  EXPECT_EQ(mask.lit_pixels, image.PixelCount() - 10);
  EXPECT_EQ(mask.blue_light_pixels, static_cast<std::size_t>(120 * 40 - 40 * 20 - 10 + 9));
  options.blue_light_floor_fraction = 0.0;
  EXPECT_EQ(ComputeColourSkyMask(image, MaskInputs{}, options).blue_light_pixels,
            static_cast<std::size_t>(120 * 40 - 40 * 20 - 10 + 9 + 200));
  options.blue_light_floor_fraction = 1.0;
  EXPECT_THROW(ComputeColourSkyMask(image, MaskInputs{}, options), InputError);
}

TEST(SkyMask, CMinReadsStoredValuesThroughExposureAndFlatField) {
  // A dim blue pixel whose radiance is large (short exposure) but whose DN is small: dark.
  LinearImage image(1, 2);
  image.rgb = {500.f, 1000.f, 2000.f, 500.f, 1000.f, 2000.f};
  ExposureSettings settings;
  settings.exposure_s = 0.002;  // DN = radiance * 0.002: (1, 2, 4) < c_min = 5.1
  FlatField flat;
  flat.width_px = 1;
  flat.height_px = 2;
  flat.rgb = {1.f, 1.f, 1.f, 2.f, 2.f, 2.f};  // not a real flat-field (> 1), doubles the DN
  SkyMaskOptions options;
  options.morphology.min_component_fraction = 0.0;
  options.morphology.opening_radius_px = 0;
  options.sky.c_min_fraction = 6.0 / 255.0;  // c_min 6: first pixel 4 DN, second 8 DN
  const SkyMask mask =
      ComputeColourSkyMask(image, MaskInputsFor(255.0, settings, &flat), options);
  EXPECT_EQ(mask.ReasonAt(0, 0), MaskReason::kDark);
  EXPECT_EQ(mask.LabelAt(0, 1), MaskLabel::kBlueSky);
}

TEST(SkyMask, ColourTestsReadTheCameraWhiteBalanceAndCMinFollowsTheBitDepth) {
  // A camera's white balance is the gains that make a neutral surface store equal values (as a
  // raw converter's multipliers do). With gains (1.5, 1, 2) a white cloud stores (200, 200, 200)
  // at 8 bits; its relative radiance (133.3, 200, 100) is not neutral: read as it is, eq. 1's
  // ratio would be (133.3 - 100) / 100 = +0.33, above c_b = 0.2. Times the gains it is grey, so
  // cloud. Its DN maximum (200) is what c_min sees.
  ExposureSettings settings;
  settings.white_balance = {1.5, 1.0, 2.0};
  LinearImage image(2, 1);
  image.rgb = {400.f / 3.f, 200.f, 100.f, 16.f / 3.f, 8.f, 4.f};  // the second: DN (8, 8, 8)
  SkyMaskOptions options;
  options.morphology.opening_radius_px = 0;
  options.morphology.min_component_fraction = 0.0;
  options.sky.c_b = 0.2;
  options.sky.c_min_fraction = 0.02;  // 5.1 DN at 8 bits, 81.9 at 12
  const SkyMask eight =
      ComputeColourSkyMask(image, MaskInputsFor(FullScaleDn(8, std::nullopt), settings, nullptr),
                           options);
  EXPECT_EQ(eight.LabelAt(0, 0), MaskLabel::kCloud);
  EXPECT_EQ(eight.LabelAt(1, 0), MaskLabel::kCloud);  // 8 DN > 5.1
  // Without the gains (a MaskInputs that takes the radiance as neutral) the cloud fails c_b.
  MaskInputs neutral = MaskInputsFor(FullScaleDn(8, std::nullopt), settings, nullptr);
  neutral.white_balance = {1.0, 1.0, 1.0};
  EXPECT_EQ(ComputeColourSkyMask(image, neutral, options).ReasonAt(0, 0), MaskReason::kColour);
  // The same numbers from a 12-bit camera are 16 times darker relative to full scale.
  const SkyMask twelve =
      ComputeColourSkyMask(image, MaskInputsFor(FullScaleDn(12, std::nullopt), settings, nullptr),
                           options);
  EXPECT_EQ(twelve.LabelAt(0, 0), MaskLabel::kCloud);   // 200 DN > 81.9
  EXPECT_EQ(twelve.ReasonAt(1, 0), MaskReason::kDark);  // 8 DN < 81.9
}

TEST(SkyMask, GreyToleranceComesFromFullScaleAndScales) {
  // R exceeds B by 0.5 DN at 12 bits (radiance 0.25 at unit-2 scale): within 0.4 % of 4095 = 16 DN.
  LinearImage image(1, 1);
  image.rgb = {1000.25f, 1000.f, 1000.f};
  MaskInputs inputs = MaskInputsFor(4095.0, ExposureSettings{}, nullptr);
  SkyMaskOptions options;
  options.morphology.opening_radius_px = 0;
  options.sky.c_min_fraction = 0.04;  // 1000 DN is above 4 % of 4095
  options.sky.grey_noise_fraction = 0.004;
  EXPECT_EQ(ComputeColourSkyMask(image, inputs, options).LabelAt(0, 0), MaskLabel::kCloud);
  options.sky.grey_noise_fraction = 0.0;
  EXPECT_EQ(ComputeColourSkyMask(image, inputs, options).ReasonAt(0, 0), MaskReason::kColour);
}

TEST(SkyMask, PngReadsBackWithTheSameValues) {
  const SkyMask mask = ComputeColourSkyMask(StreetScene(), MaskInputs{});
  const std::string path = test::ScratchPath("masks/images/street.png");
  WriteMaskPng(path, mask);
  const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.type(), CV_8UC1);
  ASSERT_EQ(back.cols, 120);
  ASSERT_EQ(back.rows, 90);
  for (int y = 0; y < back.rows; ++y)
    for (int x = 0; x < back.cols; ++x)
      ASSERT_EQ(back.at<std::uint8_t>(y, x), mask.labels[y * 120 + x]);
  // No temporary file left beside it.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::ScratchDir() / "masks/images")) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
  WriteMaskPreviewPng(test::ScratchPath("street_preview.png"), mask, nullptr);
  const cv::Mat preview = cv::imread(test::ScratchPath("street_preview.png"), cv::IMREAD_COLOR);
  ASSERT_EQ(preview.cols, 120);
  EXPECT_EQ(preview.at<cv::Vec3b>(10, 10), cv::Vec3b(255, 110, 40));  // blue sky, BGR
}

TEST(SkyMask, UnwritablePathIsAProcessingErrorAndLeavesNothing) {
  const SkyMask mask = ComputeColourSkyMask(StreetScene(), MaskInputs{});
  const std::string blocker = test::WriteScratch("not_a_folder", "x");
  const std::filesystem::path path = std::filesystem::path(blocker) / "mask.png";
  EXPECT_THROW(WriteMaskPng(path, mask), ProcessingError);
  EXPECT_THROW(WriteMaskPreviewPng(path, mask), ProcessingError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(SkyMask, SameMaskWhateverTheThreadCount) {
  LinearImage image(301, 207);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) {
    image.rgb[i] = static_cast<float>((i * 2654435761u) % 256);  // a deterministic jumble
  }
  for (std::size_t i = 0; i < image.PixelCount(); i += 97) image.saturated[i] = kSaturatedG;
  Fill(image, 0, 0, 301, 80, 50.f, 100.f, 220.f);  // and a sky the morphology keeps
  // A small bloom, so that the band survives the clipped pixels scattered every 97 pixels.
  SkyMaskOptions morph_options;
  morph_options.bloom_radius_px = 4;
  morph_options.sky.c_min_fraction = 0.04;
  morph_options.morphology.opening_radius_px = 1;
  morph_options.morphology.min_component_fraction = 0.0005;
  morph_options.morphology.closing_radius_px = 2;
  SkyMaskOptions raw_options = morph_options;  // without morphology the jumble keeps its pixels
  raw_options.morphology.opening_radius_px = 0;
  raw_options.morphology.min_component_fraction = 0.0;
  raw_options.morphology.closing_radius_px = 0;
  for (const SkyMaskOptions& options : {morph_options, raw_options}) {
    SkyMask one, many;
    {
      tbb::global_control control(tbb::global_control::max_allowed_parallelism, 1);
      one = ComputeColourSkyMask(image, MaskInputs{}, options);
    }
    {
      tbb::global_control control(tbb::global_control::max_allowed_parallelism, 8);
      many = ComputeColourSkyMask(image, MaskInputs{}, options);
    }
    EXPECT_EQ(one.labels, many.labels);
    EXPECT_EQ(one.reasons, many.reasons);
    EXPECT_GT(one.SkyCount(), 5000u);  // the sky band between blooms of the clipped pixels
    const SkyMask again = ComputeColourSkyMask(image, MaskInputs{}, options);
    EXPECT_EQ(again.labels, one.labels);
  }
}

TEST(SkyMask, BadInputsAreNamed) {
  LinearImage image = StreetScene();
  image.rgb[3 * (2 * 120 + 7) + 1] = std::nanf("");
  try {
    ComputeColourSkyMask(image, MaskInputs{});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(7, 2)"), std::string::npos) << e.what();
  }
  image = StreetScene();
  MaskInputs inputs;
  inputs.full_scale_dn = 0.0;
  EXPECT_THROW(ComputeColourSkyMask(image, inputs), InputError);
  inputs = {};
  inputs.dn_per_radiance[2] = -1.0;
  EXPECT_THROW(ComputeColourSkyMask(image, inputs), InputError);
  inputs = {};
  const std::vector<float> flat(5, 1.0f);
  inputs.flat_field_rgb = flat;
  EXPECT_THROW(ComputeColourSkyMask(image, inputs), InputError);
  SkyMaskOptions options;
  options.bloom_radius_px = -2;
  EXPECT_THROW(ComputeColourSkyMask(image, MaskInputs{}, options), InputError);
  options = {};
  options.horizon_deg = std::nan("");
  EXPECT_THROW(ComputeColourSkyMask(image, MaskInputs{}, options), InputError);
  image.saturated.resize(3);
  EXPECT_THROW(ComputeColourSkyMask(image, MaskInputs{}), InputError);
  EXPECT_THROW(WriteMaskPng(test::ScratchPath("empty.png"), SkyMask{}), ProcessingError);
  // Negative radiance (HDR merge noise) reads as 0: dark, no throw.
  LinearImage negative(1, 1);
  negative.rgb = {-1.f, -1.f, -1.f};
  EXPECT_EQ(ComputeColourSkyMask(negative, MaskInputs{}).ReasonAt(0, 0), MaskReason::kDark);
  const SkyMask empty = ComputeColourSkyMask(LinearImage(0, 0), MaskInputs{});
  EXPECT_EQ(empty.SkyCount(), 0u);
}

// MtTamWest.exr (1214 x 732, float, no clipping flagged): clear sky over the top quarter, a
// marine cloud layer near row 210, hills and rock below. Full scale 4: near its brightest values
// (max 4.9, 99.9th percentile 3.2), c_min = 0.16.
class MtTam : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    raw_ = new RawImage(ReadImage(std::string(SKYDOME_SHARED_DATA_DIR) + "/hdr/MtTamWest.exr"));
    inputs_.full_scale_dn = 4.0;
    mask_ = new SkyMask(ComputeColourSkyMask(raw_->stored, inputs_, PhotoOptions()));
  }
  static void TearDownTestSuite() {
    delete mask_;
    delete raw_;
  }
  // The settings the boxes below were checked with, stated: the full scale of this float photo
  // is a guess (4), so the defaults tuned on the 12-bit synthetic segments (c_min 30 % of full
  // scale, set against their auto-exposure) do not carry over to it.
  static SkyMaskOptions PhotoOptions() {
    SkyMaskOptions o;
    o.sky.c_b = 0.2;
    o.sky.c_min_fraction = 0.04;
    o.sky.grey_noise_fraction = 0.004;
    o.bloom_radius_px = 4;
    o.morphology.opening_radius_px = 1;
    o.morphology.min_component_fraction = 0.0005;
    o.morphology.closing_radius_px = 0;
    return o;
  }
  // Share of sky in a box given as fractions of the image.
  static double SkyShare(double x0, double y0, double x1, double y1, bool blue_only = false) {
    const int w = mask_->width_px, h = mask_->height_px;
    std::size_t sky = 0, all = 0;
    for (int y = static_cast<int>(y0 * h); y < static_cast<int>(y1 * h); ++y)
      for (int x = static_cast<int>(x0 * w); x < static_cast<int>(x1 * w); ++x) {
        const MaskLabel label = mask_->LabelAt(x, y);
        sky += blue_only ? label == MaskLabel::kBlueSky : IsSky(label);
        ++all;
      }
    return static_cast<double>(sky) / all;
  }
  static inline RawImage* raw_ = nullptr;
  static inline SkyMask* mask_ = nullptr;
  static inline MaskInputs inputs_;
};

TEST_F(MtTam, UpperSkyIsSkyTerrainIsNot) {
  ASSERT_EQ(mask_->width_px, 1214);
  ASSERT_EQ(mask_->height_px, 732);
  // Clear sky: right of the rock, above the cloud layer.
  EXPECT_GT(SkyShare(0.30, 0.02, 0.95, 0.22), 0.97);
  EXPECT_GT(SkyShare(0.30, 0.02, 0.95, 0.15, true), 0.90);  // and blue, by eq. 2
  // The marine cloud layer: sky by eq. 1, mostly not blue by eq. 2 (display-encoded).
  EXPECT_GT(SkyShare(0.50, 0.27, 0.95, 0.31), 0.95);
  EXPECT_LT(SkyShare(0.50, 0.27, 0.95, 0.31, true), 0.6);
  // Foreground hills and rock.
  EXPECT_LT(SkyShare(0.0, 0.60, 1.0, 0.98), 0.02);
  // The dark rock on the left, its top near row 0.25.
  EXPECT_LT(SkyShare(0.03, 0.35, 0.20, 0.55), 0.02);
  // The top of the whole image is mostly sky.
  EXPECT_GT(SkyShare(0.0, 0.0, 1.0, 0.2), 0.85);
}

// The frozen defaults (tuned on the synthetic 12-bit, auto-exposed segments) on the real photo,
// measured, not tuned: docs/colour_masks.md, "The frozen defaults on a real photograph".
TEST_F(MtTam, FrozenDefaultsOnTheRealPhoto) {
  const SkyRegimeOptions regimes;
  for (double full_scale : {1.0, 4.0}) {
    MaskInputs inputs;
    inputs.full_scale_dn = full_scale;
    for (const SkyRegime regime : {SkyRegime::kClear, SkyRegime::kOvercast}) {
      SkyMaskOptions o;
      o.sky = ColourOptionsFor(regime, regimes);
      SkyMask m = ComputeColourSkyMask(raw_->stored, inputs, o);
      SkyMask* saved = mask_;
      mask_ = &m;
      std::printf("full scale %.0f, %s set: clear sky %.3f (blue %.3f), cloud layer %.3f, hills %.3f, "
                  "rock %.3f, top fifth %.3f; blue light %zu of %zu lit (%.4f): %s regime; dark %zu, "
                  "colour %zu\n",
                  full_scale, ToString(regime).c_str(), SkyShare(0.30, 0.02, 0.95, 0.22),
                  SkyShare(0.30, 0.02, 0.95, 0.15, true), SkyShare(0.50, 0.27, 0.95, 0.31),
                  SkyShare(0.0, 0.60, 1.0, 0.98), SkyShare(0.03, 0.35, 0.20, 0.55),
                  SkyShare(0.0, 0.0, 1.0, 0.2), m.blue_light_pixels, m.lit_pixels,
                  double(m.blue_light_pixels) / double(m.lit_pixels),
                  ToString(ChooseSkyRegime({static_cast<long long>(m.blue_light_pixels),
                                            static_cast<long long>(m.lit_pixels)}, regimes)).c_str(),
                  m.reason_counts[static_cast<int>(MaskReason::kDark)],
                  m.reason_counts[static_cast<int>(MaskReason::kColour)]);
      if (regime == SkyRegime::kClear && full_scale == 1.0) {
        // FullScaleDn's rule for float data (1.0), as skydome run reads this photo: it works.
        EXPECT_GT(SkyShare(0.30, 0.02, 0.95, 0.22), 0.97);
        EXPECT_GT(SkyShare(0.30, 0.02, 0.95, 0.15, true), 0.90);
        EXPECT_LT(SkyShare(0.0, 0.60, 1.0, 0.98), 0.02);
        EXPECT_LT(SkyShare(0.03, 0.35, 0.20, 0.55), 0.02);
        const std::string path = test::ScratchPath("colour_mask_mttam_frozen.png");
        WriteMaskPreviewPng(path, m, &raw_->stored, 800);
        std::printf("preview: %s\n", path.c_str());
      }
      if (regime == SkyRegime::kClear && full_scale == 4.0) {
        // The same photo with full scale 4: c_min 1.2 cuts into the clear sky. A float photo
        // has no full scale, and c_min's meaning with it.
        EXPECT_LT(SkyShare(0.30, 0.02, 0.95, 0.22), 0.8);
      }
      EXPECT_EQ(ChooseSkyRegime({static_cast<long long>(m.blue_light_pixels),
                                 static_cast<long long>(m.lit_pixels)}, regimes),
                SkyRegime::kClear);
      mask_ = saved;
    }
  }
}

TEST_F(MtTam, PreviewAndPngWritten) {
  const std::string path = test::ScratchPath("colour_mask_mttam.png");
  WriteMaskPreviewPng(path, *mask_, &raw_->stored, 800);
  const cv::Mat preview = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(preview.empty());
  EXPECT_EQ(preview.cols, 800);
  EXPECT_EQ(preview.rows, 241);  // 2428 x 732 scaled by 800 / 2428
  std::printf("preview: %s\n", path.c_str());
  for (int r = 0; r < kMaskReasonCount; ++r) {
    std::printf("  %-14s %zu\n", ToString(static_cast<MaskReason>(r)).c_str(),
                mask_->reason_counts[r]);
  }
  std::printf("  cloud %zu blue %zu\n", mask_->label_counts[1], mask_->label_counts[2]);
}

}  // namespace
}  // namespace skydome
