// The run's output folder: staged, then moved into place.
#include "staged_output.hpp"

#include <unistd.h>

#include <system_error>

#include "skydome/core/error.hpp"

namespace skydome::fusion_internal {

namespace fs = std::filesystem;

StagedOutput::StagedOutput(const fs::path& dir) : dir_(dir) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec)) {
    throw InputError("-o " + dir_.string() + ": exists and is not a folder");
  }
  created_dir_ = !fs::exists(dir_, ec);
  fs::create_directories(dir_, ec);
  if (ec) throw ProcessingError("-o " + dir_.string() + ": cannot create the folder: " + ec.message());
  partial_ = dir_ / (".partial-" + std::to_string(::getpid()));
  fs::remove_all(partial_, ec);
  fs::create_directories(partial_, ec);
  if (ec) throw ProcessingError(partial_.string() + ": cannot create the folder: " + ec.message());
}

StagedOutput::~StagedOutput() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(partial_, ec);
  if (created_dir_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
}

void StagedOutput::Commit(const std::string& last) {
  std::vector<fs::path> entries;
  for (const auto& entry : fs::directory_iterator(partial_)) {
    if (entry.path().filename() != last) entries.push_back(entry.path());
  }
  if (fs::exists(partial_ / last)) entries.push_back(partial_ / last);
  std::error_code ec;
  for (const fs::path& from : entries) {
    const fs::path target = dir_ / from.filename();
    if (fs::is_directory(target, ec) || fs::is_directory(from, ec)) fs::remove_all(target, ec);
    ec.clear();
    fs::rename(from, target, ec);  // a file replaces a file atomically
    if (ec) throw ProcessingError(target.string() + ": cannot move into place: " + ec.message());
  }
  fs::remove_all(partial_, ec);
  committed_ = true;
}

}  // namespace skydome::fusion_internal
