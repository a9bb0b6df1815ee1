// `skydome eval`'s light part: the result's domes in the light simulation of the paper's 4.2.
#include "eval_light.hpp"

#include <cstdio>

#include "skydome/core/error.hpp"
#include "skydome/simulation/street_light.hpp"
#include "skydome/sky/dome_io.hpp"

namespace skydome::cli {

namespace fs = std::filesystem;

std::optional<LightEvaluation> EvaluateLight(const fs::path& truth_dir, const fs::path& result_dir,
                                             const Eigen::Vector3d& relative_to_truth,
                                             const EvalLightOptions& options, std::vector<std::string>& warnings) {
  const fs::path segment_dir = (truth_dir / "").parent_path().parent_path();
  LightWorld world;
  std::vector<LightProbe> probes;
  try {
    Eigen::Vector3d centre;
    Eigen::Vector2d axis;
    world = LoadSegmentLightWorld(segment_dir, &centre, &axis);
    probes = ChooseStreetProbes(world, centre, axis, options.threads);
  } catch (const InputError& e) {
    warnings.push_back(std::string("light simulation not run: ") + e.what());
    return std::nullopt;
  }
  std::vector<NamedDome> domes{LoadTruthDome(segment_dir)};
  for (const auto& [name, file] : {std::pair{"corrected", "dome.exr"}, std::pair{"model", "dome_model.exr"},
                                   std::pair{"uncorrected", "dome_uncorrected.exr"}}) {
    const fs::path path = result_dir / file;
    if (!fs::is_regular_file(path)) continue;
    domes.push_back({name, ReadDomeExr(path), {relative_to_truth.x(), relative_to_truth.y(), relative_to_truth.z()},
                     path.string()});
  }
  StreetLightOptions o;
  o.paths_per_probe = options.paths_per_probe;
  o.threads = options.threads;
  const StreetLightResult r = SimulateLight(world, probes, domes, o);

  LightEvaluation out;
  out.world = r.world;
  out.interreflections = r.options.interreflections;
  out.paths_per_probe = r.options.paths_per_probe;
  out.sun_exclusion_deg = r.options.sun_exclusion_deg;
  for (const auto& p : r.probes) {
    LightProbeEvaluation q;
    q.name = p.probe.name;
    q.sunlit = p.probe.sunlit;
    q.position_enu = p.probe.position_enu;
    q.normal_enu = p.probe.normal_enu;
    q.material = p.probe.material;
    q.shadow_caster = p.probe.shadow_caster;
    q.sun_part_rgb = p.sun_part_rgb;
    for (const auto& d : p.domes) {
      q.domes.push_back({d.dome, d.radiance_rgb, d.standard_error_rgb, d.relative_difference_rgb,
                         d.relative_difference_se_rgb});
    }
    out.probes.push_back(std::move(q));
  }
  return out;
}

std::string FormatLight(const LightEvaluation& light) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line,
                "\nLight simulation (paper section 4.2): radiance reflected at two street points, %d "
                "interreflections, %d paths per probe, the truth's sun, dome lookups within %.1f deg of the sun "
                "left out\n  world: %s\n",
                light.interreflections, light.paths_per_probe, light.sun_exclusion_deg, light.world.c_str());
  s += line;
  for (const auto& p : light.probes) {
    std::snprintf(line, sizeof line, "  probe %s (%s) at ENU (%.2f, %.2f, %.2f) m, %s%s%s\n", p.name.c_str(),
                  p.sunlit ? "sunlit" : "shadowed", p.position_enu.x(), p.position_enu.y(), p.position_enu.z(),
                  p.material.c_str(), p.shadow_caster.empty() ? "" : ", shadow of ", p.shadow_caster.c_str());
    s += line;
    s += "    dome          radiance R (+-se)          dR/R % (+-se)    dG/G %   dB/B %\n";
    for (const auto& d : p.domes) {
      std::snprintf(line, sizeof line, "    %-13s %-10.5g (+-%-8.2g)  %+7.2f (+-%.2f)  %+7.2f  %+7.2f\n",
                    d.dome.c_str(), d.radiance_rgb.x(), d.standard_error_rgb.x(), 100 * d.relative_difference_rgb.x(),
                    100 * d.relative_difference_se_rgb.x(), 100 * d.relative_difference_rgb.y(),
                    100 * d.relative_difference_rgb.z());
      s += line;
    }
  }
  return s;
}

}  // namespace skydome::cli
