#include "activemap/hw/sim/detector_calibration.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>

#include "activemap/hw/sim/sim_detector.hpp"
#include "activemap/slam/eval/hungarian.hpp"

namespace activemap::hw::sim {

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  const size_t j = std::min(v.size() - 1, i + 1);
  return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
}

constexpr size_t kMaxConfusions = 4;  // the fit keeps each class's most frequent look-alikes

double round_to(double x, double step) { return std::round(x / step) * step; }

const char* kSideNames[4] = {"x1", "y1", "x2", "y2"};

std::string fmt(double x, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

}  // namespace

std::vector<TrueBox> true_boxes(const cv::Mat& ids, const std::vector<std::string>& class_of_id, int min_pixels,
                                const std::vector<bool>& solid_outside) {
  std::vector<TrueBox> out;
  for (const IdStatistics& s : id_statistics(ids)) {
    if (s.id >= class_of_id.size() || class_of_id[s.id].empty()) continue;
    if (s.pixels < min_pixels) continue;
    TrueBox t;
    t.class_name = class_of_id[s.id];
    t.x1 = s.u_min;
    t.y1 = s.v_min;
    t.x2 = s.u_max;
    t.y2 = s.v_max;
    t.pixels = s.pixels;
    t.truncated = s.u_min == 0 || s.v_min == 0 || s.u_max == ids.cols - 1 || s.v_max == ids.rows - 1 ||
                  (s.id < solid_outside.size() && solid_outside[s.id]);
    out.push_back(t);
  }
  return out;
}

bool solid_leaves_image(const SceneObject& o, const slam::Isometry3& T_world_object,
                        const slam::Isometry3& T_world_camera, const slam::PinholeCamera& K) {
  std::vector<Eigen::Vector3d> corners;  // object frame
  const Eigen::Vector3d h = o.half_extents();
  if (o.shape == Shape::kCylinder) {
    for (int k = 0; k < 24; ++k) {
      const double a = k * std::numbers::pi / 12.0;
      for (double z : {-h.z(), h.z()}) corners.emplace_back(h.x() * std::cos(a), h.x() * std::sin(a), z);
    }
  } else {
    for (int k = 0; k < 8; ++k)
      corners.emplace_back((k & 1 ? 1 : -1) * h.x(), (k & 2 ? 1 : -1) * h.y(), (k & 4 ? 1 : -1) * h.z());
  }
  const slam::Isometry3 T_camera_object = T_world_camera.inverse() * T_world_object;
  for (const auto& c : corners) {
    const Eigen::Vector3d p = T_camera_object * c;
    if (p.z() <= 1e-6) return true;
    const double u = K.fx * p.x() / p.z() + K.cx, v = K.fy * p.y() / p.z() + K.cy;
    if (u < 0.0 || v < 0.0 || u > K.width - 1.0 || v > K.height - 1.0) return true;
  }
  return false;
}

double box_iou(const TrueBox& t, const slam::Detection& d) {
  const double tx2 = t.x2 + 1.0, ty2 = t.y2 + 1.0;
  const double iw = std::min(tx2, d.x2) - std::max(t.x1, d.x1), ih = std::min(ty2, d.y2) - std::max(t.y1, d.y1);
  if (iw <= 0.0 || ih <= 0.0) return 0.0;
  const double inter = iw * ih;
  const double uni = (tx2 - t.x1) * (ty2 - t.y1) + (d.x2 - d.x1) * (d.y2 - d.y1) - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

SizeBin size_bin(double height_px) {
  if (height_px < 50.0) return SizeBin::kSmall;
  if (height_px <= 120.0) return SizeBin::kMedium;
  return SizeBin::kLarge;
}

const char* size_bin_name(SizeBin b) {
  switch (b) {
    case SizeBin::kSmall: return "<50";
    case SizeBin::kMedium: return "50-120";
    default: return ">120";
  }
}

ErrorSummary summarise(const std::vector<double>& values) {
  ErrorSummary s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) return s;
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / s.n;
  double ss = 0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;
  std::vector<double> a;
  for (double v : values) a.push_back(std::abs(v));
  s.median_abs = quantile(a, 0.5);
  s.p90_abs = quantile(a, 0.9);
  return s;
}

