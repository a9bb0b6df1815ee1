#pragma once
// Even subsampling of sky samples over the upper hemisphere, so that a region dense in pixels (the
// part of the sky most images see) does not dominate a fit. The cells are an equal-area partition:
// `zenith_bands` bands of equal width in cos(zenith) (equal area by Archimedes' hat-box theorem),
// each cut into `azimuth_sectors` equal sectors, so every cell is 2 pi / (bands * sectors) sr.
#include <cstdint>
#include <vector>

#include "skydome/sky/sky_sample.hpp"

namespace skydome {

struct DomeSubsamplingOptions {
  /// Bands of equal width in cos(zenith) over [0, 1]. Default 16.
  int zenith_bands = 16;
  /// Sectors of equal azimuth width per band. Default 32 (512 cells of 0.0123 sr).
  int azimuth_sectors = 32;
  /// At most this many samples are kept per cell. Default 16.
  int max_per_cell = 16;
  /// Seed of the hash that orders the samples inside a cell. Default 0.
  std::uint64_t seed = 0;
};

/// The cell of a direction: band * azimuth_sectors + sector, or -1 below the horizon (up < 0).
/// Throws InputError on a zero or non-finite direction or bad options.
int DomeCellIndex(const Eigen::Vector3d& dir_enu, const DomeSubsamplingOptions& options);

/// The solid angle of one cell, sr.
double DomeCellSolidAngleSr(const DomeSubsamplingOptions& options);

/// Keeps at most max_per_cell samples per cell; samples below the horizon are dropped. Within a
/// cell the kept ones are those first in the order of a seeded hash of the sample's content
/// (direction bits and source id), so the choice does not depend on the input order and is
/// spread over the cell rather than drawn to its centre. The kept samples keep their input order.
std::vector<SkySample> SubsampleEvenlyOverDome(const std::vector<SkySample>& samples,
                                               const DomeSubsamplingOptions& options = {});

/// Deals every cell's samples, in the order of the same seeded content hash, round-robin into
/// `bags` disjoint sets (max_per_cell is ignored): each set thins every cell alike, so each is an
/// even subsample of the dome, and together they hold every sample above the horizon once. Each
/// set keeps the input order. Throws InputError when bags < 1, on a bad sample or bad options.
std::vector<std::vector<SkySample>> DealEvenlyOverDome(const std::vector<SkySample>& samples, int bags,
                                                       const DomeSubsamplingOptions& options = {});

/// SubsampleEvenlyOverDome on the reliable and on the unreliable samples apart, the reliable first:
/// a fit takes the reliable ones and must not lose cells to images with the sun in front.
std::vector<SkySample> SubsampleKeepingReliabilityApart(const std::vector<SkySample>& samples,
                                                        const DomeSubsamplingOptions& options = {});

}  // namespace skydome
