// `skydome info SEGMENT.json`: validates a manifest and prints its summary.
#include <iostream>
#include <string>

#include "commands.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "skydome/core/segment_summary.hpp"
#include "skydome/lidar/geometry_summary.hpp"

namespace skydome::cli {

void AddInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "info",
      "Validate a segment manifest and summarise it (cameras, images, trajectory, geometry)");
  auto manifest_path = std::make_shared<std::string>();
  cmd->add_option("SEGMENT", *manifest_path, "the segment manifest (segment.json)")->required();
  auto skip_geometry = std::make_shared<bool>(false);
  cmd->add_flag("--no-geometry", *skip_geometry,
                "do not read the geometry sources (by default each is read into ENU and summarised)");
  cmd->callback([manifest_path, skip_geometry] {
    const SegmentManifest manifest = LoadSegmentManifest(*manifest_path);
    // Read everything before printing anything: bad input prints only the error.
    const std::string geometry = *skip_geometry ? "" : SummariseGeometry(manifest);
    std::cout << SummariseSegment(manifest) << geometry;
  });
}

}  // namespace skydome::cli
