// `skydome synth` as a user runs it: bad input gives exit 2 and leaves nothing behind; the same
// seed gives the same bytes (compared with the shared fixture synth_clear_small).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "apps/cli_run.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "support/scratch.hpp"

namespace {

namespace fs = std::filesystem;
using skydome::test::CliRun;
using skydome::test::Has;
using skydome::test::RunCli;

const fs::path kFixture = fs::path(SKYDOME_BINARY_DIR) / "fixtures" / "clear_small";

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

/// Runs synth into a fresh scratch folder that must not exist afterwards.
void ExpectBadInput(const std::string& name, const std::string& args, const std::string& message_part) {
  const fs::path out = skydome::test::ScratchDir() / name;
  fs::remove_all(out);
  const CliRun run = RunCli("synth --out " + out.string() + " " + args);
  EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.output;
  EXPECT_TRUE(Has(run.output, message_part)) << args << "\n" << run.output;
  EXPECT_FALSE(fs::exists(out)) << args << ": left " << out;
}

TEST(SynthCommand, UnknownPresetListsTheValidOnes) {
  ExpectBadInput("preset", "--preset foggy",
                 "unknown preset 'foggy' (valid: clear, cloudy, overcast, low-sun, high-sun, canyon, worn-sensor)");
}

TEST(SynthCommand, BadSiteSizeAndTime) {
  ExpectBadInput("lat", "--lat 95 --lon 2", "--lat 95 is outside -90..90");
  ExpectBadInput("lon", "--lat 45 --lon -200", "--lon -200 is outside -180..180");
  ExpectBadInput("latonly", "--lat 45", "--lat and --lon go together");
  ExpectBadInput("size", "--size medium", "unknown size 'medium'");
  ExpectBadInput("time", "--time 2011-07-19T09:12:31", "2011-07-19T09:12:31");
  ExpectBadInput("threads", "--threads -1", "--threads");
}

TEST(SynthCommand, MissingOrFarCityModel) {
  ExpectBadInput("nocity", "--city /nonexistent/block.gml", "/nonexistent/block.gml");
  const fs::path gml = kFixture / "city" / "block.gml";
  if (!fs::exists(gml)) GTEST_SKIP() << "fixture not made";
  // The fixture's Paris block seen from a segment in the Alps: no building near the trajectory.
  ExpectBadInput("farcity", "--city " + gml.string() + " --lat 45.9 --lon 6.8", "block.gml");
}

TEST(SynthCommand, UnreadableOrWrongSkyExr) {
  const std::string junk = skydome::test::WriteScratch("junk_sky.exr", "this is no EXR file");
  ExpectBadInput("junkexr", "--sky-exr " + junk, "junk_sky.exr");
  ExpectBadInput("noexr", "--sky-exr /nonexistent/sky.exr", "/nonexistent/sky.exr");
  const fs::path flat = kFixture / "calib" / "front_flat.exr";
  if (!fs::exists(flat)) GTEST_SKIP() << "fixture not made";
  // A 640 x 480 flat-field is no dome grid (W = 2 H).
  ExpectBadInput("gridexr", "--sky-exr " + flat.string(), "640 x 480 is not the contract's dome grid");
}

TEST(SynthCommand, AnExistingFolderIsLeftAsItWasOnError) {
  const fs::path out = skydome::test::ScratchDir() / "existing";
  fs::remove_all(out);
  fs::create_directories(out);
  const CliRun run = RunCli("synth --out " + out.string() + " --preset nope");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  ASSERT_TRUE(fs::is_directory(out));
  EXPECT_TRUE(fs::is_empty(out));
  const fs::path file = skydome::test::ScratchDir() / "a_file";
  std::ofstream(file) << "x";
  const CliRun onto_file = RunCli("synth --out " + file.string());
  EXPECT_EQ(onto_file.exit_code, 2) << onto_file.output;
  EXPECT_EQ(Slurp(file), "x");
}

TEST(SynthCommand, HelpNamesTheContractOptions) {
  const CliRun run = RunCli("synth --help");
  EXPECT_EQ(run.exit_code, 0);
  for (const char* option :
       {"--out", "--preset", "--size", "--seed", "--time", "--lat", "--lon", "--city", "--sky-exr"}) {
    EXPECT_TRUE(Has(run.output, option)) << option;
  }
}

TEST(SynthCommand, SameSeedSameBytesWhateverTheThreads) {
  if (!fs::exists(kFixture / "segment.json")) GTEST_SKIP() << "fixture not made";
  const fs::path out = skydome::test::ScratchDir() / "again";
  fs::remove_all(out);
  // The fixture ran with all threads; this one with one.
  const CliRun run = RunCli("synth --out " + out.string() + " --preset clear --size small --seed 1 --threads 1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Has(run.output, "6 images")) << run.output;
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(kFixture)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), kFixture);
    ASSERT_TRUE(fs::exists(out / rel)) << rel;
    EXPECT_TRUE(Slurp(e.path()) == Slurp(out / rel)) << rel << " differs";
    ++files;
  }
  EXPECT_GE(files, 30u);  // manifest, 6 images, 6 flats, lidar, city, truth
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_NE(e.path().filename().string().rfind(".partial", 0), 0u) << "staging folder left: " << e.path();
  }
  fs::remove_all(out);
}

}  // namespace

namespace {

TEST(SynthCommand, GivenCityAndGivenSky) {
  const fs::path gml = kFixture / "city" / "block.gml";
  const fs::path dome = kFixture / "truth" / "dome.exr";
  if (!fs::exists(gml)) GTEST_SKIP() << "fixture not made";
  const fs::path out = skydome::test::ScratchDir() / "given";
  fs::remove_all(out);
  const CliRun run =
      RunCli("synth --out " + out.string() + " --seed 2 --city " + gml.string() + " --sky-exr " + dome.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // The manifest lists a copy of the given model; the truth dome is the given sky as it was.
  EXPECT_EQ(Slurp(out / "city" / "given.gml"), Slurp(gml));
  const std::string manifest = Slurp(out / "segment.json");
  EXPECT_TRUE(Has(manifest, "\"file\": \"city/given.gml\"")) << manifest;
  const skydome::RawImage given = skydome::ReadImage(dome);
  const skydome::RawImage truth = skydome::ReadImage(out / "truth" / "dome.exr");
  ASSERT_EQ(truth.stored.width_px, given.stored.width_px);
  EXPECT_TRUE(truth.stored.rgb == given.stored.rgb);  // its lower hemisphere was zero already
  EXPECT_TRUE(fs::exists(out / "truth" / "labels" / "images" / "front_000.png"));
  const skydome::SegmentManifest m = skydome::LoadSegmentManifest(out / "segment.json");
  EXPECT_EQ(m.images.size(), 6u);
  fs::remove_all(out);
}

}  // namespace
