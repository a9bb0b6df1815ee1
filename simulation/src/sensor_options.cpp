// SensorOptions: validation and the presets.
#include <cmath>
#include <sstream>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/simulation/sensor_model.hpp"

namespace skydome {
namespace {

void Require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw InputError("SensorOptions." + field + ": " + what);
}

std::string Str(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

bool FinitePositive(double v) { return std::isfinite(v) && v > 0.0; }
bool FiniteNonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

void CheckArtifact(const Artifact& a, const std::string& field, double max_strength) {
  Require(FiniteNonNegative(a.strength) && a.strength <= max_strength, field + ".strength",
          "must be finite, >= 0 and <= " + Str(max_strength) + ", is " + Str(a.strength));
}

}  // namespace

void SensorOptions::Check() const {
  Require(bit_depth >= 1 && bit_depth <= 16, "bit_depth", "must be in [1, 16], is " + std::to_string(bit_depth));
  Require(FinitePositive(full_well_e), "full_well_e", "must be finite and > 0");
  Require(FinitePositive(gain_e_per_dn), "gain_e_per_dn", "must be finite and > 0");
  Require(FiniteNonNegative(read_noise_e), "read_noise_e", "must be finite and >= 0");
  for (int c = 0; c < 3; ++c) {
    Require(FinitePositive(radiance_to_electrons[c]), "radiance_to_electrons[" + std::to_string(c) + "]",
            "must be finite and > 0");
    Require(FinitePositive(white_balance[c]), "white_balance[" + std::to_string(c) + "]", "must be finite and > 0");
  }
  try {
    vignetting.Check();
  } catch (const InputError& e) {
    throw InputError(std::string("SensorOptions.") + e.what());
  }
  CheckArtifact(bloom.artifact, "bloom", 1.0);
  Require(FinitePositive(bloom.sigma_px), "bloom.sigma_px", "must be finite and > 0");
  CheckArtifact(smear.artifact, "smear", 1.0);
  CheckArtifact(flare.veil, "flare.veil", 1e3);
  CheckArtifact(flare.veil_scene, "flare.veil_scene", 1.0);
  CheckArtifact(flare.glare, "flare.glare", 1e3);
  Require(FiniteNonNegative(flare.veil_exponent), "flare.veil_exponent", "must be finite and >= 0");
  Require(FinitePositive(flare.glare_radius_px), "flare.glare_radius_px", "must be finite and > 0");
}

SensorOptions SensorOptions::Ideal() {
  SensorOptions o;
  o.read_noise_e = 0.0;
  o.shot_noise = false;
  o.white_balance = {1.0, 1.0, 1.0};
  o.radiance_to_electrons = {30000.0, 30000.0, 30000.0};
  o.vignetting.enabled = false;
  o.bloom.artifact.enabled = false;
  o.smear.artifact.enabled = false;
  o.flare.veil.enabled = false;
  o.flare.veil_scene.enabled = false;
  o.flare.glare.enabled = false;
  return o;
}

SensorOptions SensorOptions::Worn() {
  SensorOptions o;
  o.smear.artifact = {true, 1e-4};
  o.bloom.artifact = {true, 0.01};
  o.flare.veil = {true, 0.03};
  o.flare.veil_scene = {true, 0.01};
  o.read_noise_e = 12.0;
  return o;
}

std::array<double, 3> RelativeToRadiance(const SensorOptions& options) {
  std::array<double, 3> f{};
  for (int c = 0; c < 3; ++c) f[c] = options.gain_e_per_dn / options.radiance_to_electrons[c];
  return f;
}

}  // namespace skydome
