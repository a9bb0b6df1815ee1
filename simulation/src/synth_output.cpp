// The output folder of `skydome synth`: staged, then moved into place.
#include "synth_output.hpp"

#include <unistd.h>

#include <cmath>
#include <system_error>

#include "skydome/core/error.hpp"

namespace skydome::synth {

namespace fs = std::filesystem;

StagedOutput::StagedOutput(const fs::path& dir) : dir_(dir) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec)) {
    throw InputError("--out " + dir_.string() + ": exists and is not a folder");
  }
  created_dir_ = !fs::exists(dir_, ec);
  fs::create_directories(dir_, ec);
  if (ec) throw ProcessingError("--out " + dir_.string() + ": cannot create the folder: " + ec.message());
  partial_ = dir_ / (".partial-" + std::to_string(::getpid()));
  fs::remove_all(partial_, ec);
  fs::create_directories(partial_ / "images", ec);
  if (ec) throw ProcessingError(partial_.string() + ": cannot create the folder: " + ec.message());
}

StagedOutput::~StagedOutput() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(partial_, ec);
  if (created_dir_) fs::remove_all(dir_, ec);
}

void StagedOutput::Commit() {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(partial_)) {
    const fs::path target = dir_ / entry.path().filename();
    fs::remove_all(target, ec);
    fs::rename(entry.path(), target, ec);
    if (ec) throw ProcessingError(target.string() + ": cannot move into place: " + ec.message());
  }
  fs::remove_all(partial_, ec);
  committed_ = true;
}

UtcTime AddSeconds(const UtcTime& t, double seconds) {
  const double total = t.fraction_s + seconds;
  const double whole = std::floor(total);
  UtcTime out;
  out.unix_seconds = t.unix_seconds + static_cast<std::int64_t>(whole);
  out.fraction_s = total - whole;
  return out;
}

}  // namespace skydome::synth
