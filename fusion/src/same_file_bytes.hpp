#pragma once
// Internal to image_stage.cpp: whether two files hold the same bytes, so that what is decoded
// from one can stand for the other (a rig's cameras given copies of one flat-field file).
#include <filesystem>

namespace skydome::fusion_internal {

/// True when both files can be read and hold the same bytes (the same path included); false
/// otherwise, a file that cannot be opened or read included (its own load then says why).
bool SameFileBytes(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace skydome::fusion_internal
