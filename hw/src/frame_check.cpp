#include <cmath>
#include <string>

#include "activemap/hw/frame_source.hpp"

namespace activemap::hw {

Status check_frame(const slam::RgbdFrame& f) {
  const std::string where = "frame " + std::to_string(f.index) + ": ";
  if (f.bgr.empty() || f.bgr.type() != CV_8UC3) return Status::bad_input(where + "the colour image is not 8-bit BGR");
  if (f.depth.empty() || f.depth.type() != CV_32F)
    return Status::bad_input(where + "the depth image is not 32-bit float metres (convert 16-bit millimetres first)");
  if (f.depth.size() != f.bgr.size())
    return Status::bad_input(where + "the depth image is " + std::to_string(f.depth.cols) + "x" +
                             std::to_string(f.depth.rows) + ", the colour image " + std::to_string(f.bgr.cols) + "x" +
                             std::to_string(f.bgr.rows) + " (depth must be registered to colour)");
  const auto& K = f.K;
  if (!(K.fx > 0.0) || !(K.fy > 0.0) || !std::isfinite(K.fx) || !std::isfinite(K.fy) || !std::isfinite(K.cx) ||
      !std::isfinite(K.cy))
    return Status::bad_input(where + "the intrinsics are not finite with fx, fy > 0");
  if (!std::isfinite(f.timestamp)) return Status::bad_input(where + "the timestamp is not finite");
  if (f.prior && (!f.prior->T_world_camera.matrix().allFinite() || !f.prior->covariance.allFinite()))
    return Status::bad_input(where + "the pose prior is not finite");
  return {};
}

}  // namespace activemap::hw
