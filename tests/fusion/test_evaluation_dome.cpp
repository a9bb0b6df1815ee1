// Dome measures of `skydome eval` against closed forms: a result (1 + e) T has relative RMSE |e|,
// the sun cap is left out, "observed" follows the coverage, a uniform sky's irradiance is pi L on
// a horizontal plane and pi L / 2 on a facade, and a constant dome resamples to itself.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fusion/evaluation_test_segment.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/evaluation_dome.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

using test::DomeOf;
using test::kRelativeToTruth;
using test::ResultDome;
using test::TruthDome;
using test::TruthRadiance;

constexpr double kPi = std::numbers::pi;
// Domes are float: a value off by (1 + e) carries ~1e-7 of rounding.
constexpr double kFloatTol = 2e-6;

DomeMeasureInputs InputsFor(const Dome& truth, const Eigen::Vector3d& sun = test::TestSunEnu()) {
  DomeMeasureInputs inputs;
  inputs.truth = &truth;
  inputs.relative_to_truth = kRelativeToTruth;
  inputs.sun_dir_enu = sun;
  return inputs;
}

std::vector<float> AllObserved(const DomeGrid& grid) {
  return std::vector<float>(grid.PixelCount(), 1.0f);
}

Dome Uniform(int height, const Eigen::Vector3d& value) {
  return DomeOf(height, [&](const Eigen::Vector3d&, int, int) { return value; });
}

TEST(EvaluationDome, ResultOffByEHasRelativeRmseE) {
  const Dome truth = TruthDome();
  for (double e : {0.1, -0.25, 0.0}) {
    const Dome result = ResultDome(Eigen::Vector3d::Constant(e));
    const DomeMeasures m = MeasureDome(result, AllObserved(result.grid), InputsFor(truth));
    EXPECT_NEAR(m.hemisphere.joint, std::abs(e), kFloatTol) << e;
    ASSERT_TRUE(m.observed.has_value());
    EXPECT_NEAR(m.observed->joint, std::abs(e), kFloatTol) << e;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(m.hemisphere.per_channel[c], std::abs(e), kFloatTol);
      EXPECT_NEAR(m.observed->per_channel[c], std::abs(e), kFloatTol);
    }
    EXPECT_FALSE(m.resampled);
  }
}

TEST(EvaluationDome, PerChannelErrorsGiveTheJointByTheFormula) {
  // T_c = k_c s(w) with k = (0.9, 1.0, 1.3) (TruthRadiance), D_c = (1 + e_c) T_c, so
  // sum w |D - T|^2 / sum w |T|^2 = sum_c e_c^2 k_c^2 A / sum_c k_c^2 A with A = sum w s^2.
  const Eigen::Vector3d k(0.9, 1.0, 1.3);
  const Eigen::Vector3d e(0.1, -0.2, 0.05);
  const double expected = std::sqrt((e.array().square() * k.array().square()).sum() /
                                    k.array().square().sum());
  const Dome truth = TruthDome();
  const Dome result = ResultDome(e);
  const DomeMeasures m = MeasureDome(result, AllObserved(result.grid), InputsFor(truth));
  EXPECT_NEAR(m.hemisphere.joint, expected, kFloatTol);
  EXPECT_NEAR(m.observed->joint, expected, kFloatTol);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.hemisphere.per_channel[c], std::abs(e[c]), kFloatTol);
}

TEST(EvaluationDome, HemisphereWeightsSumToTwoPiLessTheSunCap) {
  // Without a cap: exactly 2 pi (docs/dome_grid.md), odd and even heights.
  for (int h : {32, 33}) {
    const auto w = HemisphereWeightsSr(DomeGrid::FromHeight(h), Eigen::Vector3d::UnitZ(), 0.0);
    double sum = 0;
    for (double v : w) sum += v;
    EXPECT_NEAR(sum, 2 * kPi, 1e-9) << h;
  }
  // A 10 deg cap around a sun 50 deg from the zenith removes 2 pi (1 - cos 10 deg) sr: whole
  // pixels go by their centres (~1e-4 sr each at H = 256, ~950 of them), so the removed area is
  // the cap's to a small share of the ~90 pixels on its rim.
  const DomeGrid grid = DomeGrid::FromHeight(256);
  const auto w = HemisphereWeightsSr(grid, EnuFromZenithAzimuth(50 * kPi / 180, 1.0), 10.0);
  double sum = 0;
  for (double v : w) sum += v;
  const double cap = 2 * kPi * (1 - std::cos(10 * kPi / 180));
  EXPECT_NEAR(2 * kPi - sum, cap, 0.03 * cap);
}

