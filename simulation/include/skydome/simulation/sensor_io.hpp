#pragma once
// Files of an exposure as a segment holds them (CONTRACT.md, "Pixel values"): the stored image as
// a 16-bit PNG holding the bit_depth-bit values in the low bits, the flat-field as a float EXR.
#include <string>

#include "skydome/simulation/flat_field.hpp"
#include "skydome/simulation/sensor_model.hpp"

namespace skydome {

/// Writes `out.dn` as a 16-bit, 3-channel PNG (R, G, B as any PNG reader sees them). Throws
/// ProcessingError when the file cannot be written.
void WriteStoredImagePng(const std::string& path, const SensorOutput& out);

/// Writes `flat` as a float32 EXR with channels R, G, B, the image's size. Throws ProcessingError
/// when the file cannot be written.
void WriteFlatFieldExr(const std::string& path, const FlatField& flat);
/// Same as a half-float (OpenEXR HALF, ZIP-compressed) EXR: a twentieth of the size of a smooth
/// float32 file, each factor rounded to half (relative error <= 2^-11). Still a float EXR to the
/// contract (core's LoadFlatField reads HALF and FLOAT).
void WriteFlatFieldHalfExr(const std::string& path, const FlatField& flat);

}  // namespace skydome
