#pragma once
// What `skydome info` says of a segment's geometry: each source read into ENU, its size, extent
// and classes. Reading them is the validation: a truncated LAS or a wrong crs is an InputError.
#include <string>

#include "skydome/core/segment_manifest.hpp"

namespace skydome {

/// One block of text, a few lines per geometry source; "" when the manifest has none.
/// Throws InputError naming the file when a source cannot be read or lands far from the origin.
std::string SummariseGeometry(const SegmentManifest& manifest);

}  // namespace skydome