void DetectorStatsAccumulator::add_frame(const std::vector<TrueBox>& truth,
                                         const std::vector<slam::Detection>& detections) {
  ++frames_;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd cost(static_cast<Eigen::Index>(truth.size()), static_cast<Eigen::Index>(detections.size()));
  Eigen::MatrixXd iou(cost.rows(), cost.cols());
  for (size_t i = 0; i < truth.size(); ++i)
    for (size_t j = 0; j < detections.size(); ++j) {
      const double v = box_iou(truth[i], detections[j]);
      iou(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v;
      cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v >= iou_threshold_ ? 1.0 - v : kInf;
    }
  const std::vector<int> match =
      truth.empty() ? std::vector<int>{} : slam::eval::hungarian_assignment(cost);
  std::vector<bool> used(detections.size(), false);
  for (size_t i = 0; i < truth.size(); ++i) {
    Truth t;
    t.box = truth[i];
    const int j = match[i];
    if (j >= 0) {
      const slam::Detection& d = detections[static_cast<size_t>(j)];
      used[static_cast<size_t>(j)] = true;
      t.matched = true;
      t.detected_class = d.class_name;
      t.score = d.score;
      t.iou = iou(static_cast<Eigen::Index>(i), j);
      // The jitter model's convention: x2, y2 are the last pixel inside.
      t.error = {d.x1 - t.box.x1, d.y1 - t.box.y1, d.x2 - t.box.x2, d.y2 - t.box.y2};
    }
    truths_.push_back(t);
  }
  for (size_t j = 0; j < detections.size(); ++j)
    if (!used[j]) false_positives_.push_back(detections[j]);
}

DetectorStats DetectorStatsAccumulator::stats() const {
  DetectorStats s;
  s.frames = frames_;
  s.iou_threshold = iou_threshold_;
  auto cell = [&](const std::string& label, auto&& in) {
    CellStats c;
    c.label = label;
    std::array<std::vector<double>, 4> e, rel;
    std::vector<double> ious;
    for (const Truth& t : truths_) {
      if (!in(t)) continue;
      ++c.truths;
      if (!t.matched) continue;
      ++c.detected;
      ious.push_back(t.iou);
      for (int k = 0; k < 4; ++k) {
        e[k].push_back(t.error[k]);
        rel[k].push_back(t.error[k] / (k % 2 == 0 ? t.box.width_px() : t.box.height_px()));
      }
    }
    for (int k = 0; k < 4; ++k) {
      c.side[k] = summarise(e[k]);
      c.side_rel[k] = summarise(rel[k]);
    }
    c.iou = summarise(ious);
    return c;
  };
  for (SizeBin b : {SizeBin::kSmall, SizeBin::kMedium, SizeBin::kLarge})
    for (bool trunc : {false, true})
      s.cells.push_back(cell(std::string(size_bin_name(b)) + (trunc ? " truncated" : ""), [&](const Truth& t) {
        return size_bin(t.box.height_px()) == b && t.box.truncated == trunc;
      }));
  s.cells.push_back(cell("all", [](const Truth&) { return true; }));

  std::vector<double> tp_scores, fp_scores, fw, fh;
  for (const Truth& t : truths_) {
    s.confusion[t.box.class_name][t.matched ? t.detected_class : "missed"] += 1;
    if (!t.matched) continue;
    tp_scores.push_back(t.score);
    for (double v : t.error) s.abs_side_errors_px.push_back(std::abs(v));
    if (s.min_detected_pixels == 0 || t.box.pixels < s.min_detected_pixels) s.min_detected_pixels = t.box.pixels;
    if (s.min_detected_height_px == 0 || t.box.height_px() < s.min_detected_height_px)
      s.min_detected_height_px = t.box.height_px();
  }
  for (const slam::Detection& d : false_positives_) {
    fp_scores.push_back(d.score);
    fw.push_back(d.x2 - d.x1);
    fh.push_back(d.y2 - d.y1);
    s.fp_sides_px.push_back(d.x2 - d.x1);
    s.fp_sides_px.push_back(d.y2 - d.y1);
    s.fp_classes[d.class_name] += 1;
  }
  s.false_positives = static_cast<int>(false_positives_.size());
  s.tp_score = summarise(tp_scores);
  s.fp_score = summarise(fp_scores);
  s.fp_width = summarise(fw);
  s.fp_height = summarise(fh);
  return s;
}

DetectorSpec fit_jitter_model(const DetectorStats& s, const DetectorSpec& base) {
  DetectorSpec d = base;
  d.model = DetectorModel::kJitter;
  if (!s.abs_side_errors_px.empty()) {
    const double q10 = quantile(s.abs_side_errors_px, 0.1), q90 = quantile(s.abs_side_errors_px, 0.9);
    const double span = (q90 - q10) / 0.8;  // U[a, b]: q10 = a + 0.1 (b - a), q90 = a + 0.9 (b - a)
    d.jitter_min_px = round_to(std::max(0.0, q10 - 0.1 * span), 0.1);
    d.jitter_max_px = std::max(d.jitter_min_px, round_to(q90 + 0.1 * span, 0.1));
  }
  int big = 0, big_found = 0, small = 0, small_found = 0, trunc = 0, trunc_found = 0;
  for (const CellStats& c : s.cells) {
    if (c.label == "all") continue;
    const bool is_trunc = c.label.find("truncated") != std::string::npos;
    const bool is_small = c.label.rfind("<50", 0) == 0;
    if (is_trunc) {
      trunc += c.truths;
      trunc_found += c.detected;
    } else if (is_small) {
      small += c.truths;
      small_found += c.detected;
    } else {
      big += c.truths;
      big_found += c.detected;
    }
  }
  auto rate = [](int n, int found) { return round_to(1.0 - static_cast<double>(found) / n, 0.001); };
  if (big > 0) d.miss_rate = rate(big, big_found);
  if (small > 0) {
    d.small_px = 50;
    d.miss_rate_small = rate(small, small_found);
  }
  if (trunc > 0) d.miss_rate_truncated = rate(trunc, trunc_found);

  int matched = 0, confused = 0;
  d.confusions.clear();
  for (const auto& [truth, row] : s.confusion) {
    std::vector<std::pair<int, std::string>> alts;
    for (const auto& [det, n] : row) {
      if (det == "missed") continue;
      matched += n;
      if (det != truth) {
        confused += n;
        alts.emplace_back(-n, det);
      }
    }
    std::sort(alts.begin(), alts.end());
    for (size_t k = 0; k < alts.size() && k < kMaxConfusions; ++k) d.confusions[truth].push_back(alts[k].second);
  }
  d.confusion_rate = matched > 0 ? round_to(static_cast<double>(confused) / matched, 0.001) : 0.0;
  if (s.tp_score.n > 0) {
    d.score_mean = round_to(s.tp_score.mean, 0.001);
    d.score_sigma = round_to(s.tp_score.sd, 0.001);
  }
  d.false_positives_per_image = round_to(s.false_positives_per_image(), 0.001);
  if (!s.fp_sides_px.empty()) {
    const double lo = std::max(2.0, round_to(quantile(s.fp_sides_px, 0.1), 1.0));
    d.false_positive_size_px = {lo, std::max(lo, round_to(quantile(s.fp_sides_px, 0.9), 1.0))};
  }
  if (s.fp_score.n > 0) {
    d.false_positive_score_mean = round_to(s.fp_score.mean, 0.001);
    d.false_positive_score_sigma = round_to(s.fp_score.sd, 0.001);
  }
  if (s.min_detected_pixels > 0) d.min_pixels = std::max(base.min_pixels, s.min_detected_pixels);
  return d;
}

std::string detector_yaml(const DetectorSpec& d) {
  std::ostringstream y;
  auto num = [](double x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  y << "detector:\n";
  y << "  model: jitter\n";
  y << "  enabled: " << (d.enabled ? "true" : "false") << "\n";
  y << "  jitter_px: [" << num(d.jitter_min_px) << ", " << num(d.jitter_max_px) << "]\n";
  y << "  miss_rate: " << num(d.miss_rate) << "\n";
  if (d.small_px > 0 && d.miss_rate_small >= 0.0) {
    y << "  small_px: " << d.small_px << "\n";
    y << "  miss_rate_small: " << num(d.miss_rate_small) << "\n";
  }
  if (d.miss_rate_truncated >= 0.0) y << "  miss_rate_truncated: " << num(d.miss_rate_truncated) << "\n";
  y << "  confusion_rate: " << num(d.confusion_rate) << "\n";
  y << "  score: [" << num(d.score_mean) << ", " << num(d.score_sigma) << "]\n";
  y << "  min_pixels: " << d.min_pixels << "\n";
  y << "  seed: " << d.seed << "\n";
  if (d.false_positives_per_image > 0.0) {
    y << "  false_positives_per_image: " << num(d.false_positives_per_image) << "\n";
    y << "  false_positive_size_px: [" << num(d.false_positive_size_px.x()) << ", "
      << num(d.false_positive_size_px.y()) << "]\n";
    y << "  false_positive_score: [" << num(d.false_positive_score_mean) << ", "
      << num(d.false_positive_score_sigma) << "]\n";
  }
  if (!d.confusions.empty()) {
    y << "  confusions:\n";
    for (const auto& [c, alts] : d.confusions) {
      if (alts.empty()) continue;
      y << "    \"" << c << "\": [";
      for (size_t k = 0; k < alts.size(); ++k) y << (k ? ", " : "") << "\"" << alts[k] << "\"";
      y << "]\n";
    }
  }
  return y.str();
}

namespace {

nlohmann::json summary_json(const ErrorSummary& e) {
  return {{"n", e.n}, {"mean", e.mean}, {"sd", e.sd}, {"median_abs", e.median_abs}, {"p90_abs", e.p90_abs}};
}

nlohmann::json stats_to_json(const DetectorStats& s) {
  nlohmann::json j;
  j["frames"] = s.frames;
  j["iou_threshold"] = s.iou_threshold;
  for (const CellStats& c : s.cells) {
    nlohmann::json cj;
    cj["group"] = c.label;
    cj["truths"] = c.truths;
    cj["detected"] = c.detected;
    cj["detection_rate"] = c.detection_rate();
    cj["miss_rate"] = c.truths > 0 ? 1.0 - c.detection_rate() : 0.0;
    for (int k = 0; k < 4; ++k) {
      cj["side_error_px"][kSideNames[k]] = summary_json(c.side[k]);
      cj["side_error_rel"][kSideNames[k]] = summary_json(c.side_rel[k]);
    }
    cj["iou"] = {{"mean", c.iou.mean}, {"sd", c.iou.sd}, {"median", c.iou.median_abs}};
    j["groups"].push_back(cj);
  }
  j["false_positives"] = s.false_positives;
  j["false_positives_per_image"] = s.false_positives_per_image();
  j["false_positive_width_px"] = summary_json(s.fp_width);
  j["false_positive_height_px"] = summary_json(s.fp_height);
  j["false_positive_classes"] = s.fp_classes;
  j["confusion"] = s.confusion;
  j["true_positive_score"] = summary_json(s.tp_score);
  j["false_positive_score"] = summary_json(s.fp_score);
  j["min_detected_pixels"] = s.min_detected_pixels;
  j["min_detected_height_px"] = s.min_detected_height_px;
  return j;
}

void markdown_tables(std::ostringstream& m, const DetectorStats& s) {
  m << "| group | truths | detected | miss rate | IoU mean | x1 mean/sd | y1 mean/sd | x2 mean/sd | y2 mean/sd | "
       "median abs err px | p90 abs err px | median abs err rel |\n";
  m << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CellStats& c : s.cells) {
    if (c.truths == 0) continue;
    double med = 0, p90 = 0, rel = 0;
    for (int k = 0; k < 4; ++k) {
      med += c.side[k].median_abs / 4;
      p90 += c.side[k].p90_abs / 4;
      rel += c.side_rel[k].median_abs / 4;
    }
    m << "| " << c.label << " | " << c.truths << " | " << c.detected << " | " << fmt(1.0 - c.detection_rate(), 3)
      << " | " << (c.detected ? fmt(c.iou.mean) : "-");
    for (int k = 0; k < 4; ++k)
      m << " | " << (c.detected ? fmt(c.side[k].mean, 1) + " / " + fmt(c.side[k].sd, 1) : "-");
    m << " | " << (c.detected ? fmt(med, 1) : "-") << " | " << (c.detected ? fmt(p90, 1) : "-") << " | "
      << (c.detected ? fmt(rel, 3) : "-") << " |\n";
  }
}

}  // namespace

std::string stats_json(const DetectorStats& s, const DetectorStats& s_iou50, const DetectorSpec& fitted) {
  nlohmann::json j;
  j["iou_0_3"] = stats_to_json(s);
  j["iou_0_5"] = stats_to_json(s_iou50);
  j["fitted_detector_yaml"] = detector_yaml(fitted);
  return j.dump(2) + "\n";
}

std::string stats_markdown(const DetectorStats& s, const DetectorStats& s_iou50, const DetectorSpec& fitted) {
  std::ostringstream m;
  m << "# FastestDet on the renders\n\n";
  m << s.frames << " frames. Side errors: detection - true box (tight inclusive pixel bounds), px; rel = / true "
       "width (x) or height (y). Groups by true box height (px) and truncation.\n\n";
  m << "## IoU >= " << fmt(s.iou_threshold, 1) << "\n\n";
  markdown_tables(m, s);
  m << "\n## IoU >= " << fmt(s_iou50.iou_threshold, 1) << "\n\n";
  markdown_tables(m, s_iou50);
  m << "\n## False positives (IoU >= " << fmt(s.iou_threshold, 1) << ")\n\n";
  m << s.false_positives << " in " << s.frames << " frames (" << fmt(s.false_positives_per_image(), 3)
    << " per image); width median " << fmt(s.fp_width.median_abs, 0) << " px (p90 " << fmt(s.fp_width.p90_abs, 0)
    << "), height median " << fmt(s.fp_height.median_abs, 0) << " px (p90 " << fmt(s.fp_height.p90_abs, 0)
    << "); classes:";
  for (const auto& [c, n] : s.fp_classes) m << " " << c << " " << n << ";";
  m << "\n\nScores: true positives " << fmt(s.tp_score.mean, 3) << " +- " << fmt(s.tp_score.sd, 3) << " (n "
    << s.tp_score.n << "), false positives " << fmt(s.fp_score.mean, 3) << " +- " << fmt(s.fp_score.sd, 3) << " (n "
    << s.fp_score.n << "). Smallest detected object: " << s.min_detected_pixels << " visible px, "
    << fmt(s.min_detected_height_px, 0) << " px tall.\n\n";
  m << "## Confusions (true class -> detected class, IoU >= " << fmt(s.iou_threshold, 1) << ")\n\n";
  m << "| true | detections |\n|---|---|\n";
  for (const auto& [t, row] : s.confusion) {
    m << "| " << t << " |";
    std::vector<std::pair<int, std::string>> v;
    for (const auto& [d, n] : row) v.emplace_back(-n, d);
    std::sort(v.begin(), v.end());
    for (const auto& [n, d] : v) m << " " << d << " " << -n << ";";
    m << " |\n";
  }
  m << "\n## Fitted jitter model\n\n```yaml\n" << detector_yaml(fitted) << "```\n";
  return m.str();
}

}  // namespace activemap::hw::sim
