#include "map_outputs.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "activemap/slam/geometry/solid_mesh.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/map/map_glb.hpp"

namespace activemap::app {

namespace {
// Wireframe edges of an object's solid in the object frame.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> wireframe(const slam::MapObject& o) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> e;
  const Eigen::Vector3d h = o.half_extents;
  if (o.shape == slam::ObjectShape::cylinder) {
    constexpr int kN = 32;
    for (int i = 0; i < kN; ++i) {
      const double a0 = 2.0 * M_PI * i / kN, a1 = 2.0 * M_PI * (i + 1) / kN;
      for (double z : {-h.z(), h.z()})
        e.push_back({{h.x() * std::cos(a0), h.x() * std::sin(a0), z}, {h.x() * std::cos(a1), h.x() * std::sin(a1), z}});
      if (i % 8 == 0) e.push_back({{h.x() * std::cos(a0), h.x() * std::sin(a0), -h.z()}, {h.x() * std::cos(a0), h.x() * std::sin(a0), h.z()}});
    }
    return e;
  }
  auto corner = [&](int i) {
    return Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  };
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) e.push_back({corner(i), corner(i | bit)});
  return e;
}
}  // namespace

cv::Mat draw_map_overlay(const cv::Mat& bgr, const slam::ObjectMap& map, const slam::Isometry3& T_world_camera,
                         const slam::PinholeCamera& K) {
  cv::Mat out = bgr.clone();
  const slam::Isometry3 T_cw = T_world_camera.inverse();
  for (const auto& o : map.objects) {
    const auto c = slam::class_colour(o.class_name);
    const cv::Scalar colour(255 * c[2], 255 * c[1], 255 * c[0]);
    const slam::Isometry3 T_co = T_cw * o.T_world_object();
    for (const auto& [a, b] : wireframe(o)) {
      const Eigen::Vector3d pa = T_co * a, pb = T_co * b;
      if (pa.z() < 0.05 || pb.z() < 0.05) continue;
      const auto ua = K.project(pa), ub = K.project(pb);
      cv::line(out, cv::Point2d(ua->x(), ua->y()), cv::Point2d(ub->x(), ub->y()), colour, 2, cv::LINE_AA);
    }
    const Eigen::Vector3d top = T_co * Eigen::Vector3d(0, 0, o.half_extents.z());
    if (top.z() > 0.05) {
      const auto u = K.project(top);
      cv::putText(out, o.class_name + " " + std::to_string(o.id), cv::Point2d(u->x() - 20, u->y() - 6),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
      cv::putText(out, o.class_name + " " + std::to_string(o.id), cv::Point2d(u->x() - 20, u->y() - 6),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
    }
  }
  return out;
}

std::string metrics_json(const slam::eval::SceneObjectMetrics& m, const nlohmann::json& extra) {
  nlohmann::json j = extra.is_object() ? extra : nlohmann::json::object();
  j["mean"] = {{"iou3d", m.mean_iou3d}, {"iou2d", m.mean_iou2d}, {"cde_cm", m.mean_cde_cm},
               {"yae_deg", m.mean_yae_deg}, {"missed", m.missed}, {"matched", m.matched},
               {"false_positives", m.false_positives}};
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : m.rows) {
    rows.push_back({{"name", r.name},
                    {"class", r.class_name},
                    {"shape", slam::to_string(r.shape)},
                    {"matched", r.matched},
                    {"estimate", r.estimated_name},
                    {"iou3d", r.iou3d},
                    {"iou2d", r.iou2d},
                    {"cde_cm", r.cde_cm ? nlohmann::json(*r.cde_cm) : nlohmann::json(nullptr)},
                    {"yae_deg", r.yae_deg ? nlohmann::json(*r.yae_deg) : nlohmann::json(nullptr)}});
  }
  j["objects"] = rows;
  return j.dump(2) + "\n";
}

std::string metrics_markdown(const slam::eval::SceneObjectMetrics& m, const std::string& title) {
  std::string s = "# " + title + "\n\n| object | class | shape | 3D IoU | 2D IoU | CDE (cm) | YAE (deg) |\n|---|---|---|---|---|---|---|\n";
  char buf[256];
  for (const auto& r : m.rows) {
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %.3f | %.3f | %s | %s |\n", r.name.c_str(), r.class_name.c_str(),
                  slam::to_string(r.shape), r.iou3d, r.iou2d,
                  r.cde_cm ? std::to_string(*r.cde_cm).substr(0, 5).c_str() : "missed",
                  r.yae_deg ? std::to_string(*r.yae_deg).substr(0, 5).c_str() : "-");
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "| **mean** | | | **%.3f** | **%.3f** | **%.2f** | **%.2f** |\n\n%d matched, %d missed, %d false positives.\n",
                m.mean_iou3d, m.mean_iou2d, m.mean_cde_cm, m.mean_yae_deg, m.matched, m.missed, m.false_positives);
  return s + buf;
}

void write_png_atomic(const std::filesystem::path& file, const cv::Mat& image) {
  std::vector<uint8_t> buf;
  if (!cv::imencode(".png", image, buf)) throw std::runtime_error("cannot encode " + file.string());
  slam::io::write_file_atomic(file, buf);
}

}  // namespace activemap::app
