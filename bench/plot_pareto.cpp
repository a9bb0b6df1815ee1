// Error against time from a CSV of whole runs (scripts/measure-presets), with the Pareto front
// (no other point is both faster and more accurate) drawn as a staircase and its points ringed.
//   build/bin/bench_plot_pareto RUNS.csv OUT.png [--x COLUMN] [--y COLUMN] [--label COLUMN]
//                               [--group COLUMN] [--title TEXT] [--log-x]
// Defaults: x cpu_s, y dome_rmse_observed, label variant, group segment (one front and one
// colour per group, drawn in the order the groups first appear, so later ones lie on top).
// Rows whose x or y is empty or not a number are left out (and counted); with --log-x (x on
// decades) so are rows with x <= 0. Empty labels are not drawn.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Point {
  double x = 0, y = 0;
  std::string label, group;
};

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

bool ParseNumber(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && std::isfinite(v);
}

// The points no other point of the same group beats on both axes, by increasing x.
std::vector<Point> Front(std::vector<Point> pts) {
  std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Point> front;
  double best = INFINITY;
  for (const Point& p : pts) {
    if (p.y < best) {
      front.push_back(p);
      best = p.y;
    }
  }
  return front;
}

double NiceStep(double range, int ticks) {
  const double raw = range / ticks, mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * mag >= raw) return m * mag;
  }
  return 10 * mag;
}

std::string Format(double v, double step) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step))));
  s << v;
  return s.str();
}

