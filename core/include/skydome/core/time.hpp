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

/// The proleptic Gregorian calendar date and time of day of an instant, in UTC.
struct CivilUtc {
  std::int64_t year = 1970;
  int month = 1;      ///< 1..12
  int day = 1;        ///< 1..31
  int hour = 0;       ///< 0..23
  int minute = 0;     ///< 0..59
  double second = 0;  ///< [0, 60): leap seconds do not appear (POSIX time)
};
CivilUtc ToCivilUtc(const UtcTime& t);

/// Parses "YYYY-MM-DDThh:mm[:ss[.fff...]](Z|±hh[:mm]|±hhmm)". A text without a zone, or with an
/// invalid date or time field, throws InputError naming the text. A leap second (ss = 60) is
/// accepted and mapped onto the first instant of the next second, as POSIX time does.
UtcTime ParseIso8601(std::string_view text);

}  // namespace skydome
