#pragma once
// An output folder written whole or not at all: files are made under DIR/.partial-<pid>/ and
// moved into DIR when the caller commits, so a failed run leaves no half-written outputs.
#include <filesystem>
#include <string>

namespace skydome {

class StagedFolder {
 public:
  /// Makes `dir` (if needed) and a fresh partial folder in it. `option` names the command-line
  /// option that gave `dir` ("-o", "--out") in messages. InputError when `dir` exists and is not
  /// a folder, ProcessingError when a folder cannot be made.
  StagedFolder(const std::filesystem::path& dir, const std::string& option);
  /// Without Commit: removes the partial folder, and `dir` too when this object made it and
  /// nothing else has been put there since.
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::filesystem::path& partial_dir() const { return partial_; }
  /// Moves every top-level entry of the partial folder into `dir`, replacing same-named ones
  /// (files atomically), and `last` (e.g. report.json, whose presence says the rest is there)
  /// after all others.
  void Commit(const std::string& last = {});

 private:
  std::filesystem::path dir_, partial_;
  bool created_dir_ = false;
  bool committed_ = false;
};

}  // namespace skydome
