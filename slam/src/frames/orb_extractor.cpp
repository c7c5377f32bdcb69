#include "activemap/slam/frames/orb_extractor.hpp"

#include <algorithm>

namespace activemap::slam {

OrbExtractor::OrbExtractor(OrbOptions options) : options_(options) {
  const int detect = std::max(1, static_cast<int>(options_.features * options_.oversample));
  orb_ = cv::ORB::create(detect, options_.scale_factor, options_.levels, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31,
                         options_.fast_threshold);
}

void OrbExtractor::extract(const cv::Mat& gray, std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors) const {
  keypoints->clear();
  *descriptors = cv::Mat();
  if (gray.empty() || gray.type() != CV_8U || gray.cols < 64 || gray.rows < 64) return;
  std::vector<cv::KeyPoint> all;
  orb_->detect(gray, all);
  // Bucket by grid cell: each cell keeps its strongest share, the rest of the budget goes
  // to the strongest leftovers anywhere.
  const int cells = options_.grid_cols * options_.grid_rows;
  const int per_cell = std::max(1, options_.features / std::max(1, cells));
  std::vector<std::vector<int>> bucket(static_cast<size_t>(cells));
  for (int i = 0; i < static_cast<int>(all.size()); ++i) {
    const int cx = std::clamp(static_cast<int>(all[i].pt.x * options_.grid_cols / gray.cols), 0, options_.grid_cols - 1);
    const int cy = std::clamp(static_cast<int>(all[i].pt.y * options_.grid_rows / gray.rows), 0, options_.grid_rows - 1);
    bucket[static_cast<size_t>(cy * options_.grid_cols + cx)].push_back(i);
  }
  auto stronger = [&](int a, int b) {
    if (all[a].response != all[b].response) return all[a].response > all[b].response;
    return a < b;  // deterministic tie break
  };
  std::vector<int> kept, rest;
  for (auto& b : bucket) {
    std::sort(b.begin(), b.end(), stronger);
    for (size_t k = 0; k < b.size(); ++k) (static_cast<int>(k) < per_cell ? kept : rest).push_back(b[k]);
  }
  std::sort(rest.begin(), rest.end(), stronger);
  for (int i : rest) {
    if (static_cast<int>(kept.size()) >= options_.features) break;
    kept.push_back(i);
  }
  std::sort(kept.begin(), kept.end());
  keypoints->reserve(kept.size());
  for (int i : kept) keypoints->push_back(all[i]);
  orb_->compute(gray, *keypoints, *descriptors);
}

}  // namespace activemap::slam
