// `skydome synth` as a user runs it: bad input gives exit 2 and leaves nothing behind; the same
// seed gives the same bytes (compared with the shared fixture synth_clear_small).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "apps/cli_run.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/radiometry.hpp"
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
                 "unknown preset 'foggy' (valid: clear, cloudy, overcast, low-sun, high-sun, canyon, worn-sensor, glass-facades)");
}

TEST(SynthCommand, BadSiteSizeAndTime) {
  ExpectBadInput("lat", "--lat 95 --lon 2", "--lat 95 is outside -90..90");
  ExpectBadInput("lon", "--lat 45 --lon -200", "--lon -200 is outside -180..180");
  ExpectBadInput("latonly", "--lat 45", "--lat and --lon go together");
  ExpectBadInput("size", "--size medium", "unknown size 'medium'");
  ExpectBadInput("time", "--time 2011-07-19T09:12:31", "2011-07-19T09:12:31");
  ExpectBadInput("threads", "--threads -1", "--threads");
  ExpectBadInput("spp", "--spp 0", "--spp 0 is outside 1..64");
}

TEST(SynthCommand, MissingOrFarCityModel) {
  ExpectBadInput("nocity", "--city /nonexistent/block.gml", "/nonexistent/block.gml");
  const fs::path gml = kFixture / "city" / "block.gml";
  if (!fs::exists(gml)) GTEST_SKIP() << "fixture not made";
  // The fixture's Paris block seen from a segment in the Alps: no building near the trajectory.
  ExpectBadInput("farcity", "--city " + gml.string() + " --lat 45.9 --lon 6.8", "block.gml");
}

/// OBJ text of an axis-aligned box (walls, roof, floor) as object `name`, its vertices numbered
/// from `first` (OBJ counts from 1).
std::string ObjBox(const std::string& name, double x0, double y0, double x1, double y1, double z1, int first) {
  std::string s = "o " + name + "\n";
  for (int k = 0; k < 8; ++k)
    s += "v " + std::to_string(k & 1 ? x1 : x0) + " " + std::to_string(k & 2 ? y1 : y0) + " " +
         std::to_string(k & 4 ? z1 : 0.0) + "\n";
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& f : faces) {
    s += "f " + std::to_string(first + f[0]) + " " + std::to_string(first + f[1]) + " " + std::to_string(first + f[2]) +
         "\n";
    s += "f " + std::to_string(first + f[0]) + " " + std::to_string(first + f[2]) + " " + std::to_string(first + f[3]) +
         "\n";
  }
  return s;
}

TEST(SynthCommand, CameraInsideABuildingOfTheCityModel) {
  // Two blocks flank a street along y through the origin: the drive follows it. A closed hall
  // 800 m across (its corners beyond the street search's reach) holds the whole street: every
  // camera is inside a building of the model.
  const std::string blocks = ObjBox("west", -30, -60, -8, 60, 15, 1) + ObjBox("east", 8, -60, 30, 60, 18, 9);
  const std::string hall = ObjBox("hall", -400, -400, 400, 400, 40, 17);
  const std::string inside = skydome::test::WriteScratch("hall_city.obj", blocks + hall);
  ExpectBadInput("inhall", "--city " + inside, "is inside a building of the model");
  ExpectBadInput("inhall2", "--city " + inside, "hall_city.obj: camera 'front' of image images/front_000.png at ENU (");
  // Without the hall the same street is fine (an OBJ's unclassified triangles are its buildings).
  const std::string street = skydome::test::WriteScratch("street_city.obj", blocks);
  const fs::path out = skydome::test::ScratchDir() / "street_obj";
  fs::remove_all(out);
  const CliRun run = RunCli("synth --out " + out.string() + " --size sample --city " + street);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Has(Slurp(out / "segment.json"), "\"file\": \"city/given.obj\""));
  fs::remove_all(out);
}

TEST(SynthCommand, TheCommittedSampleLoadsWithItsHalfFloatFlatField) {
  // samples/street-clear (`skydome synth --size sample`): info reads it, core's flat-field reader
  // takes its half-float file.
  const fs::path dir = fs::path(SKYDOME_SOURCE_DIR) / "samples" / "street-clear";
  const CliRun run = RunCli("info " + (dir / "segment.json").string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const skydome::SegmentManifest m = skydome::LoadSegmentManifest(dir / "segment.json");
  ASSERT_FALSE(m.cameras.empty());
  const skydome::FlatField flat = skydome::LoadFlatField(m.cameras.begin()->second.flat_field);
  EXPECT_EQ(flat.width_px, m.cameras.begin()->second.intrinsics.width_px);
  EXPECT_NEAR(flat.rgb[3 * (flat.width_px * (flat.height_px / 2) + flat.width_px / 2)], 1.0, 1e-3);  // the centre
  EXPECT_FALSE(fs::exists(dir / "lidar" / "segment.ply"));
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
