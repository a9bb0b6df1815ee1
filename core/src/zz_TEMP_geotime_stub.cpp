// TEMPORARY: stands in for branch geotime until it is on main. Delete before the last commit.
#include <cstdio>
#include <ctime>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/core/geodesy.hpp"
#include "skydome/core/time.hpp"

namespace skydome {

UtcTime ParseIso8601(std::string_view text) {
  std::string s(text);
  int Y, M, D, h, m;
  double sec;
  char zone[8] = {0};
  if (std::sscanf(s.c_str(), "%d-%d-%dT%d:%d:%lf%7s", &Y, &M, &D, &h, &m, &sec, zone) != 7 ||
      std::string(zone) != "Z") {
    throw InputError("time \"" + s + "\": no time zone or malformed (stub)");
  }
  std::tm tm{};
  tm.tm_year = Y - 1900; tm.tm_mon = M - 1; tm.tm_mday = D; tm.tm_hour = h; tm.tm_min = m;
  UtcTime t;
  t.unix_seconds = timegm(&tm) + static_cast<long>(sec);
  t.fraction_s = sec - static_cast<long>(sec);
  return t;
}

std::string UtcTime::ToIso8601() const {
  std::time_t s = unix_seconds;
  std::tm tm{};
  gmtime_r(&s, &tm);
  char b[64];
  std::snprintf(b, sizeof b, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1,
                tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, int(fraction_s * 1000));
  return b;
}

Crs Crs::Parse(const std::string& text) {
  Crs c;
  if (text == "enu") c.kind = Kind::kEnu;
  else if (text == "ecef") c.kind = Kind::kEcef;
  else if (text == "wgs84") c.kind = Kind::kWgs84;
  else if (text == "lambert93") c.kind = Kind::kLambert93;
  else if (text.rfind("utm:", 0) == 0) { c.kind = Kind::kUtm; c.utm_zone = std::stoi(text.substr(4)); }
  else throw InputError("unknown crs \"" + text + "\" (stub)");
  return c;
}

std::string Crs::ToString() const {
  switch (kind) {
    case Kind::kEnu: return "enu";
    case Kind::kEcef: return "ecef";
    case Kind::kWgs84: return "wgs84";
    case Kind::kUtm: return "utm:" + std::to_string(utm_zone) + (utm_north ? "N" : "S");
    case Kind::kLambert93: return "lambert93";
  }
  return "?";
}

}  // namespace skydome
