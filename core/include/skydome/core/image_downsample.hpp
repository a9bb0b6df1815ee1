#pragma once
// Images and cameras at 1/F of their size (`skydome run --image-downsample F`): each F x F block
// of pixels is represented by one of its own pixels, and the camera is the one whose pixels those
// are. The per-image work then costs about 1/F^2; the masks go back to the image's size.
//
// One pixel, not the block's mean: a block across the edge of the sky would average sky and wall
// into a radiance that is neither: a 4 deg strip of sky between walls (tests/fusion/
// test_pipeline_extremes.cpp) had 14 % observed dome error with block means at F = 2, 1.0 % with
// the pixels picked at F = 5.
#include <cstdint>
#include <string>
#include <vector>

#include "skydome/core/camera_intrinsics.hpp"
#include "skydome/core/linear_image.hpp"
#include "skydome/core/radiometry.hpp"

namespace skydome {

inline constexpr int kMaxImageDownsample = 8;

/// The downsampled size: floor(W / F) x floor(H / F). The last W mod F columns and H mod F rows
/// belong to no block.
int DownsampledSize(int full_px, int factor);

/// The pixel of each block that represents it: offset floor(F / 2) in x and y (the centre for
/// odd F), so block x' is pixel F x' + floor(F / 2).
int BlockPixelOffset(int factor);

/// The intrinsics of the downsampled image: its pixel (x', y') is the full-size pixel
/// (F x' + o, F y' + o), o = BlockPixelOffset(F) (OpenCV's convention: pixel centres at integers),
/// so fx' = fx / F, fy' = fy / F, cx' = (cx - o) / F, cy' likewise; the distortion, applied to
/// normalised coordinates, is unchanged. Throws InputError naming `where` (e.g. "cameras.left")
/// for F outside 1..kMaxImageDownsample, an image smaller than F, or an equirectangular image
/// with F > 1 (its pixel centres span the poles and both 180° columns inclusive, so every F-th of
/// them is no smaller equirectangular image).
CameraIntrinsics DownsampledIntrinsics(const CameraIntrinsics& full, int factor, const std::string& where);

/// The largest factor F in 1..kMaxImageDownsample whose downsampled pixels, at the image's centre,
/// span at most `max_pixel_angle_rad`: F / max(fx, fy) <= the angle (fx, fy in pixels per radian
/// there, for the perspective and fisheye models). Equirectangular images get 1 (they cannot be
/// downsampled). Throws InputError for an angle that is not finite and > 0.
int DownsampleForPixelAngle(const CameraIntrinsics& full, double max_pixel_angle_rad);

/// Each block's representing pixel (BlockPixelOffset). A block with any channel clipped in any of
/// its pixels is clipped in that channel: the clipping (and the bloom grown around it) is found
/// even where it does not reach the picked pixel. Factor 1 returns a copy.
LinearImage DownsampleBlocks(const LinearImage& full, int factor);

/// The flat-field at the same pixels.
FlatField DownsampleBlocks(const FlatField& full, int factor);

/// Per-pixel labels of the downsampled image back at full size: every pixel of a block takes the
/// block's label, the pixels of no block get 0 (not sky). Throws std::invalid_argument when
/// `labels` is not DownsampledSize(full_width) x DownsampledSize(full_height).
std::vector<std::uint8_t> UpsampleLabels(const std::vector<std::uint8_t>& labels, int factor, int full_width_px,
                                         int full_height_px);

}  // namespace skydome
