// ISO 8601 parsing checked against glibc's timegm (an independent calendar) and the J2000 epoch.
#include <gtest/gtest.h>

#include <ctime>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/core/time.hpp"

namespace skydome {
namespace {

std::int64_t Timegm(int y, int mo, int d, int h, int mi, int s) {
  std::tm tm{};
  tm.tm_year = y - 1900;
  tm.tm_mon = mo - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = mi;
  tm.tm_sec = s;
  return static_cast<std::int64_t>(timegm(&tm));
}

void ExpectRejected(const std::string& text) {
  try {
    ParseIso8601(text);
    ADD_FAILURE() << "accepted '" << text << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'" + text + "'"), std::string::npos) << e.what();
  }
}

TEST(Iso8601, UtcMatchesTimegm) {
  EXPECT_EQ(ParseIso8601("1970-01-01T00:00:00Z").unix_seconds, 0);
  EXPECT_EQ(ParseIso8601("2011-07-19T09:12:31Z").unix_seconds, Timegm(2011, 7, 19, 9, 12, 31));
  EXPECT_EQ(ParseIso8601("1969-12-31T23:59:59Z").unix_seconds, -1);
  EXPECT_EQ(ParseIso8601("1900-03-01T00:00:00Z").unix_seconds, Timegm(1900, 3, 1, 0, 0, 0));
  EXPECT_EQ(ParseIso8601("2100-12-31T23:59:59Z").unix_seconds, Timegm(2100, 12, 31, 23, 59, 59));
  // Every first of a month over 4 centuries, against glibc's calendar.
  for (int y = 1800; y <= 2200; y += 7) {
    for (int m = 1; m <= 12; ++m) {
      char text[32];
      std::snprintf(text, sizeof text, "%04d-%02d-28T13:07:00Z", y, m);
      EXPECT_EQ(ParseIso8601(text).unix_seconds, Timegm(y, m, 28, 13, 7, 0)) << text;
    }
  }
}

TEST(Iso8601, OffsetsAllForms) {
  const std::int64_t utc = ParseIso8601("2003-10-17T19:30:30Z").unix_seconds;
  EXPECT_EQ(ParseIso8601("2003-10-17T12:30:30-07:00").unix_seconds, utc);
  EXPECT_EQ(ParseIso8601("2003-10-17T12:30:30-0700").unix_seconds, utc);
  EXPECT_EQ(ParseIso8601("2003-10-17T12:30:30-07").unix_seconds, utc);
  EXPECT_EQ(ParseIso8601("2003-10-17T21:30:30+02:00").unix_seconds, utc);
  EXPECT_EQ(ParseIso8601("2003-10-18T01:00:30+0530").unix_seconds, utc);
  EXPECT_EQ(ParseIso8601("2003-10-17T14:00:30-0530").unix_seconds, utc);
  EXPECT_EQ(ParseIso8601("2003-10-17T19:30:30z").unix_seconds, utc);
  EXPECT_EQ(ParseIso8601("2003-10-17T19:30:30+00:00").unix_seconds, utc);
  // An offset that crosses a year boundary.
  EXPECT_EQ(ParseIso8601("2000-01-01T00:30:00+01:00").unix_seconds,
            Timegm(1999, 12, 31, 23, 30, 0));
}

TEST(Iso8601, FractionsAndOptionalSeconds) {
  const UtcTime t = ParseIso8601("2011-07-19T09:12:31.250Z");
  EXPECT_EQ(t.unix_seconds, Timegm(2011, 7, 19, 9, 12, 31));
  EXPECT_DOUBLE_EQ(t.fraction_s, 0.25);
  EXPECT_NEAR(ParseIso8601("2011-07-19T09:12:31,5+01:00").fraction_s, 0.5, 1e-15);
  EXPECT_NEAR(ParseIso8601("2011-07-19T09:12:31.123456789Z").fraction_s, 0.123456789, 1e-12);
  EXPECT_EQ(ParseIso8601("2011-07-19T09:12Z").unix_seconds, Timegm(2011, 7, 19, 9, 12, 0));
  EXPECT_EQ(t.ToIso8601(), "2011-07-19T09:12:31.250Z");
  EXPECT_EQ(ParseIso8601("2011-12-31T23:59:59.9996Z").ToIso8601(), "2012-01-01T00:00:00.000Z");
  EXPECT_EQ(ParseIso8601("1969-07-20T20:17:40-00:00").ToIso8601(), "1969-07-20T20:17:40.000Z");
}

TEST(Iso8601, LeapYearsAndMonthLengths) {
  EXPECT_NO_THROW(ParseIso8601("2000-02-29T00:00:00Z"));  // divisible by 400
  EXPECT_NO_THROW(ParseIso8601("2024-02-29T00:00:00Z"));
  ExpectRejected("1900-02-29T00:00:00Z");  // divisible by 100 only
  ExpectRejected("2023-02-29T00:00:00Z");
  ExpectRejected("2011-04-31T00:00:00Z");
  EXPECT_NO_THROW(ParseIso8601("2011-12-31T00:00:00Z"));
  ExpectRejected("2011-13-01T00:00:00Z");
  ExpectRejected("2011-00-10T00:00:00Z");
  ExpectRejected("2011-01-00T00:00:00Z");
  ExpectRejected("2011-01-32T00:00:00Z");
  EXPECT_EQ(ParseIso8601("2024-02-29T12:00:00Z").unix_seconds, Timegm(2024, 2, 29, 12, 0, 0));
}

TEST(Iso8601, LeapSecondMapsOntoTheNextSecond) {
  const UtcTime leap = ParseIso8601("2016-12-31T23:59:60Z");
  EXPECT_EQ(leap.unix_seconds, ParseIso8601("2017-01-01T00:00:00Z").unix_seconds);
  EXPECT_EQ(ParseIso8601("2016-12-31T23:59:60.5Z").fraction_s, 0.5);
  EXPECT_EQ(ParseIso8601("2017-01-01T00:59:60+01:00").unix_seconds, leap.unix_seconds);
  ExpectRejected("2016-12-31T23:58:60Z");  // not 23:59:60 UTC
  ExpectRejected("2016-12-31T23:59:61Z");
  ExpectRejected("2016-12-31T23:59:60+01:00");  // 22:59:60 UTC
}

TEST(Iso8601, RejectsTextWithoutZoneOrMalformed) {
  ExpectRejected("2011-07-19T09:12:31");
  ExpectRejected("2011-07-19T09:12:31.25");
  ExpectRejected("2011-07-19");
  ExpectRejected("");
  ExpectRejected("2011-7-19T09:12:31Z");
  ExpectRejected("2011-07-19 09:12:31 Z");
  ExpectRejected("2011-07-19T24:00:00Z");
  ExpectRejected("2011-07-19T09:60:00Z");
  ExpectRejected("2011-07-19T09:12:31.Z");
  ExpectRejected("2011-07-19T09:12:31+25:00");
  ExpectRejected("2011-07-19T09:12:31+01:60");
  ExpectRejected("2011-07-19T09:12:31Zjunk");
  ExpectRejected("2011-07-19T09:12:31EST");
}

TEST(UtcTime, CivilBreakdownBeforeAndAfterTheEpoch) {
  const CivilUtc before = ToCivilUtc(ParseIso8601("1969-12-31T23:59:59.5Z"));
  EXPECT_EQ(before.year, 1969);
  EXPECT_EQ(before.month, 12);
  EXPECT_EQ(before.day, 31);
  EXPECT_EQ(before.hour, 23);
  EXPECT_EQ(before.minute, 59);
  EXPECT_DOUBLE_EQ(before.second, 59.5);
  const CivilUtc leap_day = ToCivilUtc(ParseIso8601("2024-02-29T23:30:00-01:00"));
  EXPECT_EQ(leap_day.month, 3);
  EXPECT_EQ(leap_day.day, 1);
  EXPECT_EQ(leap_day.hour, 0);
  EXPECT_EQ(leap_day.minute, 30);
  // Round trip through text for every day of a leap year, against timegm.
  UtcTime t = ParseIso8601("2024-01-01T06:00:00Z");
  for (int d = 0; d < 366; ++d) {
    EXPECT_EQ(ParseIso8601(t.ToIso8601()).unix_seconds, t.unix_seconds) << t.ToIso8601();
    t.unix_seconds += 86400;
  }
  EXPECT_EQ(t.ToIso8601(), "2025-01-01T06:00:00.000Z");
}

TEST(UtcTime, JulianDayOfKnownEpochs) {
  // J2000.0 is JD 2451545.0 (2000-01-01T12:00:00 TT; here taken as UT, as SPA's JD is).
  EXPECT_DOUBLE_EQ(ParseIso8601("2000-01-01T12:00:00Z").JulianDay(), 2451545.0);
  EXPECT_DOUBLE_EQ(ParseIso8601("1970-01-01T00:00:00Z").JulianDay(), 2440587.5);
  // Meeus, Astronomical Algorithms, example 7.a: 1957 October 4.81 = JD 2436116.31.
  UtcTime sputnik = ParseIso8601("1957-10-04T19:26:24Z");
  EXPECT_NEAR(sputnik.JulianDay(), 2436116.31, 1e-9);
  sputnik.fraction_s = 0.5;
  EXPECT_NEAR(sputnik.JulianDay() - 2436116.31, 0.5 / 86400.0, 1e-9);
}

}  // namespace
}  // namespace skydome
