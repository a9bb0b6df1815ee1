// WriteExr's compressions: RLE and ZIP files of the same values read back bit for bit equal to
// the values written (extremes included: -0, the smallest subnormal, the largest float, long runs
// of one value, noise), with the compression the header says, and the attributes kept.
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>

#include "skydome/core/image_io.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

class ExrCompressionTest : public test::ScratchFolderTest {};

// A 97 x 61 image (odd sizes: a last chunk of fewer rows) whose lower half is zero, as a dome's.
LinearImage Extremes() {
  LinearImage image(97, 61);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> noise(0.0f, 3.0f);
  for (std::size_t i = 0; i < image.rgb.size() / 2; ++i) image.rgb[i] = noise(rng);
  image.rgb[0] = -0.0f;
  image.rgb[1] = std::numeric_limits<float>::denorm_min();
  image.rgb[2] = std::numeric_limits<float>::max();
  image.rgb[3] = -std::numeric_limits<float>::max();
  for (std::size_t i = 100; i < 400; ++i) image.rgb[i] = 0.125f;  // a run
  return image;
}

Imf::Compression StoredCompression(const std::filesystem::path& path) {
  Imf::InputFile file(path.string().c_str());
  return file.header().compression();
}

bool SameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST_F(ExrCompressionTest, RleAndZipGiveTheWrittenValuesBack) {
  const LinearImage image = Extremes();
  const ExrAttributes attributes{{"units", std::string("test")}, {"answer", 42}};
  for (const auto& [compression, stored] : {std::pair{ExrCompression::kRle, Imf::RLE_COMPRESSION},
                                            std::pair{ExrCompression::kZip, Imf::ZIP_COMPRESSION}}) {
    const std::filesystem::path path = Path(stored == Imf::RLE_COMPRESSION ? "rle.exr" : "zip.exr");
    WriteExr(path, image, attributes, compression);
    EXPECT_EQ(StoredCompression(path), stored);
    const RawImage back = ReadImage(path);
    ASSERT_EQ(back.stored.width_px, image.width_px);
    ASSERT_EQ(back.stored.height_px, image.height_px);
    EXPECT_TRUE(SameBits(back.stored.rgb, image.rgb)) << path;
    const ExrAttributes read = ReadExrAttributes(path);
    EXPECT_EQ(std::get<std::string>(read.at("units")), "test");
    EXPECT_EQ(std::get<int>(read.at("answer")), 42);
  }
  WriteExr(Path("default.exr"), image);
  EXPECT_EQ(StoredCompression(Path("default.exr")), Imf::ZIP_COMPRESSION);
}

TEST_F(ExrCompressionTest, SingleChannelRleGivesTheWrittenValuesBack) {
  const LinearImage image = Extremes();
  const std::vector<float> values(image.rgb.begin(), image.rgb.begin() + image.PixelCount());
  WriteExrSingleChannel(Path("y.exr"), image.width_px, image.height_px, values, {}, "Y",
                        ExrCompression::kRle);
  EXPECT_EQ(StoredCompression(Path("y.exr")), Imf::RLE_COMPRESSION);
  int w = 0, h = 0;
  EXPECT_TRUE(SameBits(ReadExrChannel(Path("y.exr"), "Y", &w, &h), values));
  EXPECT_EQ(w, image.width_px);
  EXPECT_EQ(h, image.height_px);
}

}  // namespace
}  // namespace skydome