int Usage() {
  std::cerr << "usage: bench_plot_pareto RUNS.csv OUT.png [--x COL] [--y COL] [--label COL] [--group COL] "
               "[--title TEXT] [--log-x]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return Usage();
  const std::string csv = argv[1], png = argv[2];
  std::string xcol = "cpu_s", ycol = "dome_rmse_observed", lcol = "variant", gcol = "segment", title;
  bool log_x = false;
  for (int i = 3; i < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--log-x") {
      log_x = true;
      --i;
      continue;
    }
    if (i + 1 >= argc) return Usage();
    const std::string v = argv[i + 1];
    if (k == "--x") xcol = v;
    else if (k == "--y") ycol = v;
    else if (k == "--label") lcol = v;
    else if (k == "--group") gcol = v;
    else if (k == "--title") title = v;
    else return Usage();
  }
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) {
    std::cerr << csv << ": cannot read a header line\n";
    return 2;
  }
  const std::vector<std::string> head = SplitCsv(line);
  auto column = [&](const std::string& name) -> int {
    const auto it = std::find(head.begin(), head.end(), name);
    return it == head.end() ? -1 : static_cast<int>(it - head.begin());
  };
  const int xi = column(xcol), yi = column(ycol), li = column(lcol), gi = column(gcol);
  if (xi < 0 || yi < 0) {
    std::cerr << csv << ": no column '" << (xi < 0 ? xcol : ycol) << "'\n";
    return 2;
  }
  std::map<std::string, std::vector<Point>> groups;
  std::vector<std::string> group_order;  // first appearance
  int skipped = 0, not_positive = 0;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = SplitCsv(line);
    Point p;
    if (static_cast<int>(cells.size()) <= std::max(xi, yi) || !ParseNumber(cells[xi], p.x) ||
        !ParseNumber(cells[yi], p.y)) {
      ++skipped;
      continue;
    }
    if (log_x && p.x <= 0) {
      ++not_positive;
      continue;
    }
    if (log_x) p.x = std::log10(p.x);  // the axis is drawn in decades; the front is the same
    p.label = li >= 0 && li < static_cast<int>(cells.size()) ? cells[li] : "";
    p.group = gi >= 0 && gi < static_cast<int>(cells.size()) ? cells[gi] : "";
    if (!groups.count(p.group)) group_order.push_back(p.group);
    groups[p.group].push_back(p);
  }
  if (groups.empty()) {
    std::cerr << csv << ": no row with numbers in '" << xcol << "' and '" << ycol << "'\n";
    return 1;
  }
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& [g, pts] : groups) {
    for (const Point& p : pts) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  }
  const double log_x0 = std::floor(x0), log_x1 = std::max(std::ceil(x1), std::floor(x0) + 1);
  const double xpad = 0.06 * std::max(x1 - x0, 1e-9), ypad = 0.06 * std::max(y1 - y0, 1e-9);
  x0 = std::max(0.0, x0 - xpad), x1 += 2 * xpad, y0 = std::max(0.0, y0 - ypad), y1 += ypad;
  double xs = NiceStep(std::max(x1 - x0, 1e-9) * 1.1, 8), ys = NiceStep(std::max(y1 - y0, 1e-9) * 1.1, 8);
  x0 = std::floor(x0 / xs) * xs, x1 = std::ceil(x1 / xs) * xs;
  if (log_x) xs = 1.0, x0 = log_x0, x1 = log_x1;  // whole decades
  y0 = std::floor(y0 / ys) * ys, y1 = std::ceil(y1 / ys) * ys;
  if (y1 <= y0) y1 = y0 + ys;
  if (x1 <= x0) x1 = x0 + xs;

  const int W = 1400, H = 900, L = 110, R = 40, T = 60, B = 90;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](double x) { return static_cast<int>(std::lround(L + (x - x0) / (x1 - x0) * (W - L - R))); };
  auto py = [&](double y) { return static_cast<int>(std::lround(H - B - (y - y0) / (y1 - y0) * (H - T - B))); };
  const cv::Scalar grey(210, 210, 210), black(0, 0, 0);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  for (double x = x0; x <= x1 + 1e-9 * xs; x += xs) {
    cv::line(img, {px(x), T}, {px(x), H - B}, grey, 1);
    std::ostringstream tick;
    tick << std::pow(10.0, x);
    cv::putText(img, log_x ? tick.str() : Format(x, xs), {px(x) - 15, H - B + 25}, font, 0.55, black, 1,
                cv::LINE_AA);
    for (int m = 2; log_x && m <= 9 && x + 1 <= x1 + 1e-9; ++m) {  // the decade's minor lines
      const int at = px(x + std::log10(double(m)));
      cv::line(img, {at, H - B}, {at, H - B - 8}, black, 1);
    }
  }
  for (double y = y0; y <= y1 + 1e-9 * ys; y += ys) {
    cv::line(img, {L, py(y)}, {W - R, py(y)}, grey, 1);
    cv::putText(img, Format(y, ys), {10, py(y) + 5}, font, 0.55, black, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {L, T}, {W - R, H - B}, black, 1);
  cv::putText(img, xcol + (log_x ? " (log axis)" : ""), {W / 2 - 60, H - 30}, font, 0.7, black, 1, cv::LINE_AA);
  cv::putText(img, ycol, {10, T - 30}, font, 0.6, black, 1, cv::LINE_AA);
  if (!title.empty()) cv::putText(img, title, {L + 250, T - 30}, font, 0.6, black, 1, cv::LINE_AA);

  static const cv::Scalar colours[] = {{200, 90, 20}, {30, 120, 230}, {40, 160, 40}, {150, 40, 160}, {20, 20, 200},
                                       {60, 60, 60}};
  const int colour_count = static_cast<int>(std::size(colours));
  // Labels are placed where they overlap no label placed before (first free of a few spots).
  std::vector<cv::Rect> placed;
  auto place_label = [&](const std::string& text, cv::Point at, const cv::Scalar& c) {
    int base = 0;
    const cv::Size size = cv::getTextSize(text, font, 0.42, 1, &base);
    const cv::Point offsets[] = {{8, -8}, {8, 16}, {-size.width - 8, -8}, {-size.width - 8, 16},
                                 {8, -24}, {8, 32}, {-size.width - 8, -24}, {-size.width - 8, 32}};
    cv::Point chosen = at + offsets[0];
    for (const cv::Point& o : offsets) {
      const cv::Rect r(at.x + o.x, at.y + o.y - size.height, size.width, size.height + base);
      if (std::none_of(placed.begin(), placed.end(), [&](const cv::Rect& q) { return (q & r).area() > 0; })) {
        chosen = at + o;
        break;
      }
    }
    if (text.empty()) return;
    placed.emplace_back(chosen.x, chosen.y - size.height, size.width, size.height + base);
    cv::putText(img, text, chosen, font, 0.42, c, 1, cv::LINE_AA);
  };
  int gi_colour = 0, legend_y = T + 25;
  // Legend lines right-aligned in the top right corner.
  auto legend = [&](const std::string& text, const cv::Scalar& c) {
    int base = 0;
    const cv::Size size = cv::getTextSize(text, font, 0.6, 2, &base);
    cv::putText(img, text, {W - R - 12 - size.width, legend_y}, font, 0.6, c, 2, cv::LINE_AA);
    legend_y += 26;
  };
  for (const std::string& g : group_order) {
    const std::vector<Point>& pts = groups.at(g);
    const cv::Scalar c = colours[gi_colour++ % colour_count];
    const std::vector<Point> front = Front(pts);
    for (std::size_t i = 0; i + 1 < front.size(); ++i) {  // staircase: what the best error is up to a time
      cv::line(img, {px(front[i].x), py(front[i].y)}, {px(front[i + 1].x), py(front[i].y)}, c, 2, cv::LINE_AA);
      cv::line(img, {px(front[i + 1].x), py(front[i].y)}, {px(front[i + 1].x), py(front[i + 1].y)}, c, 2, cv::LINE_AA);
    }
    for (const Point& p : front) cv::circle(img, {px(p.x), py(p.y)}, 10, c, 2, cv::LINE_AA);
    for (const Point& p : pts) {
      cv::circle(img, {px(p.x), py(p.y)}, 5, c, cv::FILLED, cv::LINE_AA);
      place_label(p.label, {px(p.x), py(p.y)}, c);
    }
    legend(g.empty() ? std::string("runs") : g, c);
  }
  legend("(ringed: each group's Pareto front)", black);
  if (!cv::imwrite(png, img)) {
    std::cerr << png << ": cannot write\n";
    return 1;
  }
  std::cout << "wrote " << png << " (" << groups.size() << " groups";
  if (skipped) std::cout << ", " << skipped << " rows without numbers left out";
  if (not_positive) std::cout << ", " << not_positive << " rows with x <= 0 left out of the log axis";
  std::cout << ")\n";
  return 0;
}
