// `skydome sky`: a model sky (Perez, a CIE standard sky, uniform) rendered to the dome grid, the
// same in R, G and B and 1 at the zenith (a small gensky).
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/sky/cie_standard_skies.hpp"
#include "skydome/sky/dome_io.hpp"
#include "skydome/sky/sky_model.hpp"

namespace skydome::cli {
namespace {

struct SkyArgs {
  std::string model;
  std::string params;
  double sun_zenith_deg = 0;
  double sun_azimuth_deg = 0;
  int height_px = 256;
  std::string output;
};

constexpr const char* kParamsForm =
    "--params takes the five Perez coefficients as a,b,c,d,e (e.g. --params -1,-0.32,10,-3,0.45)";

double ParseNumber(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value)) {
    throw InputError(what + ": '" + text + "' is not a finite number");
  }
  return value;
}

PerezCoefficients<double> ParsePerezParams(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');) parts.push_back(part);
  if (!text.empty() && text.back() == ',') parts.push_back("");
  if (parts.size() != 5) {
    throw InputError(std::string("--params '") + text + "' has " + std::to_string(parts.size()) +
                     " numbers: " + kParamsForm);
  }
  const char* names[5] = {"a", "b", "c", "d", "e"};
  double v[5];
  for (int i = 0; i < 5; ++i) {
    v[i] = ParseNumber(parts[i], std::string("--params coefficient ") + names[i]);
  }
  return {v[0], v[1], v[2], v[3], v[4]};
}

int ParseCieType(const std::string& text) {
  const std::string number = text.substr(4);
  std::size_t used = 0;
  int type = 0;
  try {
    type = std::stoi(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != number.size() || type < 1 || type > kCieSkyTypeCount) {
    throw InputError("--model " + text +
                     ": N in cie:N must be one of 1, 2, ..., 15 (the ISO 15469 standard skies)");
  }
  return type;
}

SkyModel ModelFromArgs(const SkyArgs& args) {
  const bool has_params = !args.params.empty();
  if (args.model == "perez") {
    if (!has_params) throw InputError(std::string("--model perez needs --params: ") + kParamsForm);
    return SkyModel::Perez(ParsePerezParams(args.params));
  }
  if (has_params) {
    throw InputError("--params is only for --model perez (" + args.model +
                     " has no free coefficients)");
  }
  if (args.model == "uniform") return SkyModel::Uniform();
  if (args.model.rfind("cie:", 0) == 0) return SkyModel::Cie(ParseCieType(args.model));
  throw InputError("--model '" + args.model + "' is not one of perez, cie:N (N = 1..15), uniform");
}

void CheckRange(double value, double lo, double hi, const char* option) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream message;
    message << option << " " << value << " is outside " << lo << ".." << hi;
    throw InputError(message.str());
  }
}

DomeAttributes Header(const SkyModel& model, const SkyArgs& args, const Eigen::Vector3d& sun) {
  DomeAttributes h;
  h["skydome:model"] = model.Name();
  h["skydome:model_description"] = model.Describe();
  const PerezCoefficients<double>& k = model.coefficients[0];
  if (model.kind != SkyModel::Kind::kUniform) {
    h["skydome:perez_abcde"] = std::vector<float>{float(k.a), float(k.b), float(k.c),
                                                  float(k.d), float(k.e)};
  }
  if (model.kind == SkyModel::Kind::kCie) {
    const CieGradation g = CieGradationOfType(model.cie_type);
    const CieIndicatrix i = CieIndicatrixOfType(model.cie_type);
    h["skydome:cie_type"] = model.cie_type;
    h["skydome:cie_abcde"] = std::vector<float>{float(g.a), float(g.b), float(i.c), float(i.d),
                                                float(i.e)};
  }
  h["skydome:sun_zenith_deg"] = args.sun_zenith_deg;
  h["skydome:sun_azimuth_deg"] = args.sun_azimuth_deg;
  h["skydome:sun_direction_enu"] = sun;
  h["skydome:units"] = std::string("relative radiance, 1 at the zenith");
  return h;
}

// A user's Perez coefficients can make the sky negative somewhere (a negative c or a below -1):
// that is no sky, and a dome file must not carry it.
void RefuseNegativeSky(const Dome& dome, const SkyModel& model) {
  for (int y = 0; y < dome.grid.height_px; ++y) {
    for (int x = 0; x < dome.grid.width_px; ++x) {
      if (dome.At(x, y).minCoeff() >= 0) continue;
      const ZenithAzimuth za = ZenithAzimuthFromEnu(dome.grid.DirectionEnu(x, y));
      std::ostringstream message;
      message << "--params: the sky " << model.Describe() << " is negative ("
              << dome.At(x, y).x() << ") at zenith " << za.zenith_rad * 180 / std::numbers::pi
              << " deg, azimuth " << za.azimuth_rad * 180 / std::numbers::pi
              << " deg (pixel " << x << ", " << y << ")";
      throw InputError(message.str());
    }
  }
}

void Run(const SkyArgs& args) {
  CheckRange(args.sun_zenith_deg, 0.0, 90.0, "--sun-zenith");
  CheckRange(args.sun_azimuth_deg, 0.0, 360.0, "--sun-azimuth");
  if (args.height_px < 2 || args.height_px > 16384) {
    throw InputError("--height " + std::to_string(args.height_px) + " is outside 2..16384");
  }
  const SkyModel model = ModelFromArgs(args);
  const Eigen::Vector3d sun = SunDirectionEnu(args.sun_zenith_deg, args.sun_azimuth_deg);
  const Dome dome = RenderModelDome(model, sun, args.height_px);
  RefuseNegativeSky(dome, model);
  WriteDomeExr(args.output, dome, Header(model, args, sun));
  std::cout << "wrote " << args.output << " (" << dome.grid.width_px << " x "
            << dome.grid.height_px << "): " << model.Describe() << ", sun zenith "
            << args.sun_zenith_deg << " deg, azimuth " << args.sun_azimuth_deg << " deg\n";
}

}  // namespace

void AddSkyCommand(CLI::App& app) {
  auto args = std::make_shared<SkyArgs>();
  auto* cmd = app.add_subcommand(
      "sky",
      "Render a model sky to the dome grid (lat-long EXR, W = 2H), the same in R, G and B, "
      "1 at the zenith");
  cmd->add_option("--model", args->model,
                  "perez (with --params), cie:N (N = 1..15, ISO 15469) or uniform")
      ->required();
  cmd->add_option("--params", args->params, "Perez coefficients a,b,c,d,e");
  cmd->add_option("--sun-zenith", args->sun_zenith_deg, "sun zenith angle, deg (0..90)")
      ->required();
  cmd->add_option("--sun-azimuth", args->sun_azimuth_deg,
                  "sun azimuth from north, clockwise, deg (0..360)")
      ->required();
  cmd->add_option("--height", args->height_px, "dome height, px (width 2 x height)")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "output EXR")->required();
  cmd->callback([args] { Run(*args); });
}

}  // namespace skydome::cli
