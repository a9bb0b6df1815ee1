#pragma once
// A scratch copy of a segment whose manifest is edited: the images are linked one by one (so that
// a test may replace some), the other folders linked whole.
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "support/scratch.hpp"

namespace skydome::test {

inline nlohmann::json ReadJsonFile(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()));
}

/// ScratchDir()/name, made from `source` (a segment folder): segment.json passed through `edit`.
inline std::filesystem::path EditedSegment(const std::filesystem::path& source, const std::string& name,
                                           const std::function<void(nlohmann::json&)>& edit) {
  namespace fs = std::filesystem;
  const fs::path dir = ScratchDir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  for (const auto& e : fs::directory_iterator(source)) {
    const std::string n = e.path().filename().string();
    if (n != "images" && n != "segment.json" && n != "truth" && e.is_directory()) fs::create_directory_symlink(e.path(), dir / n);
  }
  for (const auto& e : fs::directory_iterator(source / "images")) {
    fs::create_symlink(e.path(), dir / "images" / e.path().filename());
  }
  nlohmann::json manifest = ReadJsonFile(source / "segment.json");
  edit(manifest);
  std::ofstream(dir / "segment.json") << manifest.dump(2);
  return dir;
}

}  // namespace skydome::test
