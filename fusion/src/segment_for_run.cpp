// The manifest of a run: checked like LoadSegmentManifest does, except that an image whose file is
// there but cannot be decoded is left for the run to skip (CONTRACT.md: one bad image must not
// cost the segment).
#include <system_error>

#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/fusion/reconstruction.hpp"

namespace skydome {
namespace {

void RequireFile(const std::string& where, const std::string& key, const std::string& relative,
                 const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(where + key + ": " + relative +
                     " not found (looked for " + path.string() + ")");
  }
}

std::string Size(int w, int h) { return std::to_string(w) + " x " + std::to_string(h); }

}  // namespace

SegmentManifest LoadSegmentForRun(const std::filesystem::path& manifest_json) {
  LoadOptions options;
  options.check_files = false;
  SegmentManifest m = LoadSegmentManifest(manifest_json, options);
  const std::string where = manifest_json.string() + ": ";
  for (const auto& [name, camera] : m.cameras) {
    if (!camera.flat_field.empty()) {
      RequireFile(where, "cameras." + name + ".flat_field", camera.flat_field.filename().string(),
                  camera.flat_field);
    }
  }
  for (std::size_t i = 0; i < m.images.size(); ++i) {
    const ImageEntry& image = m.images[i];
    const std::string key = "images[" + std::to_string(i) + "].file";
    RequireFile(where, key, image.file, image.path);
    ImageInfo info;
    try {
      info = ReadImageInfo(image.path);
    } catch (const InputError&) {
      continue;  // undecodable: skipped by the run with a warning
    }
    const CameraIntrinsics& k = m.cameras.at(image.camera).intrinsics;
    if (info.width_px != k.width_px || info.height_px != k.height_px) {
      throw InputError(where + key + ": " + image.file + " is " + Size(info.width_px, info.height_px) +
                       " but camera \"" + image.camera + "\" is " + Size(k.width_px, k.height_px));
    }
  }
  for (std::size_t i = 0; i < m.geometry.size(); ++i) {
    RequireFile(where, "geometry[" + std::to_string(i) + "].file", m.geometry[i].file,
                m.geometry[i].path);
  }
  return m;
}

}  // namespace skydome
