// Dome EXR files: round trip, the envmap attribute (read back by OpenEXR itself), the grid check,
// the lower hemisphere, and model skies rendered to the grid against the formula.
#include <gtest/gtest.h>

#include <ImfEnvmapAttribute.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <filesystem>
#include <numbers>
#include <string>
#include <unistd.h>

#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/linear_image.hpp"
#include "skydome/sky/dome_io.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("skydome_test_dome_io_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(DomeIo, RoundTripKeepsValuesAndWritesLatLongEnvmap) {
  const SkyModel m = SkyModel::Cie(7);
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(35 * kDeg, 200 * kDeg);
  const Dome dome = RenderModelDome(m, sun, 33);
  const fs::path path = Scratch("roundtrip.exr");
  WriteDomeExr(path, dome, {{"skydome:model", std::string("cie:7")}, {"skydome:h", 33}});
  const Dome back = ReadDomeExr(path);
  EXPECT_EQ(back.grid.width_px, 66);
  EXPECT_EQ(back.grid.height_px, 33);
  EXPECT_EQ(back.rgb, dome.rgb);
  // OpenEXR itself reads the envmap attribute as latlong.
  Imf::InputFile file(path.c_str());
  const auto* envmap = file.header().findTypedAttribute<Imf::EnvmapAttribute>("envmap");
  ASSERT_NE(envmap, nullptr);
  EXPECT_EQ(envmap->value(), Imf::ENVMAP_LATLONG);
  const ExrAttributes attributes = ReadExrAttributes(path);
  EXPECT_EQ(std::get<std::string>(attributes.at("skydome:model")), "cie:7");
}

TEST(DomeIo, RenderedSkyIsTheModelAtPixelCentresAndZeroBelow) {
  const SkyModel m = SkyModel::Perez(PerezCoefficients<double>{-1.0, -0.32, 10.0, -3.0, 0.45});
  const Eigen::Vector3d sun = EnuFromZenithAzimuth(40 * kDeg, 90 * kDeg);
  for (int h : {64, 65}) {
    const Dome dome = RenderModelDome(m, sun, h);
    for (int y = 0; y < h; y += 3) {
      for (int x = 0; x < 2 * h; x += 7) {
        const Eigen::Vector3d d = dome.grid.DirectionEnu(x, y);
        const float v = dome.At(x, y).x();
        if (d.z() < -1e-9) {
          EXPECT_EQ(v, 0.0f) << x << "," << y;
        } else {
          const double expected = m.RadianceRgb({d.x(), d.y(), std::max(0.0, d.z())}, sun).x();
          EXPECT_NEAR(v, expected, 1e-6 * expected) << x << "," << y;
        }
      }
    }
    EXPECT_NEAR(dome.At(5, 0).y(), 1.0, 1e-6);  // the zenith row
    if (h % 2 == 1) EXPECT_GT(dome.At(0, h / 2).x(), 0.0f);  // the horizon row is sky
  }
}

TEST(DomeIo, WriteZeroesTheLowerHemisphere) {
  Dome dome(DomeGrid::FromHeight(8));
  std::fill(dome.rgb.begin(), dome.rgb.end(), 0.5f);
  const fs::path path = Scratch("lower.exr");
  WriteDomeExr(path, dome);
  const Dome back = ReadDomeExr(path);
  EXPECT_EQ(back.At(3, 3), Eigen::Vector3f::Constant(0.5f));
  EXPECT_EQ(back.At(3, 4), Eigen::Vector3f::Zero());
  EXPECT_EQ(back.At(15, 7), Eigen::Vector3f::Zero());
}

TEST(DomeIo, BadFilesAreRefusedNamingTheFile) {
  const fs::path wrong = Scratch("not_a_dome.exr");
  WriteExr(wrong, LinearImage(100, 60));
  const std::string message = MessageOf([&] { ReadDomeExr(wrong); });
  EXPECT_NE(message.find("not_a_dome.exr"), std::string::npos) << message;
  EXPECT_NE(message.find("100 x 60"), std::string::npos) << message;

  const fs::path cube = Scratch("cube.exr");
  WriteExr(cube, LinearImage(16, 8), {{"envmap", ExrEnvmap::kCube}});
  EXPECT_NE(MessageOf([&] { ReadDomeExr(cube); }).find("latlong"), std::string::npos);

  const fs::path below = Scratch("below.exr");
  LinearImage image(16, 8);
  image.At(2, 6, 1) = 1.0f;
  WriteExr(below, image);
  EXPECT_NE(MessageOf([&] { ReadDomeExr(below); }).find("below the horizon"), std::string::npos);

  EXPECT_NE(MessageOf([&] { ReadDomeExr(Scratch("missing.exr")); }).find("missing.exr"),
            std::string::npos);
}

TEST(DomeIo, BadDomesAndModelsAreRefused) {
  Dome dome(DomeGrid::FromHeight(8));
  dome.rgb[5] = std::nanf("");
  EXPECT_NE(MessageOf([&] { WriteDomeExr(Scratch("nan.exr"), dome); }).find("not finite"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(Scratch("nan.exr")));
  Dome ok(DomeGrid::FromHeight(8));
  EXPECT_THROW(WriteDomeExr(Scratch("e.exr"), ok, {{"envmap", std::string("x")}}), InputError);
  const SkyModel m = SkyModel::Uniform();
  EXPECT_THROW(RenderModelDome(m, {0, 0, 1}, 1), InputError);
  EXPECT_THROW(RenderModelDome(m, {0, 0, 0}, 16), InputError);
}

}  // namespace
}  // namespace skydome
