// PreviewWhite and RelativeDifferenceRgb (simulation/dome_previews.hpp): the colours checked
// against the scale written out here, the sun cap, the unobserved dimming and the bad inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "skydome/core/error.hpp"
#include "skydome/simulation/dome_previews.hpp"

namespace skydome {
namespace {

Dome Uniform(int height, float value) {
  Dome dome(DomeGrid::FromHeight(height));
  for (int y = 0; y < height; ++y) {
    if (dome.grid.UpperHemisphereShare(y) == 0) continue;
    for (int x = 0; x < dome.grid.width_px; ++x) dome.Set(x, y, Eigen::Vector3f::Constant(value));
  }
  return dome;
}

TEST(DomePreviews, WhiteIsThe99thPercentileOfTheUpperHemisphere) {
  EXPECT_FLOAT_EQ(PreviewWhite(Uniform(16, 2.5f)), 2.5f);
  EXPECT_DOUBLE_EQ(PreviewWhite(Uniform(16, 0.0f)), 1.0);
  Dome peak = Uniform(16, 1.0f);
  peak.Set(3, 3, Eigen::Vector3f::Constant(1000.0f));  // one pixel of 256: above the 99th percentile
  EXPECT_FLOAT_EQ(PreviewWhite(peak), 1.0f);
}

TEST(DomePreviews, DivergingScaleSunCapUnobservedAndBelowHorizon) {
  const Dome truth = Uniform(16, 1.0f);
  const Dome darker = Uniform(16, 0.75f);  // -25 %: half of the 50 % full scale
  DifferenceMapInputs inputs;
  inputs.sun_dir_enu = Eigen::Vector3d(0, 0, 1);  // the zenith: row 0
  inputs.sun_exclusion_deg = 3.0;
  inputs.observed.assign(truth.grid.PixelCount(), 1);
  const int w = truth.grid.width_px;
  inputs.observed[4 * w + 7] = 0;
  const std::vector<float> rgb = RelativeDifferenceRgb(darker, truth, inputs);
  const auto at = [&](int x, int y, int c) { return rgb[3 * (y * w + x) + c]; };
  EXPECT_FLOAT_EQ(at(5, 4, 0), 0.5f);  // blue: (1 - t, 1 - t, 1), t = 0.25 / 0.5
  EXPECT_FLOAT_EQ(at(5, 4, 1), 0.5f);
  EXPECT_FLOAT_EQ(at(5, 4, 2), 1.0f);
  EXPECT_FLOAT_EQ(at(7, 4, 2), 0.5f);  // unobserved: half brightness
  EXPECT_FLOAT_EQ(at(0, 0, 0), 1.0f);  // the zenith row is the sun's cap: yellow
  EXPECT_FLOAT_EQ(at(0, 0, 2), 0.0f);
  EXPECT_FLOAT_EQ(at(5, 15, 2), 0.0f);  // the nadir row: black
  const std::vector<float> same = RelativeDifferenceRgb(truth, truth, inputs);
  EXPECT_FLOAT_EQ(same[3 * (4 * w + 5) + 1], 1.0f);  // no difference: white
}

TEST(DomePreviews, BadInputsThrow) {
  const Dome truth = Uniform(16, 1.0f);
  EXPECT_THROW(RelativeDifferenceRgb(Uniform(8, 1.0f), truth, {}), InputError);
  DifferenceMapInputs inputs;
  inputs.observed.assign(3, 1);
  EXPECT_THROW(RelativeDifferenceRgb(truth, truth, inputs), InputError);
}

}  // namespace
}  // namespace skydome
