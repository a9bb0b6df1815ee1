#pragma once
// Scratch files for tests. ctest runs tests in parallel, each in its own process, so every process
// gets its own folder: two tests writing "garbage.ply" must not race.
#include <gtest/gtest.h>
#include <unistd.h>

#include <exception>
#include <filesystem>
#include <functional>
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


/// A fixture with a fresh scratch folder per test, removed afterwards.
class ScratchFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = ScratchDir() / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::filesystem::path Path(const std::string& name) const { return folder_ / name; }
  std::filesystem::path folder_;
};

/// The message of the exception `f` throws, "" if none.
inline std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace skydome::test
