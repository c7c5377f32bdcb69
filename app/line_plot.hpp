#pragma once
// A line plot drawn with OpenCV (the style of the repo's other plots): one polyline per
// series, each labelled at its last point and in a legend; used for the object history
// (3D IoU against the keyframes that observed each object) of explore and bench.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace activemap::app {

struct PlotSeries {
  std::string label;
  std::vector<std::pair<double, double>> points;  // (x, y), drawn in this order
};

// y runs over [0, y_max]; x over [0, the largest x] (at least 1).
void write_line_plot_png(const std::filesystem::path& file, const std::vector<PlotSeries>& series,
                         const std::string& x_label, const std::string& y_label, const std::string& title,
                         double y_max = 1.0);

}  // namespace activemap::app
