#pragma once
// Internal to segment_synthesizer.cpp: the shots' times along the drive.
#include "skydome/core/time.hpp"

namespace skydome::synth {

/// `t` plus `seconds` (>= 0 or not), the fraction kept in [0, 1).
UtcTime AddSeconds(const UtcTime& t, double seconds);

}  // namespace skydome::synth
