// activemap fit-clouds: fits every labelled object of real labelled point clouds (e.g. the
// mOSD Kinect tabletop clouds) as a cuboid or cylinder from its points and the table
// plane, and scores each fit by its 3D IoU with the tight upright box of the labelled
// points (docs/objects.md "Real labelled clouds", docs/formats.md "fit.json").
#include <spdlog/spdlog.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "activemap/hw/replay/labelled_pcd_reader.hpp"
#include "activemap/slam/eval/iou_solid.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/objects/fit_object_points.hpp"
#include "activemap/slam/objects/isolation_forest.hpp"
#include "activemap/slam/plane/table_plane_fit.hpp"
#include "commands.hpp"
#include "run_info.hpp"
#include "output_folder.hpp"

namespace activemap::app {

namespace {
using nlohmann::json;

constexpr const char* kReference =
    "tight upright box of the object's finite labelled points: z = the table normal, yaw of the minimum-area "
    "rectangle of the points' top view, in-plane extents the min/max of the points in that frame, height from "
    "the table plane up to the highest point";

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

double yaw_deg(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)) * 180.0 / std::numbers::pi; }

// The cloud's object groups: label -> object id and whether a label is the table.
struct LabelScheme {
  bool raw = false;
  bool is_table(uint32_t l) const { return !raw && l >= 1 && l <= 9; }
  // 0: not an object.
  uint32_t object_of(uint32_t l) const {
    if (raw) return l;
    return l >= 10 ? l / 10 : 0;
  }
};

struct Table {
  bool ok = false;
  std::string why;
  slam::TablePlane plane;  // camera frame, normal towards the camera
  int inliers = 0;
  double rms_m = 0.0;
  Eigen::Matrix3d R_camera_table = Eigen::Matrix3d::Identity();  // columns: table x, y, z (= normal)
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();               // on the plane, camera frame
};

// RANSAC plane of the support points; "up" is the plane normal on the camera's side.
Table fit_table(const std::vector<Eigen::Vector3d>& support) {
  Table t;
  if (support.size() < 50) {
    t.why = std::to_string(support.size()) + " support points (50 needed)";
    return t;
  }
  // Up hint: the support's least-variance direction, turned towards the camera (origin).
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : support) c += p;
  c /= static_cast<double>(support.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : support) cov += (p - c) * (p - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Vector3d hint = es.eigenvectors().col(0);
  if (hint.dot(-c) < 0.0) hint = -hint;
  slam::TablePlaneFitOptions po;
  po.up_hint = hint;
  const slam::TablePlaneFit fit = slam::fit_table_plane(support, po);
  if (!fit.ok) {
    t.why = fit.why;
    return t;
  }
  t.plane = fit.plane;
  if (t.plane.d < 0.0) {  // camera below the plane: flip so that up faces the camera
    t.plane.normal = -t.plane.normal;
    t.plane.d = -t.plane.d;
  }
  t.inliers = static_cast<int>(fit.inliers.size());
  t.rms_m = fit.rms_m;
  const Eigen::Vector3d z = t.plane.normal.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(z) * z;  // camera x on the plane
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY().dot(z) * z;
  x.normalize();
  t.R_camera_table.col(0) = x;
  t.R_camera_table.col(1) = z.cross(x);
  t.R_camera_table.col(2) = z;
  Eigen::Vector3d ci = Eigen::Vector3d::Zero();
  for (int i : fit.inliers) ci += support[static_cast<size_t>(i)];
  ci /= static_cast<double>(std::max<size_t>(1, fit.inliers.size()));
  t.origin = ci - t.plane.height_at(ci) * z;
  t.ok = true;
  return t;
}

slam::eval::ObjectSolid solid_of(const slam::objects::OrientedBox& b, slam::ObjectShape shape, const std::string& name) {
  slam::eval::ObjectSolid s;
  s.name = name;
  s.class_name = "object";
  s.shape = shape == slam::ObjectShape::cylinder ? slam::ObjectShape::cylinder : slam::ObjectShape::cuboid;
  s.centre = b.centre;
  s.R_world_object = b.R_world_object;
  s.half_extents = b.half_extents;
  return s;
}

std::string cm(const Eigen::Vector3d& size_m) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f x %.1f x %.1f", size_m.x() * 100, size_m.y() * 100, size_m.z() * 100);
  return buf;
}
}  // namespace

