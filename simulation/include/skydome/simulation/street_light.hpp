#pragma once
// The light simulation of the paper's section 4.2 (figure 9): the radiance that two points of the
// street reflect, simulated by path tracing with 2 interreflections in the synthetic segment's TRUE
// world, under the true sky and under reconstructed domes. The sun's direct light is the truth's in
// every case (truth.json's direction and direct irradiance, with shadow rays); only the dome
// differs, and every dome is evaluated on the very same paths (common random numbers), so the
// differences between domes carry no sampling noise of their own. docs/light_simulation.md.
//
// Units: the truth dome's (the true sky's linear camera RGB); irradiance is that unit times sr.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "skydome/lidar/triangle_mesh.hpp"
#include "skydome/simulation/materials.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace skydome {

/// A sky dome to light the world with. Its value along a direction, times `to_truth_rgb` per
/// channel, is the sky radiance in the truth's units: 1 for the truth dome, truth.json's
/// `relative_to_truth` for a dome of contract relative radiance (the caller decides).
struct NamedDome {
  std::string name;  ///< e.g. "truth", "dome", "perez"
  Dome dome;
  std::array<double, 3> to_truth_rgb{1.0, 1.0, 1.0};
  std::string source;  ///< the file it came from, for messages ("" when made in memory)
};

struct StreetLightOptions {
  /// Reflections off the scene between the light (sky or sun) and the probe point, the probe's
  /// own reflection towards the viewer not counted: 2 (the paper) counts the light paths
  /// sky/sun -> probe, sky/sun -> B -> probe and sky/sun -> A -> B -> probe. In [0, 8].
  int interreflections = 2;
  /// Monte Carlo paths per probe, split into `batches` independent replicas (their spread gives
  /// the standard error); a multiple of `batches`, >= 2 batches.
  int paths_per_probe = 1 << 16;
  int batches = 32;
  /// Every dome's lookups within this angle of the sun's centre count as 0, for every dome alike: a
  /// reconstructed dome may hold the sun's bright region, whose light the sun's direct term
  /// already carries. 3 deg: the contract's dome measure. In [0, 20].
  double sun_exclusion_deg = 3.0;
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0: TBB's default. The result does not depend on it.

  /// Throws InputError naming the field.
  void Check() const;
};

/// The scene the light is simulated in: Lambertian triangles (each material's albedo; glass as a
/// Lambertian of its albedo, its mirror reflection left out) and the sun.
struct LightWorld {
  TriangleMesh mesh;
  std::vector<std::uint16_t> triangle_material;  ///< per triangle, index into materials
  std::vector<MaterialInfo> materials;
  Eigen::Vector3d sun_direction_enu = Eigen::Vector3d::UnitZ();   ///< unit, towards the sun's centre
  Eigen::Vector3d sun_irradiance_rgb = Eigen::Vector3d::Zero();   ///< direct, at normal incidence
  double sun_angular_radius_rad = 0.53 / 2 * 3.14159265358979323846 / 180;
  std::string description;  ///< what it is (preset, seed, or the city model's file)
};

/// A point the radiance is computed at.
struct LightProbe {
  std::string name;  ///< "A" (sunlit), "B" (shadowed), or the test's
  Eigen::Vector3d position_enu = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_enu = Eigen::Vector3d::UnitZ();  ///< unit, the side the viewer is on
  Eigen::Vector3d albedo_rgb = Eigen::Vector3d::Constant(0.5);
  std::string material;  ///< name of the surface's material
  bool sunlit = false;   ///< the sun's whole disk seen (from the probe search)
  std::string shadow_caster;  ///< for a shadowed probe: the object that hides the sun
  double distance_to_centre_m = 0;  ///< horizontal distance to the segment's centre
};

