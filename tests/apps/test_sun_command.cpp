// `skydome sun` run as a user runs it: the published SPA case through --json, and exit code 2
// for bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include <string>

namespace {

using skydome::test::CliRun;
using skydome::test::RunCli;

constexpr const char* kPublishedCase =
    "sun --time 2003-10-17T12:30:30-07:00 --lat 39.742476 --lon -105.1786 --height 1830.14 "
    "--pressure 820 --temperature 11 --delta-t 67";

TEST(SunCommand, JsonReproducesThePublishedSpaCase) {
  const CliRun r = RunCli(std::string(kPublishedCase) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  // Reda & Andreas (2004), Table A5.1.
  EXPECT_NEAR(j.at("zenith_deg").get<double>(), 50.11162, 1e-5);
  EXPECT_NEAR(j.at("azimuth_deg").get<double>(), 194.34024, 1e-5);
  EXPECT_NEAR(j.at("elevation_deg").get<double>(), 90.0 - 50.11162, 1e-5);
  EXPECT_EQ(j.at("time_utc").get<std::string>(), "2003-10-17T19:30:30.000Z");
  EXPECT_DOUBLE_EQ(j.at("delta_t_s").get<double>(), 67.0);
}

TEST(SunCommand, TextOutputNamesTheQuantities) {
  const CliRun r = RunCli(kPublishedCase);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* word :
       {"zenith", "azimuth", "elevation", "2003-10-17T19:30:30.000Z", "50.1116", "194.3402"}) {
    EXPECT_NE(r.output.find(word), std::string::npos) << word << "\n" << r.output;
  }
}

TEST(SunCommand, DefaultsGiveASunBelowTheHorizonAtNight) {
  const CliRun r = RunCli("sun --time 2011-07-19T01:00:00+02:00 --lat 48.8443 --lon 2.4237 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_GT(j.at("zenith_deg").get<double>(), 90.0);
  EXPECT_DOUBLE_EQ(j.at("pressure_mbar").get<double>(), 1013.25);
}

TEST(SunCommand, BadInputExitsWithTwoAndSaysWhy) {
  const CliRun lat = RunCli("sun --time 2011-07-19T09:12:31Z --lat 95 --lon 2");
  EXPECT_EQ(lat.exit_code, 2);
  EXPECT_NE(lat.output.find("--lat"), std::string::npos) << lat.output;

  const CliRun zone = RunCli("sun --time 2011-07-19T09:12:31 --lat 48 --lon 2");
  EXPECT_EQ(zone.exit_code, 2);
  EXPECT_NE(zone.output.find("2011-07-19T09:12:31"), std::string::npos) << zone.output;
  EXPECT_NE(zone.output.find("zone"), std::string::npos) << zone.output;

  EXPECT_EQ(RunCli("sun --time 2011-02-30T09:12:31Z --lat 48 --lon 2").exit_code, 2);
  EXPECT_EQ(RunCli("sun --time 2011-07-19T09:12:31Z --lat 48 --lon 200").exit_code, 2);
  EXPECT_EQ(RunCli("sun --time 2011-07-19T09:12:31Z --lat 48 --lon 2 --pressure -5").exit_code, 2);
  EXPECT_EQ(RunCli("sun --time 2011-07-19T09:12:31Z --lat nan --lon 2").exit_code, 2);
  EXPECT_EQ(RunCli("sun --time 2011-07-19T09:12:31Z --lat abc --lon 2").exit_code, 2);
  EXPECT_EQ(RunCli("sun --lat 48 --lon 2").exit_code, 2);  // --time is required
}

TEST(SunCommand, HelpDocumentsTheOptions) {
  const CliRun r = RunCli("sun --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--time", "--lat", "--lon", "--height", "--pressure", "--temperature",
                             "--delta-t", "--json"}) {
    EXPECT_NE(r.output.find(option), std::string::npos) << option;
  }
}

}  // namespace
