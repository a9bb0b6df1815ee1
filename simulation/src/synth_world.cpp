// The true world of a synthetic segment: the procedural street, or the user's city model.
#include "synth_world.hpp"

#include <algorithm>

#include "skydome/core/error.hpp"
#include "skydome/simulation/street_scene_city.hpp"

namespace skydome::synth {

World BuildWorld(const SynthOptions& o, const EnuFrame& frame) {
  if (o.city_file.empty()) {
    StreetScene scene = BuildStreetScene(o.street);
    Trajectory trajectory = Trajectory::AlongStreet(scene, o.trajectory);
    return {std::move(scene), std::move(trajectory), std::nullopt, 0.0};
  }
  UserCity city = LoadUserCity(o.city_file, frame);
  CityPathOptions path_options;
  path_options.max_length_m = std::max(o.trajectory.length_m, path_options.min_length_m);
  CityPath path;
  try {
    path = FindCityPath(city.mesh_enu, path_options);
  } catch (const InputError& e) {
    throw InputError("--city " + o.city_file.string() + ": " + e.what());
  }
  TrajectoryOptions t = o.trajectory;
  t.length_m = std::min(t.length_m, path.length_m);
  StreetScene scene = SceneFromCityMesh(city.mesh_enu, path.start_enu.z());
  Trajectory trajectory = Trajectory::Straight(path.start_enu, path.heading_deg, t);
  return {std::move(scene), std::move(trajectory), std::move(city), path.start_enu.z()};
}

}  // namespace skydome::synth
