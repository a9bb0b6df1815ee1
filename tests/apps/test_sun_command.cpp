// `skydome sun` run as a user runs it: the published SPA case through --json, and exit code 2
// for bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct Result {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

Result RunCli(const std::string& args) {
  const std::string command = std::string(SKYDOME_CLI) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

constexpr const char* kPublishedCase =
    "sun --time 2003-10-17T12:30:30-07:00 --lat 39.742476 --lon -105.1786 --height 1830.14 "
    "--pressure 820 --temperature 11 --delta-t 67";

TEST(SunCommand, JsonReproducesThePublishedSpaCase) {
  const Result r = RunCli(std::string(kPublishedCase) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // Reda & Andreas (2004), Table A5.1.
  EXPECT_NEAR(j.at("zenith_deg").get<double>(), 50.11162, 1e-5);
  EXPECT_NEAR(j.at("azimuth_deg").get<double>(), 194.34024, 1e-5);
  EXPECT_NEAR(j.at("elevation_deg").get<double>(), 90.0 - 50.11162, 1e-5);
  EXPECT_EQ(j.at("time_utc").get<std::string>(), "2003-10-17T19:30:30.000Z");
  EXPECT_DOUBLE_EQ(j.at("delta_t_s").get<double>(), 67.0);
}

TEST(SunCommand, TextOutputNamesTheQuantities) {
  const Result r = RunCli(kPublishedCase);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* word :
       {"zenith", "azimuth", "elevation", "2003-10-17T19:30:30.000Z", "50.1116", "194.3402"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word << "\n" << r.out;
  }
}

TEST(SunCommand, DefaultsGiveASunBelowTheHorizonAtNight) {
  const Result r = RunCli("sun --time 2011-07-19T01:00:00+02:00 --lat 48.8443 --lon 2.4237 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_GT(j.at("zenith_deg").get<double>(), 90.0);
  EXPECT_DOUBLE_EQ(j.at("pressure_mbar").get<double>(), 1013.25);
}

TEST(SunCommand, BadInputExitsWithTwoAndSaysWhy) {
  const Result lat = RunCli("sun --time 2011-07-19T09:12:31Z --lat 95 --lon 2");
  EXPECT_EQ(lat.exit_code, 2);
  EXPECT_NE(lat.out.find("--lat"), std::string::npos) << lat.out;

  const Result zone = RunCli("sun --time 2011-07-19T09:12:31 --lat 48 --lon 2");
  EXPECT_EQ(zone.exit_code, 2);
  EXPECT_NE(zone.out.find("2011-07-19T09:12:31"), std::string::npos) << zone.out;
  EXPECT_NE(zone.out.find("zone"), std::string::npos) << zone.out;

  EXPECT_EQ(RunCli("sun --time 2011-02-30T09:12:31Z --lat 48 --lon 2").exit_code, 2);
  EXPECT_EQ(RunCli("sun --time 2011-07-19T09:12:31Z --lat 48 --lon 200").exit_code, 2);
  EXPECT_EQ(RunCli("sun --time 2011-07-19T09:12:31Z --lat 48 --lon 2 --pressure -5").exit_code, 2);
  EXPECT_EQ(RunCli("sun --time 2011-07-19T09:12:31Z --lat nan --lon 2").exit_code, 2);
  EXPECT_EQ(RunCli("sun --time 2011-07-19T09:12:31Z --lat abc --lon 2").exit_code, 2);
  EXPECT_EQ(RunCli("sun --lat 48 --lon 2").exit_code, 2);  // --time is required
}

TEST(SunCommand, HelpDocumentsTheOptions) {
  const Result r = RunCli("sun --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--time", "--lat", "--lon", "--height", "--pressure", "--temperature",
                             "--delta-t", "--json"}) {
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  }
}

}  // namespace
