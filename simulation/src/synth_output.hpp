#pragma once
// Internal to segment_synthesizer.cpp: the output folder, written whole or not at all.
#include <filesystem>

#include "skydome/core/time.hpp"

namespace skydome::synth {

/// Files are made under DIR/.partial-<pid>/; Commit() moves each top-level entry into DIR
/// (replacing an older one of the same name). Destroyed without Commit(): the partial folder is
/// removed, and DIR too when this object created it.
class StagedOutput {
 public:
  /// Throws InputError when `dir` exists and is not a folder, ProcessingError when it cannot be made.
  explicit StagedOutput(const std::filesystem::path& dir);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  const std::filesystem::path& partial_dir() const { return partial_; }
  void Commit();

 private:
  std::filesystem::path dir_, partial_;
  bool created_dir_ = false;
  bool committed_ = false;
};

/// `t` plus `seconds` (>= 0 or not), the fraction kept in [0, 1).
UtcTime AddSeconds(const UtcTime& t, double seconds);

}  // namespace skydome::synth
