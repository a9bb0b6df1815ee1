#include "skydome/core/time.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

constexpr std::int64_t kSecondsPerDay = 86400;
constexpr double kJulianDayOfUnixEpoch = 2440587.5;
constexpr const char* kExpectedForm =
    "expected YYYY-MM-DDThh:mm[:ss[.fff]] followed by Z, +hh:mm, -hh:mm, +hhmm or +hh";

[[noreturn]] void Reject(std::string_view text, const std::string& why) {
  throw InputError("time '" + std::string(text) + "': " + why + "; " + kExpectedForm);
}

bool IsLeapYear(std::int64_t y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int DaysInMonth(std::int64_t year, int month) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && IsLeapYear(year) ? 29 : kDays[month - 1];
}

// Days since 1970-01-01 of a proleptic Gregorian date, counted in 400-year eras of 146097 days
// with the year starting on 1 March so that the leap day is the era's last day.
std::int64_t DaysFromCivil(std::int64_t y, int m, int d) {
  y -= m <= 2 ? 1 : 0;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t year_of_era = y - era * 400;
  const std::int64_t month_from_march = (m + 9) % 12;
  const std::int64_t day_of_year = (153 * month_from_march + 2) / 5 + d - 1;
  const std::int64_t day_of_era =
      year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + day_of_era - 719468;
}

struct CivilDate {
  std::int64_t year;
  int month;
  int day;
};

// Inverse of DaysFromCivil.
CivilDate CivilFromDays(std::int64_t z) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t day_of_era = z - era * 146097;
  const std::int64_t year_of_era =
      (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
  const std::int64_t day_of_year =
      day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
  const std::int64_t mp = (5 * day_of_year + 2) / 153;
  const int day = static_cast<int>(day_of_year - (153 * mp + 2) / 5 + 1);
  const int month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  return {year_of_era + era * 400 + (month <= 2 ? 1 : 0), month, day};
}

// A small cursor over the text; every field has a fixed number of digits.
class Cursor {
 public:
  explicit Cursor(std::string_view text) : text_(text) {}

  bool AtEnd() const { return pos_ >= text_.size(); }
  char Peek() const { return AtEnd() ? '\0' : text_[pos_]; }
  bool Accept(char c) {
    if (Peek() != c) return false;
    ++pos_;
    return true;
  }
  void Expect(char c, const char* what) {
    if (!Accept(c)) Reject(text_, std::string("missing '") + c + "' " + what);
  }
  int Digits(int count, const char* field) {
    int value = 0;
    for (int i = 0; i < count; ++i) {
      const char c = Peek();
      if (c < '0' || c > '9') {
        Reject(text_,
               std::string("field ") + field + " needs " + std::to_string(count) + " digits");
      }
      value = value * 10 + (c - '0');
      ++pos_;
    }
    return value;
  }
  bool NextIsDigit() const { return Peek() >= '0' && Peek() <= '9'; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

void CheckRange(std::string_view text, int value, int lo, int hi, const char* field) {
  if (value < lo || value > hi) {
    Reject(text, std::string(field) + " " + std::to_string(value) + " is outside " +
                     std::to_string(lo) + ".." + std::to_string(hi));
  }
}

// Parses the zone designator and returns its offset east of UTC, in seconds.
int ParseZoneOffsetSeconds(std::string_view text, Cursor& cur) {
  if (cur.AtEnd()) Reject(text, "no time zone (a time without Z or an offset is ambiguous)");
  if (cur.Accept('Z') || cur.Accept('z')) return 0;
  int sign = 0;
  if (cur.Accept('+')) {
    sign = 1;
  } else if (cur.Accept('-')) {
    sign = -1;
  } else {
    Reject(text, std::string("unexpected '") + cur.Peek() + "' where the time zone belongs");
  }
  const int hours = cur.Digits(2, "offset hours");
  int minutes = 0;
  if (cur.Accept(':')) {
    minutes = cur.Digits(2, "offset minutes");
  } else if (cur.NextIsDigit()) {
    minutes = cur.Digits(2, "offset minutes");
  }
  CheckRange(text, hours, 0, 23, "offset hours");
  CheckRange(text, minutes, 0, 59, "offset minutes");
  return sign * (hours * 3600 + minutes * 60);
}

// Whole days since the epoch, rounded towards minus infinity (instants before 1970 too).
std::int64_t FloorDays(std::int64_t seconds) {
  return seconds >= 0 ? seconds / kSecondsPerDay
                      : -((-seconds + kSecondsPerDay - 1) / kSecondsPerDay);
}

}  // namespace

double UtcTime::JulianDay() const {
  // Whole days and the second of the day kept apart: the day's fraction is exact before adding.
  const std::int64_t days = FloorDays(unix_seconds);
  const double seconds_of_day =
      static_cast<double>(unix_seconds - days * kSecondsPerDay) + fraction_s;
  return kJulianDayOfUnixEpoch + static_cast<double>(days) + seconds_of_day / kSecondsPerDay;
}

CivilUtc ToCivilUtc(const UtcTime& t) {
  const std::int64_t days = FloorDays(t.unix_seconds);
  const std::int64_t second_of_day = t.unix_seconds - days * kSecondsPerDay;
  const CivilDate date = CivilFromDays(days);
  CivilUtc c;
  c.year = date.year;
  c.month = date.month;
  c.day = date.day;
  c.hour = static_cast<int>(second_of_day / 3600);
  c.minute = static_cast<int>(second_of_day / 60 % 60);
  c.second = static_cast<double>(second_of_day % 60) + t.fraction_s;
  return c;
}

std::string UtcTime::ToIso8601() const {
  // Rounded to the millisecond first, so 59.9996 s prints as the next second.
  UtcTime rounded{unix_seconds, 0.0};
  long long millis = std::llround(fraction_s * 1000.0);
  rounded.unix_seconds += millis / 1000;
  millis %= 1000;
  const CivilUtc c = ToCivilUtc(rounded);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%04lld-%02d-%02dT%02d:%02d:%02d.%03lldZ",
                static_cast<long long>(c.year), c.month, c.day, c.hour, c.minute,
                static_cast<int>(c.second), millis);
  return buffer;
}

