// End to end on the synthetic fixture (build/fixtures/clear_small, ctest fixture
// synth_clear_small): a perfect result made from the truth itself scores no error.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "skydome/core/image_io.hpp"
#include "skydome/fusion/evaluation.hpp"
#include "skydome/sky/dome_io.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;

const fs::path kFixture = fs::path(SKYDOME_BINARY_DIR) / "fixtures" / "clear_small";

class EvaluationFixture : public test::ScratchFolderTest {};

TEST_F(EvaluationFixture, APerfectResultScoresZero) {
  ASSERT_TRUE(fs::exists(kFixture / "truth" / "truth.json"))
      << "run the ctest fixture fixture.synth_clear_small first";
  const nlohmann::json truth = nlohmann::json::parse(std::ifstream(kFixture / "truth" / "truth.json"));
  const fs::path out = Path("out");
  fs::create_directories(out);
  // The result's units are the truth's divided by relative_to_truth.
  Dome dome = ReadDomeExr(kFixture / "truth" / "dome.exr");
  for (std::size_t i = 0; i < dome.rgb.size(); ++i) {
    dome.rgb[i] = float(double(dome.rgb[i]) / truth["relative_to_truth"][i % 3].get<double>());
  }
  WriteDomeExr(out / "dome.exr", dome);
  WriteExrSingleChannel(out / "coverage.exr", dome.grid.width_px, dome.grid.height_px,
                        std::vector<float>(dome.grid.PixelCount(), 1.0f));
  // labels_sky is 255 where the contract takes the pixel as sky: non-zero is sky in a mask too.
  for (const auto& image : truth["images"]) {
    const fs::path mask =
        out / "masks" / fs::path(image["file"].get<std::string>()).replace_extension(".png");
    fs::create_directories(mask.parent_path());
    fs::copy_file(kFixture / "truth" / image["labels_sky"].get<std::string>(), mask);
  }

  const Evaluation e = EvaluateResult(kFixture / "truth", out);
  ASSERT_TRUE(e.masks.has_value());
  EXPECT_EQ(e.masks->images.size(), truth["images"].size());
  EXPECT_EQ(e.masks->pooled.errors(), 0);
  EXPECT_GT(e.masks->pooled.counted, 0);
  EXPECT_GT(e.masks->pooled.truth_sky, 0);
  EXPECT_GT(e.masks->pooled.below_horizon, 0);  // the side cameras see the street
  for (std::size_t i = 0; i < e.masks->images.size(); ++i) {
    // Counted truth sky is the truth's sky less what is clipped (the sun) or below the horizon.
    EXPECT_LE(e.masks->images[i].counts.truth_sky, truth["images"][i]["sky_pixels"].get<std::int64_t>());
  }
  ASSERT_TRUE(e.corrected.has_value());
  EXPECT_LT(e.corrected->measures.hemisphere.joint, 1e-6);
  EXPECT_LT(e.corrected->measures.observed->joint, 1e-6);
  EXPECT_LT(std::abs(e.corrected->measures.irradiance.horizontal.rel_err), 1e-6);
  EXPECT_LT(std::abs(e.corrected->measures.irradiance.south.rel_err), 1e-6);
  EXPECT_TRUE((e.sun_dir_enu - Eigen::Vector3d(truth["sun"]["direction_enu"][0].get<double>(),
                                               truth["sun"]["direction_enu"][1].get<double>(),
                                               truth["sun"]["direction_enu"][2].get<double>()))
                  .norm() < 1e-9);
}

}  // namespace
}  // namespace skydome