TEST(EvaluationDome, AResultWrongOnlyInsideTheSunCapHasRmseZero) {
  constexpr int kH = 128;  // 1.4 deg rows: several pixel centres lie inside a 3 deg cap
  const DomeGrid grid = DomeGrid::FromHeight(kH);
  const Eigen::Vector3d sun = grid.DirectionEnu(40.0, 30.0);
  const Dome truth = DomeOf(kH, [](const Eigen::Vector3d& d, int, int) { return TruthRadiance(d); });
  auto result_wrong_within = [&](double from_deg, double to_deg) {
    return DomeOf(kH, [&](const Eigen::Vector3d& d, int, int) {
      const double angle_deg = std::acos(std::clamp(d.dot(sun), -1.0, 1.0)) * 180 / kPi;
      const double wrong = (angle_deg >= from_deg && angle_deg < to_deg) ? 10.0 : 1.0;
      return Eigen::Vector3d((wrong * TruthRadiance(d).array() / kRelativeToTruth.array()).matrix());
    });
  };
  const Dome inside = result_wrong_within(0.0, 2.9);
  const DomeMeasures m_inside = MeasureDome(inside, AllObserved(grid), InputsFor(truth, sun));
  EXPECT_NEAR(m_inside.hemisphere.joint, 0.0, kFloatTol);
  EXPECT_NEAR(m_inside.observed->joint, 0.0, kFloatTol);
  // The test's own check that the cap really held wrong pixels, and that just outside counts.
  const DomeMeasures m_no_cap = [&] {
    DomeMeasureInputs inputs = InputsFor(truth, sun);
    inputs.sun_exclusion_deg = 0.0;
    return MeasureDome(inside, AllObserved(grid), inputs);
  }();
  EXPECT_GT(m_no_cap.hemisphere.joint, 0.01);
  const DomeMeasures m_outside =
      MeasureDome(result_wrong_within(3.1, 4.5), AllObserved(grid), InputsFor(truth, sun));
  EXPECT_GT(m_outside.hemisphere.joint, 0.01);
}

TEST(EvaluationDome, ObservedUsesTheCoverage) {
  // Uniform truth, the sun at the zenith (its cap is symmetric); the result is exact on the west
  // half (columns 0..H-1, observed) and 30 % high on the east half (not observed). The two halves
  // weigh the same (column 0 and column W-1 count half each), so the hemisphere RMSE is
  // 0.3 sqrt(1/2).
  constexpr int kH = 32;
  const Eigen::Vector3d level(1.0, 2.0, 3.0);
  const Dome truth = Uniform(kH, level);
  const Dome result = DomeOf(kH, [&](const Eigen::Vector3d&, int x, int) {
    const double f = x < kH ? 1.0 : 1.3;
    return Eigen::Vector3d((f * level.array() / kRelativeToTruth.array()).matrix());
  });
  std::vector<float> coverage(result.grid.PixelCount(), 0.0f);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kH; ++x) coverage[std::size_t(y) * 2 * kH + x] = 2.5f;
  }
  const DomeMeasures m = MeasureDome(result, coverage, InputsFor(truth, Eigen::Vector3d::UnitZ()));
  ASSERT_TRUE(m.observed.has_value());
  EXPECT_NEAR(m.observed->joint, 0.0, kFloatTol);
  EXPECT_NEAR(m.hemisphere.joint, 0.3 * std::sqrt(0.5), kFloatTol);
  EXPECT_NEAR(m.observed->solid_angle_sr, 0.5 * m.hemisphere.solid_angle_sr, 1e-9);

  // Nothing observed: no observed RMSE, the hemisphere one stays.
  const DomeMeasures none = MeasureDome(result, std::vector<float>(coverage.size(), 0.0f),
                                        InputsFor(truth, Eigen::Vector3d::UnitZ()));
  EXPECT_FALSE(none.observed.has_value());
  EXPECT_NEAR(none.hemisphere.joint, 0.3 * std::sqrt(0.5), kFloatTol);
}

TEST(EvaluationDome, UniformSkyIrradianceMatchesTheClosedForm) {
  // E = pi L on a horizontal plane, pi L / 2 on a vertical one. The grid's quadrature is O(h^2),
  // h = pi / 63 at H = 64: about 2e-3 relative (docs/dome_grid.md bounds the horizontal case).
  constexpr int kH = 64;
  const Eigen::Vector3d l_truth(2.0, 3.0, 4.0);
  const Eigen::Vector3d l_result(2.2, 2.7, 4.0);  // truth units
  const Dome truth = Uniform(kH, l_truth);
  const Dome result = Uniform(kH, (l_result.array() / kRelativeToTruth.array()).matrix());
  const DomeMeasures m = MeasureDome(result, AllObserved(result.grid), InputsFor(truth));
  const IrradianceErrors& i = m.irradiance;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(i.horizontal.truth[c], kPi * l_truth[c], 3e-3 * kPi * l_truth[c]);
    EXPECT_NEAR(i.horizontal.result[c], kPi * l_result[c], 3e-3 * kPi * l_result[c]);
    for (const PlaneIrradianceError* facade : {&i.north, &i.east, &i.south, &i.west}) {
      EXPECT_NEAR(facade->truth[c], kPi * l_truth[c] / 2, 3e-3 * kPi * l_truth[c] / 2);
    }
  }
  // From the closed forms: per channel (pi L_D - pi L_T) / (pi L_T); of the channel means
  // (mean L_D - mean L_T) / mean L_T = (8.9 / 3 - 3) / 3. The same for every plane.
  const Eigen::Vector3d per_channel(0.1, -0.1, 0.0);
  const double of_means = (8.9 / 3 - 3) / 3;
  for (const PlaneIrradianceError* p : {&i.horizontal, &i.north, &i.east, &i.south, &i.west}) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p->rel_err_per_channel[c], per_channel[c], 1e-6);
    EXPECT_NEAR(p->rel_err, of_means, 1e-6);
  }
}