/// One dome's light at one probe. Radiance reflected by the probe (Lambertian: the same towards
/// every viewer), truth units.
struct DomeLight {
  std::string dome;
  Eigen::Vector3d radiance_rgb = Eigen::Vector3d::Zero();
  Eigen::Vector3d standard_error_rgb = Eigen::Vector3d::Zero();
  /// (radiance - reference's) / reference's, per channel, and its standard error (from the
  /// per-path differences: common random numbers make it far smaller than the radiance's).
  Eigen::Vector3d relative_difference_rgb = Eigen::Vector3d::Zero();
  Eigen::Vector3d relative_difference_se_rgb = Eigen::Vector3d::Zero();
};

struct ProbeLight {
  LightProbe probe;
  /// The part of every dome's radiance that the sun's direct light brings (at the probe and at
  /// the surfaces it sees): the same for every dome.
  Eigen::Vector3d sun_part_rgb = Eigen::Vector3d::Zero();
  std::vector<DomeLight> domes;  ///< in the order of the domes given; domes[0] is the reference
};

struct StreetLightResult {
  std::string world;  ///< LightWorld::description
  Eigen::Vector3d sun_direction_enu = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d sun_irradiance_rgb = Eigen::Vector3d::Zero();
  StreetLightOptions options;
  std::vector<ProbeLight> probes;
};

/// The radiance at each probe under each dome (domes[0] is the reference of the relative
/// differences). Throws InputError for bad options, an empty dome list, a dome of a bad grid (not
/// W = 2 H, or rgb not 3 W H values), a negative or non-finite value in a dome's upper hemisphere
/// or in a factor, a world whose materials do not match its mesh, or a probe with a non-finite
/// position or a zero normal; each message names the dome (and its source) or the field.
StreetLightResult SimulateLight(const LightWorld& world, const std::vector<LightProbe>& probes,
                                const std::vector<NamedDome>& domes, const StreetLightOptions& options);

/// The synthetic segment's true world, rebuilt from segment_dir/truth/truth.json the way `skydome
/// synth` built it (preset, size, seed; with --city the model file it records, else the copy in
/// the segment), with truth.json's sun. Throws InputError naming the file and the key when
/// truth.json is missing, unreadable or lacks a key, when a recorded option differs from what
/// the preset rebuilds, or when a city model was used and its file cannot be found.
LightWorld LoadSegmentLightWorld(const std::filesystem::path& segment_dir, Eigen::Vector3d* centre_enu = nullptr,
                                 Eigen::Vector2d* street_axis_enu = nullptr);

/// Two ground points of the street near `centre_enu` (the ground under the segment's centre):
/// "A" in the sun's full disk, "B" in the full shadow of a building, each the nearest to the
/// centre on a 0.5 m grid of the street (along +-30 m, across +-12 m of the axis) whose
/// surroundings (+-0.5 m) agree, on road or sidewalk, open to the sky above (no building
/// overhead). Deterministic. Throws InputError when no such point exists (e.g. the sun is down,
/// or no building shadow falls on the street).
std::vector<LightProbe> ChooseStreetProbes(const LightWorld& world, const Eigen::Vector3d& centre_enu,
                                           const Eigen::Vector2d& street_axis_enu, int threads = 0);

/// The truth dome (segment_dir/truth/dome.exr, factor 1, name "truth").
NamedDome LoadTruthDome(const std::filesystem::path& segment_dir);

/// truth.json's relative_to_truth (R, G, B). Throws InputError naming the file and the key when it
/// is missing, not three numbers, or not finite and > 0.
std::array<double, 3> LoadRelativeToTruth(const std::filesystem::path& segment_dir);

/// The paper's figure 9 on a synthetic segment: the world and the probes from the segment, the
/// truth dome as the reference, then `domes` (their to_truth_rgb as given).
StreetLightResult SimulateStreetLight(const std::filesystem::path& segment_dir, const std::vector<NamedDome>& domes,
                                      const StreetLightOptions& options);

/// A plain-text table: per probe its position, normal, material, sun part, and per dome R, G, B
/// with standard errors and the relative differences to the reference.
std::string FormatStreetLight(const StreetLightResult& result);

}  // namespace skydome
