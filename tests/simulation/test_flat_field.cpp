// Vignetting and its flat-field: the cos^4 law in closed form (an independent formula: the field
// angle from the pixel's distance and the corner angle), exact inversion, symmetry, bad options.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/simulation/flat_field.hpp"

namespace skydome {
namespace {

TEST(FlatField, StrengthOneIsTheCosFourthLaw) {
  VignettingOptions o;
  o.strength = 1.0;
  o.corner_angle_deg = 40.0;
  const int w = 61, h = 41;
  const FlatField flat = MakeFlatField(w, h, o);
  // A pinhole whose corners are 40° off axis has focal length f = half-diagonal / tan(40°).
  const double half_diag = std::hypot((w - 1) / 2.0, (h - 1) / 2.0);
  const double f_px = half_diag / std::tan(40.0 * std::numbers::pi / 180.0);
  double worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double theta = std::atan(std::hypot(x - (w - 1) / 2.0, y - (h - 1) / 2.0) / f_px);
      const double cos4 = std::pow(std::cos(theta), 4);
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(flat.At(x, y, c) - cos4));
    }
  EXPECT_LT(worst, 1e-6);
  EXPECT_FLOAT_EQ(flat.At(30, 20, 1), 1.0f);                                                  // the centre
  EXPECT_NEAR(flat.At(0, 0, 0), std::pow(std::cos(40.0 * std::numbers::pi / 180), 4), 1e-7);  // a corner
}

TEST(FlatField, DivisionUndoesTheVignettingItDescribes) {
  VignettingOptions o;
  o.strength = 0.7;
  o.channel_scale = {1.2, 1.0, 0.8};
  const int w = 64, h = 48;
  const FlatField flat = MakeFlatField(w, h, o);
  double worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const double vignetted = 1000.0 * VignettingFactor(x, y, w, h, c, o);
        worst = std::max(worst, std::abs(vignetted / flat.At(x, y, c) / 1000.0 - 1.0));
      }
  EXPECT_LT(worst, 1e-6);
  // Red darkens more than green, green more than blue.
  EXPECT_LT(flat.At(0, 0, 0), flat.At(0, 0, 1));
  EXPECT_LT(flat.At(0, 0, 1), flat.At(0, 0, 2));
}

TEST(FlatField, IsSymmetricAboutTheCentre) {
  const VignettingOptions o;
  const int w = 20, h = 11;
  const FlatField flat = MakeFlatField(w, h, o);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      EXPECT_EQ(flat.At(x, y, 1), flat.At(w - 1 - x, y, 1));
      EXPECT_EQ(flat.At(x, y, 1), flat.At(x, h - 1 - y, 1));
    }
}

TEST(FlatField, OffOrZeroStrengthIsOne) {
  VignettingOptions o;
  o.enabled = false;
  for (float f : MakeFlatField(7, 5, o).factor) EXPECT_EQ(f, 1.0f);
  o.enabled = true;
  o.strength = 0.0;
  for (float f : MakeFlatField(7, 5, o).factor) EXPECT_EQ(f, 1.0f);
  const FlatField one = MakeFlatField(1, 1, VignettingOptions{});
  EXPECT_EQ(one.factor.size(), 3u);
  EXPECT_EQ(one.At(0, 0, 2), 1.0f);
}

TEST(FlatField, MiscalibrationIsExactAtTheCentreAndOffAtTheCorners) {
  const int w = 41, h = 21;
  const FlatField truth = MakeFlatField(w, h, VignettingOptions{});
  const FlatField off = MiscalibratedFlatField(truth, 0.05);
  EXPECT_EQ(off.At(20, 10, 1), truth.At(20, 10, 1));
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{0, 0}, {40, 0}, {0, 20}, {40, 20}})
    EXPECT_NEAR(off.At(x, y, 0) / truth.At(x, y, 0), 1.05, 1e-6);
  // Half-way along the diagonal: rho = 1/2, 1 + 0.05 / 4.
  EXPECT_NEAR(off.At(10, 5, 2) / truth.At(10, 5, 2), 1.0125, 1e-6);
  EXPECT_EQ(MiscalibratedFlatField(truth, 0.0).factor, truth.factor);
  EXPECT_THROW(MiscalibratedFlatField(truth, -1.0), InputError);
  EXPECT_THROW(MiscalibratedFlatField(truth, std::nan("")), InputError);
}

TEST(FlatField, BadOptionsNameTheField) {
  VignettingOptions o;
  o.strength = -0.1;
  try {
    MakeFlatField(8, 8, o);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vignetting.strength"), std::string::npos) << e.what();
  }
  o = VignettingOptions{};
  o.corner_angle_deg = 90.0;
  EXPECT_THROW(MakeFlatField(8, 8, o), InputError);
  o = VignettingOptions{};
  o.channel_scale[2] = std::nan("");
  EXPECT_THROW(MakeFlatField(8, 8, o), InputError);
  EXPECT_THROW(MakeFlatField(0, 8, VignettingOptions{}), InputError);
}

}  // namespace
}  // namespace skydome
