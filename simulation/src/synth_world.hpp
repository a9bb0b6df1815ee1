#pragma once
// Internal to simulation/: the true world of a synthetic segment from its options, shared by the
// synthesizer and the light simulation (street_light), so both use the very same world.
#include <optional>

#include "skydome/core/geodesy.hpp"
#include "skydome/simulation/street_scene.hpp"
#include "skydome/simulation/synth_presets.hpp"
#include "skydome/simulation/trajectory.hpp"
#include "synth_city.hpp"

namespace skydome::synth {

struct World {
  StreetScene scene;
  Trajectory trajectory;
  std::optional<UserCity> city;
  double ground_z_m = 0;  ///< the ground plane's height (ENU)
};

/// The procedural street (o.street), or with o.city_file the user's city model with a straight
/// drive along its widest street. Throws InputError for a bad city model.
World BuildWorld(const SynthOptions& o, const EnuFrame& frame);

}  // namespace skydome::synth
