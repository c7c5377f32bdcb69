#include "activemap/hw/sim/frame_writer.hpp"

#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "activemap/hw/replay/detection_file.hpp"
#include "activemap/hw/sim/ground_truth.hpp"
#include "activemap/slam/io/atomic_file.hpp"

namespace activemap::hw::sim {

cv::Mat depth_to_tum16(const cv::Mat& depth) {
  cv::Mat out(depth.size(), CV_16UC1);
  for (int v = 0; v < depth.rows; ++v) {
    const float* d = depth.ptr<float>(v);
    uint16_t* o = out.ptr<uint16_t>(v);
    for (int u = 0; u < depth.cols; ++u) {
      const double q = std::round(static_cast<double>(d[u]) * kTumDepthFactor);
      o[u] = (std::isfinite(q) && q > 0.0 && q <= 65535.0) ? static_cast<uint16_t>(q) : 0;
    }
  }
  return out;
}

namespace {
void write_png(const std::filesystem::path& path, const cv::Mat& img) {
  std::vector<uint8_t> buf;
  if (!cv::imencode(".png", img, buf)) throw std::runtime_error("cannot encode " + path.string());
  slam::io::write_file_atomic(path, buf);
}
}  // namespace

void write_sim_frame(const std::filesystem::path& dir, const Scene& scene, const SimFrame& f) {
  std::filesystem::create_directories(dir);
  write_png(dir / "rgb.png", f.bgr);
  write_png(dir / "depth.png", depth_to_tum16(f.depth));
  write_png(dir / "ids.png", f.ids);
  slam::io::write_file_atomic(dir / "detections.txt", replay::format_detections(f.detections));
  slam::io::write_file_atomic(dir / "gt.json", ground_truth_json(scene, f));
}

}  // namespace activemap::hw::sim
