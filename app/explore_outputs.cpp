#include "explore_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "activemap/slam/geometry/footprint.hpp"
#include "map_outputs.hpp"

namespace activemap::app {

namespace {
nlohmann::json pose_json(const slam::Isometry3& T) {
  const Eigen::Quaterniond q(T.rotation());
  const Eigen::Vector3d t = T.translation();
  return {{"t", {t.x(), t.y(), t.z()}}, {"q", {q.x(), q.y(), q.z(), q.w()}}};
}

// World (x, y) -> image pixel of the top view: x up the image (away from the base), y left.
struct TopView {
  Eigen::Vector2d lo, hi;
  double px_per_m = 800.0;
  int margin = 40;
  int width() const { return static_cast<int>((hi.y() - lo.y()) * px_per_m) + 2 * margin; }
  int height() const { return static_cast<int>((hi.x() - lo.x()) * px_per_m) + 2 * margin; }
  cv::Point px(const Eigen::Vector2d& p) const {
    return {margin + static_cast<int>(std::lround((hi.y() - p.y()) * px_per_m)),
            margin + static_cast<int>(std::lround((hi.x() - p.x()) * px_per_m))};
  }
};

void draw_polygon(cv::Mat& img, const TopView& tv, const slam::Polygon2& poly, const cv::Scalar& colour, int thick) {
  std::vector<cv::Point> pts;
  for (const auto& p : poly) pts.push_back(tv.px(p));
  cv::polylines(img, pts, true, colour, thick, cv::LINE_AA);
}
}  // namespace

std::string views_json(const ExploreResult& r, const std::string& strategy) {
  nlohmann::json j;
  j["strategy"] = strategy;
  j["stop_reason"] = r.stop_reason;
  j["path_m"] = r.path_m;
  nlohmann::json views = nlohmann::json::array();
  for (const auto& v : r.views) {
    nlohmann::json objs = nlohmann::json::array();
    for (const auto& o : v.objects)
      objs.push_back({{"id", o.object_id},
                      {"visible_entropy", o.visible_entropy},
                      {"occupied_ratio", o.occupied_ratio},
                      {"normalised_entropy", o.normalised_entropy},
                      {"r_iou", o.r_iou},
                      {"h_iou", o.h_iou},
                      {"p_v", o.p_v},
                      {"h_v", o.h_v},
                      {"p_class", o.p_class},
                      {"h_class", o.h_class},
                      {"s", o.s},
                      {"term", o.term}});
    views.push_back({{"step", v.step},
                     {"kind", v.kind},
                     {"pose", pose_json(v.T_planned)},
                     {"tracked_pose", pose_json(v.T_tracked)},
                     {"true_pose", v.T_true ? pose_json(*v.T_true) : nlohmann::json()},
                     {"arm_hit", v.arm_hit},
                     {"utility", v.utility},
                     {"rank_score", v.rank_score},
                     {"survey_gain", v.survey_gain},
                     {"survey_left", v.survey_left},
                     {"leads", v.leads},
                     {"candidates", v.candidates},
                     {"skipped", v.skipped},
                     {"path_m", v.path_m},
                     {"objects", objs}});
  }
  j["views"] = views;
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : r.steps)
    steps.push_back({{"step", s.step}, {"kind", s.kind}, {"objects", s.objects}, {"entropy", s.entropy},
                     {"utility", s.utility}});
  j["steps"] = steps;
  return j.dump(2) + "\n";
}

