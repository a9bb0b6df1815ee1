// The light simulation's result as a plain-text table (figure 9 as numbers).
#include <cstdio>
#include <string>

#include "skydome/simulation/street_light.hpp"

namespace skydome {
namespace {

std::string Printf(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

}  // namespace

std::string FormatStreetLight(const StreetLightResult& r) {
  std::string out;
  const auto& o = r.options;
  out += "light simulation (paper 4.2, figure 9): " + r.world + "\n";
  out += Printf("  %d interreflections, %d paths per probe (%d batches), seed %llu, dome lookups within %.1f deg of "
                "the sun excluded\n",
                o.interreflections, o.paths_per_probe, o.batches, static_cast<unsigned long long>(o.seed),
                o.sun_exclusion_deg);
  out += Printf("  sun direction ENU (%.4f, %.4f, %.4f), direct irradiance RGB (%.4g, %.4g, %.4g), the same for every "
                "dome\n",
                r.sun_direction_enu.x(), r.sun_direction_enu.y(), r.sun_direction_enu.z(), r.sun_irradiance_rgb.x(),
                r.sun_irradiance_rgb.y(), r.sun_irradiance_rgb.z());
  for (const auto& p : r.probes) {
    const auto& q = p.probe;
    out += Printf("  probe %s (%s): ENU (%.2f, %.2f, %.3f) m, normal (%.2f, %.2f, %.2f), %s, albedo (%.3f, %.3f, "
                  "%.3f), %.1f m from the centre",
                  q.name.c_str(), q.sunlit ? "sunlit" : "shadowed", q.position_enu.x(), q.position_enu.y(),
                  q.position_enu.z(), q.normal_enu.x(), q.normal_enu.y(), q.normal_enu.z(), q.material.c_str(),
                  q.albedo_rgb.x(), q.albedo_rgb.y(), q.albedo_rgb.z(), q.distance_to_centre_m);
    if (!q.sunlit && !q.shadow_caster.empty()) out += ", shadow of " + q.shadow_caster;
    out += Printf("\n    sun's part (R, G, B): %.5g %.5g %.5g\n", p.sun_part_rgb.x(), p.sun_part_rgb.y(),
                  p.sun_part_rgb.z());
    out += "    dome                   R (+-se)             G          B          dR/R (+-se)        dG/G      dB/B\n";
    for (const auto& d : p.domes) {
      out += Printf("    %-22s %-9.5g (+-%-7.2g) %-9.5g  %-9.5g  %+7.2f%% (+-%.2f%%)  %+7.2f%%  %+7.2f%%\n", d.dome.c_str(),
                    d.radiance_rgb.x(), d.standard_error_rgb.x(), d.radiance_rgb.y(), d.radiance_rgb.z(),
                    100 * d.relative_difference_rgb.x(), 100 * d.relative_difference_se_rgb.x(),
                    100 * d.relative_difference_rgb.y(), 100 * d.relative_difference_rgb.z());
    }
  }
  return out;
}

}  // namespace skydome
