#pragma once
// Draws the HUD boxes (hud_layout.hpp) into the window's frame: each box's background
// darkened to 35 %, its text in the bitmap font, a dot at a label's anchor.
#include <opencv2/core.hpp>
#include <vector>

#include "hud_layout.hpp"

namespace activemap::app::view {

void draw_hud(cv::Mat& window_bgr, const std::vector<HudBox>& boxes);

}  // namespace activemap::app::view