UtcTime ParseIso8601(std::string_view text) {
  Cursor cur(text);
  const int year = cur.Digits(4, "year");
  cur.Expect('-', "after the year");
  const int month = cur.Digits(2, "month");
  cur.Expect('-', "after the month");
  const int day = cur.Digits(2, "day");
  if (!(cur.Accept('T') || cur.Accept('t') || cur.Accept(' '))) {
    Reject(text, "missing 'T' between date and time");
  }
  const int hour = cur.Digits(2, "hour");
  cur.Expect(':', "after the hour");
  const int minute = cur.Digits(2, "minute");
  int second = 0;
  double fraction = 0;
  if (cur.Accept(':')) {
    second = cur.Digits(2, "second");
    if (cur.Accept('.') || cur.Accept(',')) {
      if (!cur.NextIsDigit()) Reject(text, "a decimal point needs digits after it");
      std::string digits = "0.";
      while (cur.NextIsDigit()) {
        digits += cur.Peek();
        cur.Accept(cur.Peek());
      }
      fraction = std::stod(digits);  // correctly rounded, unlike summing digit * 10^-k
    }
  }
  const int offset_s = ParseZoneOffsetSeconds(text, cur);
  if (!cur.AtEnd()) Reject(text, "trailing characters after the time zone");

  CheckRange(text, month, 1, 12, "month");
  CheckRange(text, day, 1, DaysInMonth(year, month), "day");
  CheckRange(text, hour, 0, 23, "hour");
  CheckRange(text, minute, 0, 59, "minute");
  CheckRange(text, second, 0, 60, "second");

  const std::int64_t local_seconds =
      DaysFromCivil(year, month, day) * kSecondsPerDay + hour * 3600 + minute * 60 + second;
  UtcTime t;
  t.unix_seconds = local_seconds - offset_s;
  t.fraction_s = fraction >= 1.0 ? std::nextafter(1.0, 0.0) : fraction;
  // Leap seconds are inserted only as 23:59:60 UTC, the last second of a UTC day; POSIX time
  // does not count them, so ss = 60 lands on the first instant of the next day.
  if (second == 60 && (t.unix_seconds % kSecondsPerDay + kSecondsPerDay) % kSecondsPerDay != 0) {
    Reject(text, "second 60 (a leap second) is only valid at 23:59:60 UTC");
  }
  return t;
}

}  // namespace skydome
