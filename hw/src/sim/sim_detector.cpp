#include "activemap/hw/sim/sim_detector.hpp"

#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/render/recycled_images.hpp"
#include "activemap/slam/seed_mix.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace activemap::hw::sim {

namespace {
// False positives: their own random stream (the objects' draws stay as they are).
void add_false_positives(const cv::Mat& ids, const std::vector<std::string>& class_of_id, const DetectorSpec& spec,
                         uint64_t seed, std::vector<slam::Detection>* out) {
  std::vector<std::string> classes;
  for (const auto& c : class_of_id)
    if (!c.empty() && std::find(classes.begin(), classes.end(), c) == classes.end()) classes.push_back(c);
  if (classes.empty()) return;
  std::mt19937_64 rng(slam::mix_seed(seed, 0x6670ULL));  // "fp"
  std::poisson_distribution<int> count(spec.false_positives_per_image);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> score(spec.false_positive_score_mean, spec.false_positive_score_sigma);
  const double W = ids.cols, H = ids.rows;
  const double lo = spec.false_positive_size_px.x(), hi = spec.false_positive_size_px.y();
  const int n = count(rng);
  for (int k = 0; k < n; ++k) {
    const double w = std::min(W - 1, lo + (hi - lo) * unit(rng)), h = std::min(H - 1, lo + (hi - lo) * unit(rng));
    const double x1 = (W - 1 - w) * unit(rng), y1 = (H - 1 - h) * unit(rng);
    const size_t c = std::min(classes.size() - 1, static_cast<size_t>(unit(rng) * static_cast<double>(classes.size())));
    const double s = score(rng);
    slam::Detection d;
    d.class_name = classes[c];
    d.x1 = x1;
    d.y1 = y1;
    d.x2 = x1 + w;
    d.y2 = y1 + h;
    d.score = std::clamp(s, 0.05, 0.999);
    d.truncated = d.x1 <= 0.5 || d.y1 <= 0.5 || d.x2 >= W - 1.5 || d.y2 >= H - 1.5;
    out->push_back(std::move(d));
  }
}
}  // namespace

std::vector<IdStatistics> id_statistics(const cv::Mat& ids) {
  CV_Assert(ids.type() == CV_16UC1);
  // A row is runs of one id (an object's or the desk's span): one map look-up per run.
  std::map<uint16_t, IdStatistics> stats;
  for (int v = 0; v < ids.rows; ++v) {
    const uint16_t* row = ids.ptr<uint16_t>(v);
    for (int u = 0; u < ids.cols;) {
      const uint16_t id = row[u];
      int end = u + 1;
      while (end < ids.cols && row[end] == id) ++end;
      if (id != 0) {
        auto [it, fresh] = stats.try_emplace(id);
        IdStatistics& s = it->second;
        if (fresh) {
          s.id = id;
          s.u_min = s.u_max = u;
          s.v_min = s.v_max = v;
        }
        s.pixels += end - u;
        s.u_min = std::min(s.u_min, u);
        s.u_max = std::max(s.u_max, end - 1);
        s.v_min = std::min(s.v_min, v);
        s.v_max = std::max(s.v_max, v);
      }
      u = end;
    }
  }
  std::vector<IdStatistics> out;
  for (auto& [id, s] : stats) out.push_back(s);
  return out;
}

