#include "activemap/hw/replay/fastestdet_detector.hpp"

#include <cmath>
#include <fstream>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "activemap/hw/asset_paths.hpp"

namespace activemap::hw::replay {

struct FastestDetDetector::Impl {
  cv::dnn::Net net;
};

FastestDetDetector::FastestDetDetector(FastestDetOptions options)
    : impl_(std::make_unique<Impl>()), options_(std::move(options)) {
  if (options_.model.empty()) options_.model = asset_root() / "detector" / "FastestDet.onnx";
  if (options_.class_names.empty()) options_.class_names = options_.model.parent_path() / "coco.names";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(options_.model, ec))
    throw DetectorError("detector model not found: " + options_.model.string());
  std::ifstream names(options_.class_names);
  if (!names) throw DetectorError("class names not found: " + options_.class_names.string());
  for (std::string line; std::getline(names, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) names_.push_back(line);
  }
  try {
    impl_->net = cv::dnn::readNetFromONNX(options_.model.string());
  } catch (const cv::Exception& e) {
    throw DetectorError("cannot load detector " + options_.model.string() + ": " + e.what());
  }
  if (impl_->net.empty()) throw DetectorError("cannot load detector " + options_.model.string());
  impl_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  impl_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
}

FastestDetDetector::~FastestDetDetector() = default;

std::vector<slam::Detection> FastestDetDetector::detect(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw DetectorError("detector needs a non-empty 8-bit BGR image");
  const cv::Mat blob = cv::dnn::blobFromImage(bgr, 1.0 / 255.0, cv::Size(options_.input_size, options_.input_size),
                                              cv::Scalar(), /*swapRB=*/false, /*crop=*/false);
  impl_->net.setInput(blob);
  const cv::Mat out = impl_->net.forward();  // 1 x 85 x H x W
  if (out.dims != 4 || out.size[1] < 5)
    throw DetectorError("unexpected detector output shape (dims " + std::to_string(out.dims) + ")");
  const int C = out.size[1], H = out.size[2], W = out.size[3];
  const int classes = C - 5;
  const float* data = out.ptr<float>();
  auto at = [&](int c, int y, int x) { return data[(static_cast<size_t>(c) * H + y) * W + x]; };
  const double img_w = bgr.cols, img_h = bgr.rows;

  std::vector<std::vector<cv::Rect2d>> boxes(static_cast<size_t>(classes));
  std::vector<std::vector<float>> scores(static_cast<size_t>(classes));
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      int best = 0;
      float best_p = -1.0f;
      for (int c = 0; c < classes; ++c) {
        const float p = at(5 + c, y, x);
        if (p > best_p) {
          best_p = p;
          best = c;
        }
      }
      const float obj = at(0, y, x);
      if (!(obj > 0.0f) || !(best_p > 0.0f)) continue;
      const double score = std::pow(obj, 0.6) * std::pow(best_p, 0.4);
      if (score < options_.score_threshold) continue;
      const double cx = (x + std::tanh(at(1, y, x))) / W, cy = (y + std::tanh(at(2, y, x))) / H;
      const double bw = 1.0 / (1.0 + std::exp(-at(3, y, x))), bh = 1.0 / (1.0 + std::exp(-at(4, y, x)));
      const double x1 = std::clamp((cx - 0.5 * bw) * img_w, 0.0, img_w - 1);
      const double y1 = std::clamp((cy - 0.5 * bh) * img_h, 0.0, img_h - 1);
      const double x2 = std::clamp((cx + 0.5 * bw) * img_w, 0.0, img_w - 1);
      const double y2 = std::clamp((cy + 0.5 * bh) * img_h, 0.0, img_h - 1);
      if (x2 <= x1 || y2 <= y1) continue;
      boxes[static_cast<size_t>(best)].emplace_back(x1, y1, x2 - x1, y2 - y1);
      scores[static_cast<size_t>(best)].push_back(static_cast<float>(score));
    }
  }
  std::vector<slam::Detection> dets;
  for (int c = 0; c < classes; ++c) {
    const auto& b = boxes[static_cast<size_t>(c)];
    if (b.empty()) continue;
    std::vector<int> keep;
    cv::dnn::NMSBoxes(b, scores[static_cast<size_t>(c)], static_cast<float>(options_.score_threshold),
                      static_cast<float>(options_.nms_iou), keep);
    for (int k : keep) {
      slam::Detection d;
      d.class_name = c < static_cast<int>(names_.size()) ? names_[static_cast<size_t>(c)] : "class" + std::to_string(c);
      d.score = scores[static_cast<size_t>(c)][static_cast<size_t>(k)];
      d.x1 = b[static_cast<size_t>(k)].x;
      d.y1 = b[static_cast<size_t>(k)].y;
      d.x2 = b[static_cast<size_t>(k)].x + b[static_cast<size_t>(k)].width;
      d.y2 = b[static_cast<size_t>(k)].y + b[static_cast<size_t>(k)].height;
      d.truncated = d.x1 <= 0.5 || d.y1 <= 0.5 || d.x2 >= img_w - 1.5 || d.y2 >= img_h - 1.5;
      dets.push_back(std::move(d));
    }
  }
  std::sort(dets.begin(), dets.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  return dets;
}

}  // namespace activemap::hw::replay
