#pragma once
// Axis-aligned image boxes (px) and their IoU: the 2D half of data association (SPEC 2.2).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "activemap/slam/frames/detection.hpp"

namespace activemap::slam::objects {

struct ImageBox {
  double x1 = 0, y1 = 0;  // left, top, px
  double x2 = 0, y2 = 0;  // right, bottom, px

  static ImageBox from_detection(const Detection& d) { return {d.x1, d.y1, d.x2, d.y2}; }
  bool valid() const {
    return std::isfinite(x1) && std::isfinite(y1) && std::isfinite(x2) && std::isfinite(y2) &&
           x2 >= x1 && y2 >= y1;
  }
  double width() const { return x2 - x1; }
  double height() const { return y2 - y1; }
  double area() const { return valid() ? width() * height() : 0.0; }
  Eigen::Vector2d centre() const { return {0.5 * (x1 + x2), 0.5 * (y1 + y2)}; }
  ImageBox grown(double px) const { return {x1 - px, y1 - px, x2 + px, y2 + px}; }
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= x1 && p.x() <= x2 && p.y() >= y1 && p.y() <= y2;
  }
};

// Intersection over union in [0, 1]; 0 for invalid or empty boxes.
inline double box_iou(const ImageBox& a, const ImageBox& b) {
  if (!a.valid() || !b.valid()) return 0.0;
  const double w = std::min(a.x2, b.x2) - std::max(a.x1, b.x1);
  const double h = std::min(a.y2, b.y2) - std::max(a.y1, b.y1);
  if (w <= 0.0 || h <= 0.0) return 0.0;
  const double inter = w * h;
  const double uni = a.area() + b.area() - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

}  // namespace activemap::slam::objects