std::vector<slam::Detection> detect_from_ids(const cv::Mat& ids,
                                             const std::vector<std::string>& class_of_id,
                                             const DetectorSpec& spec,
                                             const SimDetectorOptions& options, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> score_noise(spec.score_mean, spec.score_sigma);
  const double W = ids.cols, H = ids.rows;
  std::vector<slam::Detection> out;
  for (const IdStatistics& s : id_statistics(ids)) {
    if (s.id == kDeskInstanceId || s.id == kArmInstanceId) continue;  // never objects
    if (s.id >= class_of_id.size() || class_of_id[s.id].empty()) continue;
    if (s.pixels < spec.min_pixels) continue;
    // Draw every random number for every object, used or not, so that changing one
    // rate does not reshuffle the noise of the other objects.
    const double miss_draw = unit(rng), confuse_draw = unit(rng), pick_draw = unit(rng);
    double jitter[4];
    for (double& j : jitter) {
      const double mag = spec.jitter_min_px + (spec.jitter_max_px - spec.jitter_min_px) * unit(rng);
      j = (unit(rng) < 0.5 ? -1.0 : 1.0) * mag;
    }
    const double score = score_noise(rng);

    slam::Detection d;
    d.class_name = class_of_id[s.id];
    d.x1 = s.u_min;
    d.y1 = s.v_min;
    d.x2 = s.u_max;
    d.y2 = s.v_max;
    d.truncated = s.u_min == 0 || s.v_min == 0 || s.u_max == ids.cols - 1 || s.v_max == ids.rows - 1;
    d.score = 1.0;
    if (options.noise) {
      double miss_rate = spec.miss_rate;
      if (spec.small_px > 0 && spec.miss_rate_small >= 0.0 && s.v_max - s.v_min + 1 < spec.small_px)
        miss_rate = spec.miss_rate_small;
      if (d.truncated && spec.miss_rate_truncated >= 0.0) miss_rate = spec.miss_rate_truncated;
      if (miss_draw < miss_rate) continue;
      if (confuse_draw < spec.confusion_rate) {
        auto it = spec.confusions.find(d.class_name);
        if (it != spec.confusions.end() && !it->second.empty()) {
          const auto k = std::min(it->second.size() - 1,
                                  static_cast<size_t>(pick_draw * static_cast<double>(it->second.size())));
          d.class_name = it->second[k];
        }
      }
      d.x1 = std::clamp(d.x1 + jitter[0], 0.0, W - 1);
      d.y1 = std::clamp(d.y1 + jitter[1], 0.0, H - 1);
      d.x2 = std::clamp(d.x2 + jitter[2], 0.0, W - 1);
      d.y2 = std::clamp(d.y2 + jitter[3], 0.0, H - 1);
      if (d.x2 <= d.x1 || d.y2 <= d.y1) continue;  // jitter collapsed a tiny box
      d.score = std::clamp(score, 0.05, 0.999);
    }
    if (options.with_masks) {
      d.mask = render::recycled_image(ids.rows, ids.cols, CV_8UC1);  // compare writes every pixel
      cv::compare(ids, cv::Scalar(s.id), d.mask, cv::CMP_EQ);
    }
    out.push_back(std::move(d));
  }
  if (options.noise && spec.false_positives_per_image > 0.0) add_false_positives(ids, class_of_id, spec, seed, &out);
  return out;
}

std::vector<slam::Detection> filter_onnx_detections(std::vector<slam::Detection> detections,
                                                    const cv::Mat& ids, const DetectorSpec& spec) {
  CV_Assert(ids.type() == CV_16UC1);
  std::vector<slam::Detection> out;
  const double W = ids.cols, H = ids.rows;
  for (slam::Detection& d : detections) {
    if (!spec.classes.empty()) {
      const auto it = spec.classes.find(d.class_name);
      if (it == spec.classes.end()) continue;
      d.class_name = it->second;
    }
    const int u0 = std::clamp(static_cast<int>(std::floor(d.x1)), 0, ids.cols - 1);
    const int v0 = std::clamp(static_cast<int>(std::floor(d.y1)), 0, ids.rows - 1);
    const int u1 = std::clamp(static_cast<int>(std::ceil(d.x2)), 0, ids.cols - 1);
    const int v1 = std::clamp(static_cast<int>(std::ceil(d.y2)), 0, ids.rows - 1);
    const cv::Mat roi = ids(cv::Range(v0, v1 + 1), cv::Range(u0, u1 + 1));
    const int arm = cv::countNonZero(roi == kArmInstanceId);
    if (2 * arm > static_cast<int>(roi.total())) continue;  // mostly the arm: never an object
    d.mask.release();
    d.truncated = d.x1 <= 0.5 || d.y1 <= 0.5 || d.x2 >= W - 1.5 || d.y2 >= H - 1.5;
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace activemap::hw::sim
