// The defaults of the colour mask are those docs/colour_masks.md documents (chosen on the
// development seeds, then frozen), and eq. 2's are the paper's.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "skydome/segmentation/sky_mask.hpp"
#include "skydome/segmentation/sky_regime.hpp"

namespace skydome {
namespace {

// The rows "| `name` | value | ..." of the doc's table of defaults.
std::map<std::string, double> DocumentedDefaults() {
  std::ifstream doc(std::string(SKYDOME_SOURCE_DIR) + "/docs/colour_masks.md");
  EXPECT_TRUE(doc.good());
  const std::regex row(R"(^\| `([a-z_.]+)` \| (-?[0-9.]+) \|)");
  std::map<std::string, double> values;
  std::string line;
  while (std::getline(doc, line)) {
    std::smatch m;
    if (std::regex_search(line, m, row)) values[m[1]] = std::stod(m[2]);
  }
  return values;
}

TEST(DocumentedDefaults, HeadersHoldTheDocumentedValues) {
  const std::map<std::string, double> doc = DocumentedDefaults();
  const SkyMaskOptions o;
  const std::map<std::string, double> header = {
      {"sky.c_b", o.sky.c_b},
      {"sky.c_min_fraction", o.sky.c_min_fraction},
      {"sky.grey_noise_fraction", o.sky.grey_noise_fraction},
      {"sky.neutral_saturation_max", o.sky.neutral_saturation_max},
      {"blue_light_floor_fraction", o.blue_light_floor_fraction},
      {"bloom_radius_px", o.bloom_radius_px},
      {"morphology.opening_radius_px", o.morphology.opening_radius_px},
      {"morphology.min_component_fraction", o.morphology.min_component_fraction},
      {"morphology.closing_radius_px", o.morphology.closing_radius_px},
      {"horizon_deg", o.horizon_deg},
  };
  for (const auto& [name, value] : header) {
    ASSERT_EQ(doc.count(name), 1u) << name << " is not in docs/colour_masks.md's table";
    EXPECT_DOUBLE_EQ(doc.at(name), value) << name;
  }
}

TEST(DocumentedDefaults, RegimesHoldTheDocumentedValues) {
  const std::map<std::string, double> doc = DocumentedDefaults();
  const SkyRegimeOptions r;
  const std::map<std::string, double> header = {
      {"regime.overcast_below_blue_share", r.overcast_below_blue_share},
      {"overcast.c_b", r.overcast.c_b},
      {"overcast.c_min_fraction", r.overcast.c_min_fraction},
      {"overcast.grey_noise_fraction", r.overcast.grey_noise_fraction},
      {"overcast.neutral_saturation_max", r.overcast.neutral_saturation_max},
  };
  for (const auto& [name, value] : header) {
    ASSERT_EQ(doc.count(name), 1u) << name << " is not in docs/colour_masks.md's tables";
    EXPECT_DOUBLE_EQ(doc.at(name), value) << name;
  }
  // The clear regime is the mask's own defaults.
  const SkyColourOptions clear;
  EXPECT_EQ(r.clear.c_b, clear.c_b);
  EXPECT_EQ(r.clear.c_min_fraction, clear.c_min_fraction);
  EXPECT_EQ(r.clear.neutral_saturation_max, clear.neutral_saturation_max);
}

TEST(DocumentedDefaults, BlueSkyIsThePapersEquationTwo) {
  // Schmitt & Priese via the paper, eq. 2: 190 deg < hue < 240 deg, saturation > 0.2.
  const BlueSkyOptions o;
  EXPECT_DOUBLE_EQ(o.hue_min_deg, 190.0);
  EXPECT_DOUBLE_EQ(o.hue_max_deg, 240.0);
  EXPECT_DOUBLE_EQ(o.saturation_min, 0.2);
  EXPECT_TRUE(o.display_encoded);
}

}  // namespace
}  // namespace skydome
