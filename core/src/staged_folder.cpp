// An output folder: staged, then moved into place.
#include "skydome/core/staged_folder.hpp"

#include <unistd.h>

#include <system_error>
#include <vector>

#include "skydome/core/error.hpp"

namespace skydome {

namespace fs = std::filesystem;

StagedFolder::StagedFolder(const fs::path& dir, const std::string& option) : dir_(dir) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec)) {
    throw InputError(option + " " + dir_.string() + ": exists and is not a folder");
  }
  created_dir_ = !fs::exists(dir_, ec);
  fs::create_directories(dir_, ec);
  if (ec) throw ProcessingError(option + " " + dir_.string() + ": cannot create the folder: " + ec.message());
  // The pid keeps two runs into the same folder from sharing a partial folder.
  partial_ = dir_ / (".partial-" + std::to_string(::getpid()));
  fs::remove_all(partial_, ec);
  fs::create_directories(partial_, ec);
  if (ec) throw ProcessingError(partial_.string() + ": cannot create the folder: " + ec.message());
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(partial_, ec);
  if (created_dir_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
}

void StagedFolder::Commit(const std::string& last) {
  std::vector<fs::path> entries;
  for (const auto& entry : fs::directory_iterator(partial_)) {
    if (last.empty() || entry.path().filename() != last) entries.push_back(entry.path());
  }
  if (!last.empty() && fs::exists(partial_ / last)) entries.push_back(partial_ / last);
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

}  // namespace skydome
