#include "line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "map_outputs.hpp"

namespace activemap::app {

void write_line_plot_png(const std::filesystem::path& file, const std::vector<PlotSeries>& series,
                         const std::string& x_label, const std::string& y_label, const std::string& title,
                         double y_max) {
  const int legend_rows = static_cast<int>((series.size() + 3) / 4);
  const int W = 760, L = 60, R = 110, T = 40 + 16 * legend_rows, B = 50, H = T + 320 + B;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  double x_max = 1.0;
  for (const auto& s : series)
    for (const auto& [x, y] : s.points)
      if (std::isfinite(x)) x_max = std::max(x_max, x);
  if (!(y_max > 0.0)) y_max = 1.0;
  auto px = [&](double x, double y) {
    return cv::Point(L + static_cast<int>(std::lround(x / x_max * (W - L - R))),
                     H - B - static_cast<int>(std::lround(std::clamp(y / y_max, 0.0, 1.0) * (H - T - B))));
  };
  const cv::Scalar black(0, 0, 0), grey(225, 225, 225);
  for (int g = 0; g <= 4; ++g) {
    const double y = y_max * g / 4.0;
    const cv::Point p = px(0, y);
    cv::line(img, {L, p.y}, {W - R, p.y}, grey, 1);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", y);
    cv::putText(img, buf, {12, p.y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.38, black, 1, cv::LINE_AA);
  }
  const int x_ticks = std::min(10, static_cast<int>(std::ceil(x_max)));
  for (int g = 0; g <= x_ticks; ++g) {
    const double x = x_max * g / x_ticks;
    const cv::Point p = px(x, 0);
    cv::line(img, {p.x, H - B}, {p.x, H - B + 4}, black, 1);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", x);
    cv::putText(img, buf, {p.x - 6, H - B + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.38, black, 1, cv::LINE_AA);
  }
  cv::line(img, {L, H - B}, {W - R, H - B}, black, 1);
  cv::line(img, {L, T}, {L, H - B}, black, 1);
  const cv::Scalar colours[] = {{200, 80, 30},  {60, 160, 230}, {60, 170, 60},  {40, 40, 220},  {160, 60, 160},
                                {120, 120, 120}, {0, 140, 140}, {30, 90, 200}, {140, 100, 20}, {90, 40, 120}};
  for (size_t i = 0; i < series.size(); ++i) {
    const cv::Scalar& c = colours[i % 10];
    const auto& pts = series[i].points;
    for (size_t k = 0; k < pts.size(); ++k) {
      const cv::Point p = px(pts[k].first, pts[k].second);
      if (k > 0) cv::line(img, px(pts[k - 1].first, pts[k - 1].second), p, c, 2, cv::LINE_AA);
      cv::circle(img, p, 3, c, cv::FILLED);
    }
    if (!pts.empty()) {
      const cv::Point p = px(pts.back().first, pts.back().second);
      cv::putText(img, series[i].label, p + cv::Point(5, 4 + 10 * static_cast<int>(i % 3) - 10),
                  cv::FONT_HERSHEY_SIMPLEX, 0.35, c, 1, cv::LINE_AA);
    }
    const cv::Point lp(L + static_cast<int>(i % 4) * 160, 36 + 16 * static_cast<int>(i / 4));
    cv::rectangle(img, lp + cv::Point(0, -9), lp + cv::Point(10, 1), c, cv::FILLED);
    cv::putText(img, series[i].label, lp + cv::Point(14, 0), cv::FONT_HERSHEY_SIMPLEX, 0.38, black, 1, cv::LINE_AA);
  }
  cv::putText(img, title, {10, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
  cv::putText(img, x_label, {W / 2 - 120, H - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.42, black, 1, cv::LINE_AA);
  cv::putText(img, y_label, {L + 4, T - 4 + (legend_rows > 0 ? 0 : 0)}, cv::FONT_HERSHEY_SIMPLEX, 0.38, black, 1,
              cv::LINE_AA);
  write_png_atomic(file, img);
}

}  // namespace activemap::app
