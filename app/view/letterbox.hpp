#pragma once
// The camera image in a window of any size: scaled by one factor to fit, centred, with
// black bars left and right or above and below (a letterbox). Pixel centres: image pixel
// (u, v) and window pixel (x, y) are at their integer coordinates; a pixel covers +-0.5.
#include <Eigen/Core>
#include <optional>

namespace activemap::app::view {

struct Letterbox {
  int x = 0, y = 0;  // window pixel of the image's top-left corner (window rows down)
  int width = 0, height = 0;  // the image's size in the window, px
  double scale = 1.0;         // window px per image px
};

// image and window sizes > 0; the image keeps its aspect ratio (the rounding of its
// window size aside).
Letterbox fit_letterbox(int image_width, int image_height, int window_width, int window_height);

// Image pixel of a window pixel; nullopt in the bars (outside the image).
std::optional<Eigen::Vector2d> window_to_image(const Letterbox& box, int image_width, int image_height,
                                               const Eigen::Vector2d& window_px);
// Window pixel of an image pixel.
Eigen::Vector2d image_to_window(const Letterbox& box, int image_width, int image_height,
                                const Eigen::Vector2d& image_px);

}  // namespace activemap::app::view