void write_top_view_png(const std::filesystem::path& file, const hw::sim::Scene& scene, const ExploreResult& r,
                        const std::string& title) {
  TopView tv;
  tv.lo = scene.desk.min_corner().cwiseMin(Eigen::Vector2d::Zero());
  tv.hi = scene.desk.max_corner();
  for (const auto& p : r.truth) {
    tv.lo = tv.lo.cwiseMin(p.T.translation().head<2>());
    tv.hi = tv.hi.cwiseMax(p.T.translation().head<2>());
  }
  tv.lo.array() -= 0.05;
  tv.hi.array() += 0.05;
  tv.px_per_m = std::min(900.0, 900.0 / std::max(tv.hi.x() - tv.lo.x(), tv.hi.y() - tv.lo.y()));
  cv::Mat img(tv.height() + 30, tv.width(), CV_8UC3, cv::Scalar(255, 255, 255));
  // Desk and arm base.
  const Eigen::Vector2d dmin = scene.desk.min_corner(), dmax = scene.desk.max_corner();
  cv::rectangle(img, tv.px({dmax.x(), dmax.y()}), tv.px({dmin.x(), dmin.y()}), cv::Scalar(225, 235, 240), cv::FILLED);
  cv::circle(img, tv.px(scene.arm.T_world_base.translation().head<2>()), 8, cv::Scalar(80, 80, 80), cv::FILLED);
  // True footprints (green), estimated (red).
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    const Eigen::Vector2d c = scene.T_world_object(i).translation().head<2>();
    const auto poly = o.shape == hw::sim::Shape::kCylinder
                          ? slam::disc_polygon(c, 0.5 * o.size.x())
                          : slam::rect_polygon({c, o.yaw, 0.5 * o.size.head<2>()});
    draw_polygon(img, tv, poly, cv::Scalar(60, 170, 60), 2);
  }
  for (const auto& o : r.map.objects) {
    const Eigen::Vector2d c = o.centre.head<2>();
    const auto poly = o.shape == slam::ObjectShape::cylinder
                          ? slam::disc_polygon(c, o.radius())
                          : slam::rect_polygon({c, o.rpy.z(), o.half_extents.head<2>()});
    draw_polygon(img, tv, poly, cv::Scalar(40, 40, 220), 2);
    cv::putText(img, o.class_name, tv.px(c) + cv::Point(4, -4), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                cv::Scalar(40, 40, 160), 1, cv::LINE_AA);
  }
  // Camera path (tracked, blue) and the views.
  for (size_t i = 1; i < r.tracked.size(); ++i)
    cv::line(img, tv.px(r.tracked[i - 1].T.translation().head<2>()), tv.px(r.tracked[i].T.translation().head<2>()),
             cv::Scalar(200, 120, 30), 1, cv::LINE_AA);
  int k = 0;
  for (const auto& v : r.views) {
    const slam::Isometry3& T = v.T_true ? *v.T_true : v.T_tracked;
    const cv::Point p = tv.px(T.translation().head<2>());
    cv::circle(img, p, 5, v.step == 0 ? cv::Scalar(0, 160, 255) : cv::Scalar(200, 60, 30), cv::FILLED);
    const Eigen::Vector3d axis = T.rotation().col(2);
    cv::line(img, p, tv.px(T.translation().head<2>() + 0.06 * axis.head<2>()), cv::Scalar(120, 60, 30), 1);
    cv::putText(img, std::to_string(k++), p + cv::Point(6, 12), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  }
  cv::putText(img, title, {10, img.rows - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "green: truth  red: map  blue: camera path  dots: views (orange: init)", {10, 18},
              cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  write_png_atomic(file, img);
}

void write_entropy_png(const std::filesystem::path& file, const ExploreResult& r, const std::string& title) {
  const int W = 640, H = 400, L = 70, R = 20, T = 40, B = 50;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const size_t n = r.steps.size();
  double hmax = 1e-9;
  for (const auto& s : r.steps) hmax = std::max(hmax, s.entropy);
  hmax *= 1.1;
  auto px = [&](size_t i, double h) {
    const double x = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.5;
    return cv::Point(L + static_cast<int>(x * (W - L - R)), H - B - static_cast<int>(h / hmax * (H - T - B)));
  };
  cv::line(img, {L, H - B}, {W - R, H - B}, cv::Scalar(0, 0, 0), 1);
  cv::line(img, {L, T}, {L, H - B}, cv::Scalar(0, 0, 0), 1);
  for (int g = 0; g <= 4; ++g) {
    const double h = hmax * g / 4.0;
    const cv::Point p = px(0, h);
    cv::line(img, {L - 4, p.y}, {L, p.y}, cv::Scalar(0, 0, 0), 1);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", h);
    cv::putText(img, buf, {5, p.y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  for (size_t i = 0; i < n; ++i) {
    const cv::Point p = px(i, r.steps[i].entropy);
    if (i > 0) cv::line(img, px(i - 1, r.steps[i - 1].entropy), p, cv::Scalar(200, 80, 30), 2, cv::LINE_AA);
    cv::circle(img, p, 4, r.steps[i].step == 0 ? cv::Scalar(0, 160, 255) : cv::Scalar(200, 80, 30), cv::FILLED);
    const std::string lab = r.steps[i].step == 0 ? "i" + std::to_string(i + 1) : std::to_string(r.steps[i].step);
    cv::putText(img, lab, {p.x - 5, H - B + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::putText(img, "view (i: init, then NBV step)", {W / 2 - 100, H - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, title + ": total surface-grid entropy (nats)", {L, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  write_png_atomic(file, img);
}

std::string explore_report_markdown(const hw::sim::Scene& scene, const ExploreResult& r, const std::string& strategy,
                                    const slam::eval::SceneObjectMetrics& m, double wall_s) {
  char buf[512];
  std::string s = "# Exploration of " + scene.file.filename().string() + " (" + strategy + ")\n\n";
  std::snprintf(buf, sizeof buf,
                "%zu views (%d NBV steps), %d frames (%d mapped, %d lost), camera path %.2f m, wall %.1f s. "
                "Stopped: %s.\n\n",
                r.views.size(), static_cast<int>(std::count_if(r.views.begin(), r.views.end(),
                                                               [](const ExploreView& v) { return v.step > 0; })),
                r.frames, r.mapped_frames, r.lost_frames, r.path_m, wall_s, r.stop_reason.c_str());
  s += buf;
  std::snprintf(buf, sizeof buf,
                "| 3D IoU | 2D IoU | CDE (cm) | YAE (deg) | matched | missed | false positives |\n"
                "|---|---|---|---|---|---|---|\n| %.3f | %.3f | %.2f | %.2f | %d | %d | %d |\n\n",
                m.mean_iou3d, m.mean_iou2d, m.mean_cde_cm, m.mean_yae_deg, m.matched, m.missed, m.false_positives);
  s += buf;
  s += "![top view](top_view.png)\n\n![entropy per step](entropy.png)\n\n";
  s += "| view | step | objects | entropy (nats) | utility | candidates | skipped | path (m) |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < r.views.size(); ++i) {
    const auto& v = r.views[i];
    const int objects = v.objects_after;
    const double entropy = v.entropy_after;
    std::snprintf(buf, sizeof buf, "| %zu | %s | %d | %.1f | %.3f | %d | %d | %.2f |\n", i,
                  v.step == 0 ? "init" : std::to_string(v.step).c_str(), objects, entropy, v.utility, v.candidates,
                  v.skipped, v.path_m);
    s += buf;
  }
  s += "\nPer-object metrics: metrics.md; views with their per-object features: views.json.\n";
  return s;
}

}  // namespace activemap::app
