// Equal-area cells over the upper hemisphere and a capped, hash-ordered pick per cell.
#include "skydome/sky/dome_subsampling.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>

#include "skydome/core/error.hpp"
#include "sample_hash.hpp"
#include "sky_sample_checks.hpp"

namespace skydome {
namespace {

void CheckOptions(const DomeSubsamplingOptions& o) {
  if (o.zenith_bands < 1 || o.azimuth_sectors < 1 || o.max_per_cell < 1) {
    throw InputError("DomeSubsamplingOptions: zenith_bands, azimuth_sectors and max_per_cell must be >= 1");
  }
}

// Every sample above the horizon with its rank inside its cell in the order of a seeded hash of
// its content (the input order does not matter), sorted by (cell, rank).
struct CellRank {
  std::size_t index;
  int rank;
};

std::vector<CellRank> RanksInCells(const std::vector<SkySample>& samples, const DomeSubsamplingOptions& options,
                                   const char* what) {
  CheckOptions(options);
  struct Key {
    int cell;
    std::uint64_t hash;
    std::size_t index;
  };
  std::vector<Key> keys;
  keys.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    detail::CheckSkySample(samples[i], i, what);
    const int cell = DomeCellIndex(samples[i].dir_enu, options);
    if (cell >= 0) keys.push_back({cell, detail::SampleContentHash(samples[i], options.seed), i});
  }
  std::sort(keys.begin(), keys.end(), [](const Key& l, const Key& r) {
    return std::tie(l.cell, l.hash, l.index) < std::tie(r.cell, r.hash, r.index);
  });
  std::vector<CellRank> out;
  out.reserve(keys.size());
  int run = 0;
  for (std::size_t j = 0; j < keys.size(); ++j) {
    run = (j > 0 && keys[j].cell == keys[j - 1].cell) ? run + 1 : 0;
    out.push_back({keys[j].index, run});
  }
  return out;
}

}  // namespace

int DomeCellIndex(const Eigen::Vector3d& dir_enu, const DomeSubsamplingOptions& options) {
  CheckOptions(options);
  if (!dir_enu.allFinite() || dir_enu.squaredNorm() == 0) {
    throw InputError("DomeCellIndex: the direction must be finite and non-zero");
  }
  const Eigen::Vector3d d = dir_enu.normalized();
  if (d.z() < 0) return -1;
  const int band = std::min(static_cast<int>((1.0 - d.z()) * options.zenith_bands), options.zenith_bands - 1);
  double azimuth = std::atan2(d.x(), d.y());
  if (azimuth < 0) azimuth += 2 * std::numbers::pi;
  const int sector = std::min(static_cast<int>(azimuth / (2 * std::numbers::pi) * options.azimuth_sectors),
                              options.azimuth_sectors - 1);
  return band * options.azimuth_sectors + sector;
}

double DomeCellSolidAngleSr(const DomeSubsamplingOptions& options) {
  CheckOptions(options);
  return 2 * std::numbers::pi / (static_cast<double>(options.zenith_bands) * options.azimuth_sectors);
}

std::vector<SkySample> SubsampleEvenlyOverDome(const std::vector<SkySample>& samples,
                                               const DomeSubsamplingOptions& options) {
  std::vector<std::size_t> kept;
  const std::vector<CellRank> ranks = RanksInCells(samples, options, "SubsampleEvenlyOverDome");
  for (const CellRank& r : ranks) {
    if (r.rank < options.max_per_cell) kept.push_back(r.index);
  }
  std::sort(kept.begin(), kept.end());
  std::vector<SkySample> out;
  out.reserve(kept.size());
  for (std::size_t i : kept) out.push_back(samples[i]);
  return out;
}

std::vector<std::vector<SkySample>> DealEvenlyOverDome(const std::vector<SkySample>& samples, int bags,
                                                       const DomeSubsamplingOptions& options) {
  if (bags < 1) throw InputError("DealEvenlyOverDome: bags must be >= 1, not " + std::to_string(bags));
  std::vector<CellRank> ranks = RanksInCells(samples, options, "DealEvenlyOverDome");
  std::sort(ranks.begin(), ranks.end(), [](const CellRank& l, const CellRank& r) { return l.index < r.index; });
  std::vector<std::vector<SkySample>> out(static_cast<std::size_t>(bags));
  for (const CellRank& r : ranks) out[static_cast<std::size_t>(r.rank % bags)].push_back(samples[r.index]);
  return out;
}

std::vector<SkySample> SubsampleKeepingReliabilityApart(const std::vector<SkySample>& samples,
                                                        const DomeSubsamplingOptions& options) {
  std::vector<SkySample> reliable, unreliable;
  for (const SkySample& s : samples) (s.reliable ? reliable : unreliable).push_back(s);
  std::vector<SkySample> out = SubsampleEvenlyOverDome(reliable, options);
  const std::vector<SkySample> rest = SubsampleEvenlyOverDome(unreliable, options);
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

}  // namespace skydome
