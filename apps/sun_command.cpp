// `skydome sun`: the sun's topocentric position (NREL SPA, with refraction) at a site and instant.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/core/time.hpp"

namespace skydome::cli {
namespace {

struct SunArgs {
  std::string time;
  double lat_deg = 0;
  double lon_deg = 0;
  double height_m = 0;
  SolarPositionOptions options;
  std::optional<double> delta_t_s;
  bool json = false;
};

void CheckOption(double value, double lo, double hi, const char* option) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream message;
    message << option << " " << value << " is outside " << lo << ".." << hi;
    throw InputError(message.str());
  }
}

void PrintText(const SunArgs& args, const UtcTime& t, const SolarPosition& p) {
  std::printf("time (UTC)        %s\n", t.ToIso8601().c_str());
  std::printf("site              lat %.6f deg, lon %.6f deg, height %.2f m\n", args.lat_deg,
              args.lon_deg, args.height_m);
  std::printf("zenith            %.6f deg (with refraction; geometric %.6f deg)\n", p.zenith_deg,
              p.zenith_geometric_deg);
  std::printf("azimuth           %.6f deg (from north, clockwise)\n", p.azimuth_deg);
  std::printf("elevation         %.6f deg%s\n", p.elevation_deg,
              p.zenith_deg > 90.0 ? " (below the horizon)" : "");
  std::printf("declination       %.6f deg (topocentric)\n", p.declination_deg);
  std::printf("equation of time  %.4f min\n", p.equation_of_time_min);
  std::printf("delta T           %.3f s (%s)\n", p.delta_t_s,
              args.delta_t_s ? "given" : "Espenak & Meeus polynomial");
}

void PrintJson(const SunArgs& args, const UtcTime& t, const SolarPosition& p) {
  const nlohmann::json out = {
      {"zenith_deg", p.zenith_deg},
      {"azimuth_deg", p.azimuth_deg},
      {"elevation_deg", p.elevation_deg},
      {"zenith_geometric_deg", p.zenith_geometric_deg},
      {"declination_deg", p.declination_deg},
      {"equation_of_time_min", p.equation_of_time_min},
      {"delta_t_s", p.delta_t_s},
      {"time_utc", t.ToIso8601()},
      {"lat_deg", args.lat_deg},
      {"lon_deg", args.lon_deg},
      {"height_m", args.height_m},
      {"pressure_mbar", args.options.pressure_mbar},
      {"temperature_C", args.options.temperature_C},
  };
  std::cout << out.dump() << "\n";
}

void Run(SunArgs& args) {
  CheckOption(args.lat_deg, -90.0, 90.0, "--lat");
  CheckOption(args.lon_deg, -180.0, 180.0, "--lon");
  CheckOption(args.height_m, -1e4, 1e5, "--height");
  args.options.delta_t_s = args.delta_t_s;
  const UtcTime t = ParseIso8601(args.time);
  const SolarPosition p =
      ComputeSolarPosition(t, {args.lat_deg, args.lon_deg, args.height_m}, args.options);
  if (args.json) {
    PrintJson(args, t, p);
  } else {
    PrintText(args, t, p);
  }
}

}  // namespace

void AddSunCommand(CLI::App& app) {
  auto args = std::make_shared<SunArgs>();
  auto* cmd = app.add_subcommand(
      "sun",
      "Topocentric sun position (NREL SPA, with atmospheric refraction): zenith from up, "
      "azimuth from north clockwise (deg)");
  cmd->add_option("--time", args->time,
                  "instant, ISO 8601 with a zone: 2003-10-17T12:30:30-07:00, ...Z")
      ->required();
  cmd->add_option("--lat", args->lat_deg, "latitude, deg north (WGS84)")->required();
  cmd->add_option("--lon", args->lon_deg, "longitude, deg east (WGS84)")->required();
  cmd->add_option("--height", args->height_m, "height above the ellipsoid, m")
      ->capture_default_str();
  cmd->add_option("--pressure", args->options.pressure_mbar,
                  "mean local pressure, mbar (0 disables refraction)")
      ->capture_default_str();
  cmd->add_option("--temperature", args->options.temperature_C, "mean local temperature, °C")
      ->capture_default_str();
  cmd->add_option("--delta-t", args->delta_t_s,
                  "TT - UT1, s (default: Espenak & Meeus polynomial for the year)");
  cmd->add_flag("--json", args->json,
                "print one JSON object {\"zenith_deg\", \"azimuth_deg\", ...}");
  cmd->callback([args] { Run(*args); });
}

}  // namespace skydome::cli