int run_fit_clouds(const FitCloudsOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.pcd.empty() || o.out.empty()) {
    std::fprintf(stderr, "activemap fit-clouds: give --pcd FILE... and --out DIR\n");
    return kExitBadInput;
  }
  // Read every cloud first: bad input stops the run before anything is written.
  std::vector<hw::replay::LabelledCloud> clouds;
  for (const auto& f : o.pcd) {
    std::string error;
    auto c = hw::replay::read_labelled_pcd(f, &error);
    if (!c) {
      std::fprintf(stderr, "activemap fit-clouds: %s\n", error.c_str());
      return kExitBadInput;
    }
    clouds.push_back(std::move(*c));
  }
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const LabelScheme scheme{o.raw_labels};
  const uint64_t seed = o.seed.value_or(1);

  json jclouds = json::array();
  std::ostringstream md;
  md << "# Object fits on labelled point clouds\n\n"
     << "Reference: " << kReference << ". Shapes from the points alone (no classes). A cylinder's IoU with a box "
     << "is at most pi/4 = 0.785 (the inscribed cylinder).\n\n"
     << "| cloud | object | labels | points | shape | size (cm) | reference (cm) | IoU 3D |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  double iou_sum = 0.0;
  int iou_n = 0, objects_total = 0;
  std::map<std::string, std::pair<double, int>> by_shape;
  for (const auto& cloud : clouds) {
    const std::string cname = cloud.file.filename().string();
    json jc;
    jc["file"] = cloud.file.string();
    jc["width"] = cloud.width;
    jc["height"] = cloud.height;
    jc["points_finite"] = cloud.finite_count();
    // Support points: the table labels (mOSD 1-9), or every finite point with --raw-labels.
    std::vector<Eigen::Vector3d> support;
    std::map<uint32_t, std::vector<Eigen::Vector3d>> groups;
    std::map<uint32_t, std::vector<uint32_t>> parts;
    for (size_t i = 0; i < cloud.size(); ++i) {
      if (!cloud.points[i].allFinite()) continue;
      const Eigen::Vector3d p = cloud.points[i].cast<double>();
      const uint32_t l = cloud.labels[i];
      if (scheme.raw || scheme.is_table(l)) support.push_back(p);
      if (const uint32_t id = scheme.object_of(l)) {
        groups[id].push_back(p);
        auto& pl = parts[id];
        if (std::find(pl.begin(), pl.end(), l) == pl.end()) pl.push_back(l);
      }
    }
    for (auto& [id, pl] : parts) std::sort(pl.begin(), pl.end());
    const Table table = fit_table(support);
    if (!table.ok) {
      spdlog::warn("{}: no table plane: {}", cname, table.why);
      jc["error"] = "no table plane: " + table.why;
      jc["objects"] = json::array();
      jclouds.push_back(jc);
      md << "| " << cname << " | - | - | - | no table plane: " << table.why << " | | | |\n";
      continue;
    }
    spdlog::info("{}: table normal ({:.3f} {:.3f} {:.3f}), d {:.3f} m, {} inliers, rms {:.1f} mm; {} objects", cname,
                 table.plane.normal.x(), table.plane.normal.y(), table.plane.normal.z(), table.plane.d,
                 table.inliers, table.rms_m * 1e3, groups.size());
    jc["plane"] = {{"normal", vec(table.plane.normal)}, {"d", table.plane.d}, {"inliers", table.inliers},
                   {"rms_m", table.rms_m}, {"support_points", support.size()}};
    json rows = json::array();
    for (int r = 0; r < 3; ++r)
      rows.push_back(json::array({table.R_camera_table(r, 0), table.R_camera_table(r, 1), table.R_camera_table(r, 2)}));
    jc["table_frame"] = {{"origin_camera", vec(table.origin)}, {"R_camera_table", rows}};
    // Objects in the table frame: z up, the plane at z = 0 (IoUs take cylinder axes as z).
    const slam::TablePlane flat{Eigen::Vector3d::UnitZ(), 0.0};
    json jobjs = json::array();
    for (auto& [id, pts_cam] : groups) {
      ++objects_total;
      std::vector<Eigen::Vector3d> pts;
      pts.reserve(pts_cam.size());
      for (const auto& p : pts_cam) pts.push_back(table.R_camera_table.transpose() * (p - table.origin));
      json jo;
      jo["object"] = id;
      jo["labels"] = parts[id];
      jo["points"] = pts.size();
      slam::objects::FitObjectPointsOptions fo;
      fo.seed = slam::objects::isolation_seed(seed, id);
      const auto fit = slam::objects::fit_object_points(pts, flat, fo);
      const auto ref = slam::objects::tight_upright_box_to_table(pts, flat);
      jo["points_used"] = fit.points_used;
      std::string labels;
      for (size_t k = 0; k < parts[id].size(); ++k) labels += (k ? "," : "") + std::to_string(parts[id][k]);
      if (ref) {
        jo["reference"] = {{"centre_table", vec(ref->centre)}, {"yaw_deg", yaw_deg(ref->R_world_object)},
                           {"size_m", vec(2.0 * ref->half_extents)}};
      }
      if (fit.status != slam::objects::Status::ok) {
        jo["status"] = fit.why;
        jo["shape"] = nullptr;
        jo["iou3d"] = nullptr;
        spdlog::warn("{} object {}: not fitted: {}", cname, id, fit.why);
        md << "| " << cname << " | " << id << " | " << labels << " | " << pts.size() << " | not fitted: " << fit.why
           << " | | | |\n";
        jobjs.push_back(jo);
        continue;
      }
      const bool cyl = fit.shape == slam::ObjectShape::cylinder;
      const Eigen::Vector3d size = 2.0 * fit.box.half_extents;
      jo["status"] = "ok";
      jo["shape"] = slam::to_string(fit.shape);
      jo["geometric_choice"] = slam::to_string(fit.chosen);
      jo["circle_rms_m"] = fit.circle_rms;
      jo["rect_rms_m"] = fit.rect_rms;
      jo["centre_table"] = vec(fit.box.centre);
      jo["centre_camera"] = vec(table.R_camera_table * fit.box.centre + table.origin);
      jo["yaw_deg"] = cyl ? 0.0 : yaw_deg(fit.box.R_world_object);
      jo["size_m"] = vec(size);  // cuboid: x y z extents; cylinder: diameter, diameter, height
      if (cyl) {
        jo["radius_m"] = fit.box.half_extents.x();
        jo["height_m"] = size.z();
      }
      double iou = std::numeric_limits<double>::quiet_NaN();
      if (ref)
        iou = slam::eval::iou_3d(solid_of(fit.box, fit.shape, "fit"), solid_of(*ref, slam::ObjectShape::cuboid, "ref"));
      jo["iou3d"] = std::isfinite(iou) ? json(iou) : json(nullptr);
      if (std::isfinite(iou)) {
        iou_sum += iou;
        ++iou_n;
        auto& s = by_shape[slam::to_string(fit.shape)];
        s.first += iou;
        ++s.second;
      }
      char ious[32];
      std::snprintf(ious, sizeof ious, "%.3f", iou);
      md << "| " << cname << " | " << id << " | " << labels << " | " << pts.size() << " | " << slam::to_string(fit.shape)
         << " | " << cm(size) << " | " << (ref ? cm(2.0 * ref->half_extents) : std::string("-")) << " | " << ious
         << " |\n";
      spdlog::info("{} object {} ({} points): {} {} cm, IoU {:.3f}", cname, id, pts.size(), slam::to_string(fit.shape),
                   cm(size), iou);
      jobjs.push_back(jo);
    }
    jc["objects"] = jobjs;
    jclouds.push_back(jc);
  }
  const double mean = iou_n ? iou_sum / iou_n : std::numeric_limits<double>::quiet_NaN();
  json summary = {{"clouds", clouds.size()}, {"objects", objects_total}, {"fitted", iou_n},
                  {"mean_iou3d", iou_n ? json(mean) : json(nullptr)}};
  for (const auto& [shape, s] : by_shape) {
    summary["mean_iou3d_" + shape] = s.first / s.second;
    summary[shape + "s"] = s.second;
  }
  json j = {{"reference", kReference},
            {"label_scheme", scheme.raw ? "raw: every label > 0 is an object, the plane from every finite point"
                                        : "mOSD: 0 invalid, 1-9 table, 10k..10k+9 parts of object k"},
            {"frame", "table frame: z = the table normal (towards the camera), the plane at z = 0; x = the camera x "
                      "axis projected onto the plane"},
            {"clouds", jclouds},
            {"summary", summary}};
  char line[160];
  std::snprintf(line, sizeof line, "\nMean 3D IoU: %.3f over %d of %d objects", mean, iou_n, objects_total);
  md << line;
  for (const auto& [shape, s] : by_shape) {
    std::snprintf(line, sizeof line, "; %ss %.3f (%d)", shape.c_str(), s.first / s.second, s.second);
    md << line;
  }
  md << ".\n";
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  try {
    std::filesystem::create_directories(o.out);
    slam::io::write_file_atomic(o.out / "fit.json", j.dump(2) + "\n");
    slam::io::write_file_atomic(o.out / "fit.md", md.str());
    RunInfo info;
    info.command = "fit-clouds";
    info.seed = std::to_string(seed);
    info.wall_s = total_s;
    info.timings_s = {{"read", read_s}, {"fit", total_s - read_s}};
    write_run_info(o.out, info);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap fit-clouds: %s\n", e.what());
    return kExitFailure;
  }
  std::printf("%d of %d objects fitted in %zu clouds: mean 3D IoU %.3f\n", iou_n, objects_total, clouds.size(), mean);
  std::printf("wrote %s/{fit.json, fit.md, run.json}\n", shown_path(o.out).c_str());
  return iou_n > 0 ? kExitOk : kExitFailure;
}

}  // namespace activemap::app