TEST(EvaluationDome, AConstantDomeResamplesToItself) {
  const Eigen::Vector3d level(1.0, 2.0, 3.0);
  const Dome truth = Uniform(32, level);
  for (int h : {64, 17, 9}) {
    const Dome result = Uniform(h, (1.05 * level.array() / kRelativeToTruth.array()).matrix());
    const Dome resampled = ResampleDome(result, truth.grid);
    ASSERT_EQ(resampled.grid.height_px, 32);
    for (int y = 0; y < 16; ++y) {
      for (int x = 0; x < 64; x += 7) {
        EXPECT_NEAR(resampled.At(x, y).x(), result.At(0, 1).x(), 1e-6 * result.At(0, 1).x());
      }
    }
    EXPECT_EQ(resampled.At(5, 20).norm(), 0.0f);  // the lower hemisphere stays zero
    const DomeMeasures m = MeasureDome(result, AllObserved(result.grid), InputsFor(truth));
    EXPECT_TRUE(m.resampled);
    EXPECT_NEAR(m.hemisphere.joint, 0.05, kFloatTol) << h;
    ASSERT_TRUE(m.observed.has_value());
    EXPECT_NEAR(m.observed->joint, 0.05, kFloatTol) << h;
  }
}

TEST(EvaluationDome, ObservedOnAnotherGridNeedsEveryBilinearContributorObserved) {
  const DomeGrid coarse = DomeGrid::FromHeight(16);
  std::vector<float> coverage(coarse.PixelCount(), 1.0f);
  coverage[3 * coarse.width_px + 10] = 0.0f;  // pixel (10, 3) unobserved
  const auto same = ObservedOnGrid(coverage, coarse, coarse);
  EXPECT_EQ(same[3 * coarse.width_px + 10], 0);
  EXPECT_EQ(same[3 * coarse.width_px + 11], 1);

  const DomeGrid fine = DomeGrid::FromHeight(61);  // row and column steps a quarter of coarse's
  const auto observed = ObservedOnGrid(coverage, coarse, fine);
  auto at_direction = [&](const Eigen::Vector3d& d) {
    const Eigen::Vector2d p = fine.PixelFromDirectionEnu(d);
    return observed[std::size_t(std::lround(p.y())) * fine.width_px + std::lround(p.x())];
  };
  EXPECT_EQ(at_direction(coarse.DirectionEnu(10, 3)), 0);    // on the hole
  EXPECT_EQ(at_direction(coarse.DirectionEnu(10.5, 3)), 0);  // half way to its neighbour
  EXPECT_EQ(at_direction(coarse.DirectionEnu(12, 3)), 1);    // two columns away
  EXPECT_EQ(at_direction(coarse.DirectionEnu(10, 5)), 1);    // two rows away
  EXPECT_EQ(observed[std::size_t(40) * fine.width_px + 3], 0);  // below the horizon
}

TEST(EvaluationDome, BadInputsThrow) {
  const Dome truth = TruthDome();
  const Dome other = TruthDome(16);
  const auto weights = HemisphereWeightsSr(truth.grid, Eigen::Vector3d::UnitZ());
  EXPECT_THROW(ComputeRelativeRmse(other, truth, weights), InputError);
  EXPECT_THROW(ComputeRelativeRmse(truth, truth, std::vector<double>(3, 1.0)), InputError);
  EXPECT_THROW(HemisphereWeightsSr(truth.grid, Eigen::Vector3d::Zero()), InputError);
  EXPECT_THROW(HemisphereWeightsSr(truth.grid, Eigen::Vector3d::UnitZ(), 180.0), InputError);
  EXPECT_THROW(HemisphereWeightsSr(DomeGrid{64, 30}, Eigen::Vector3d::UnitZ()), InputError);
  // A truth that is zero: no relative RMSE, no relative irradiance error.
  const Dome zero(truth.grid);
  EXPECT_FALSE(ComputeRelativeRmse(truth, zero, weights).has_value());
  EXPECT_THROW(MeasureDome(truth, {}, InputsFor(zero)), InputError);
  FacadeIrradiance nothing;
  EXPECT_THROW(CompareIrradiance(nothing, nothing), InputError);
  const std::vector<float> nan_coverage(truth.grid.PixelCount(), std::nanf(""));
  EXPECT_THROW(ObservedOnGrid(nan_coverage, truth.grid, truth.grid), InputError);
  EXPECT_THROW(ObservedOnGrid(std::vector<float>(5, 1.0f), truth.grid, truth.grid), InputError);
}

}  // namespace
}  // namespace skydome
