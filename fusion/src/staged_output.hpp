#pragma once
// Internal: an output folder filled under OUT/.partial-<pid>/ and moved into place when whole.
#include <filesystem>
#include <string>
#include <vector>

namespace skydome::fusion_internal {

class StagedOutput {
 public:
  /// Makes `dir` (if needed) and a fresh partial folder in it. InputError when `dir` exists and
  /// is not a folder, ProcessingError when a folder cannot be made.
  explicit StagedOutput(const std::filesystem::path& dir);
  /// Without Commit: removes the partial folder (and `dir` when this object made it and it is
  /// empty).
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  const std::filesystem::path& partial_dir() const { return partial_; }
  /// Moves every top-level entry of the partial folder into `dir`, replacing same-named ones,
  /// `last` (e.g. report.json) after all others.
  void Commit(const std::string& last);

 private:
  std::filesystem::path dir_, partial_;
  bool created_dir_ = false;
  bool committed_ = false;
};

}  // namespace skydome::fusion_internal
