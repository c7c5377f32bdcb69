#include "letterbox.hpp"

#include <algorithm>
#include <cmath>

namespace activemap::app::view {

Letterbox fit_letterbox(int iw, int ih, int ww, int wh) {
  Letterbox b;
  if (iw <= 0 || ih <= 0 || ww <= 0 || wh <= 0) return b;
  b.scale = std::min(static_cast<double>(ww) / iw, static_cast<double>(wh) / ih);
  b.width = std::clamp(static_cast<int>(std::lround(iw * b.scale)), 1, ww);
  b.height = std::clamp(static_cast<int>(std::lround(ih * b.scale)), 1, wh);
  b.x = (ww - b.width) / 2;
  b.y = (wh - b.height) / 2;
  return b;
}

std::optional<Eigen::Vector2d> window_to_image(const Letterbox& b, int iw, int ih, const Eigen::Vector2d& w) {
  if (b.width <= 0 || b.height <= 0) return std::nullopt;
  // Edges: window x in [b.x - 0.5, b.x + width - 0.5) holds the image's [-0.5, iw - 0.5).
  const double u = (w.x() - b.x + 0.5) * iw / b.width - 0.5;
  const double v = (w.y() - b.y + 0.5) * ih / b.height - 0.5;
  if (u < -0.5 || v < -0.5 || u >= iw - 0.5 || v >= ih - 0.5) return std::nullopt;
  return Eigen::Vector2d(u, v);
}

Eigen::Vector2d image_to_window(const Letterbox& b, int iw, int ih, const Eigen::Vector2d& p) {
  return {(p.x() + 0.5) * b.width / iw - 0.5 + b.x, (p.y() + 0.5) * b.height / ih - 0.5 + b.y};
}

}  // namespace activemap::app::view
