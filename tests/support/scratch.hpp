#pragma once
// Scratch files for tests. ctest runs tests in parallel, each in its own process, so every process
// gets its own folder: two tests writing "garbage.ply" must not race.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace skydome::test {

inline std::filesystem::path ScratchDir() {
  const auto dir = std::filesystem::path(SKYDOME_BINARY_DIR) / "test_tmp" /
                   ("pid" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string ScratchPath(const std::string& name) { return (ScratchDir() / name).string(); }

/// Writes `bytes` to a scratch file `name` and returns its path.
inline std::string WriteScratch(const std::string& name, const std::string& bytes) {
  const std::string path = ScratchPath(name);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

}  // namespace skydome::test
