#pragma once
// UTC instants. ISO 8601 text with an explicit zone ("Z" or ±hh:mm) is parsed by hand: GCC 12's
// <chrono> has no parse.
#include <cstdint>
#include <string>
#include <string_view>

namespace skydome {

/// An instant in UTC, as whole seconds since 1970-01-01T00:00:00Z (POSIX, no leap seconds counted)
/// plus a fraction in [0, 1).
struct UtcTime {
  std::int64_t unix_seconds = 0;
  double fraction_s = 0;

  /// Julian date (UT), for the solar position.
  double JulianDay() const;
  /// "YYYY-MM-DDThh:mm:ss.sssZ", millisecond precision.
  std::string ToIso8601() const;
};

/// Parses "YYYY-MM-DDThh:mm[:ss[.fff...]](Z|±hh[:mm]|±hhmm)". A text without a zone, or with an
/// invalid date or time field, throws InputError naming the text. A leap second (ss = 60) is
/// accepted and mapped onto the first instant of the next second, as POSIX time does.
UtcTime ParseIso8601(std::string_view text);

}  // namespace skydome
