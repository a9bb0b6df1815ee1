// The shots' times along the drive.
#include "synth_time.hpp"

#include <cmath>
#include <cstdint>

namespace skydome::synth {

UtcTime AddSeconds(const UtcTime& t, double seconds) {
  const double total = t.fraction_s + seconds;
  const double whole = std::floor(total);
  UtcTime out;
  out.unix_seconds = t.unix_seconds + static_cast<std::int64_t>(whole);
  out.fraction_s = total - whole;
  return out;
}

}  // namespace skydome::synth
