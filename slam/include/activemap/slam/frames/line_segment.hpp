#pragma once
// A 2D line segment detected in an image (LSD / FastLineDetector), pixels.
#include <Eigen/Core>
#include <cmath>

namespace activemap::slam {

struct LineSegment2 {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  // endpoints, px
  Eigen::Vector2d b = Eigen::Vector2d::Zero();

  double length() const { return (b - a).norm(); }
  // Direction angle in [0, pi): a segment has no orientation sign.
  double angle() const {
    double t = std::atan2(b.y() - a.y(), b.x() - a.x());
    if (t < 0) t += M_PI;
    if (t >= M_PI) t -= M_PI;
    return t;
  }
};

}  // namespace activemap::slam
