#include "hud_draw.hpp"

#include "bitmap_font.hpp"

namespace activemap::app::view {

void draw_hud(cv::Mat& bgr, const std::vector<HudBox>& boxes) {
  const cv::Rect screen(0, 0, bgr.cols, bgr.rows);
  for (const HudBox& b : boxes) {
    const cv::Rect r = b.rect & screen;
    if (r.area() > 0) {
      cv::Mat roi = bgr(r);
      roi.convertTo(roi, -1, 0.35);
    }
    for (const HudText& t : b.texts) draw_text(bgr, t.at.x, t.at.y, t.text, t.colour);
    if (b.anchor) {
      const cv::Rect dot = cv::Rect(b.anchor->x - 2, b.anchor->y - 2, 5, 5) & screen;
      if (dot.area() > 0) bgr(dot).setTo(cv::Scalar(120, 255, 255));
    }
  }
}

}  // namespace activemap::app::view
