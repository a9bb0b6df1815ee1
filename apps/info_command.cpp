// `skydome info SEGMENT.json`: validates a manifest and prints its summary.
#include <iostream>
#include <string>

#include "commands.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "skydome/core/segment_summary.hpp"

namespace skydome::cli {

void AddInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "info",
      "Validate a segment manifest and summarise it (cameras, images, trajectory, geometry)");
  auto manifest_path = std::make_shared<std::string>();
  cmd->add_option("SEGMENT", *manifest_path, "the segment manifest (segment.json)")->required();
  cmd->callback([manifest_path] {
    const SegmentManifest manifest = LoadSegmentManifest(*manifest_path);
    std::cout << SummariseSegment(manifest);
  });
}

}  // namespace skydome::cli
