#include "activemap/hw/sim/ground_truth.hpp"

#include <nlohmann/json.hpp>
#include <numbers>

#include "activemap/hw/sim/sim_detector.hpp"

namespace activemap::hw::sim {

namespace {
nlohmann::json pose_json(const slam::Isometry3& T) {
  const Eigen::Quaterniond q(T.linear());
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.push_back(T.matrix()(r, c));
  const Eigen::Vector3d rpy = slam::rpy_from_rotation(T.linear());
  return {{"position", {T.translation().x(), T.translation().y(), T.translation().z()}},
          {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}},
          {"rpy_rad", {rpy.x(), rpy.y(), rpy.z()}},
          {"matrix_row_major", m}};
}
}  // namespace

std::string ground_truth_json(const Scene& scene, const SimFrame& frame) {
  nlohmann::json j;
  j["frame"] = "world = arm base frame, z up, metres";
  j["scene"] = scene.file.string();
  j["timestamp"] = frame.timestamp;
  j["index"] = frame.index;
  j["camera"] = {{"T_world_camera", pose_json(frame.T_world_camera)},
                 {"axes", "OpenCV: x right, y down, z forward"},
                 {"width", frame.K.width},
                 {"height", frame.K.height},
                 {"fx", frame.K.fx},
                 {"fy", frame.K.fy},
                 {"cx", frame.K.cx},
                 {"cy", frame.K.cy}};
  j["desk"] = {{"centre", {scene.desk.centre.x(), scene.desk.centre.y()}},
               {"size", {scene.desk.size.x(), scene.desk.size.y()}},
               {"surface_z", scene.desk.height},
               {"instance_id", kDeskInstanceId}};
  std::vector<int> pixels(scene.objects.size() + 1, 0);
  for (const auto& s : id_statistics(frame.ids))
    if (s.id < pixels.size()) pixels[s.id] = s.pixels;
  nlohmann::json objs = nlohmann::json::array();
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const slam::Isometry3 T = scene.T_world_object(i);
    objs.push_back({{"instance_id", i + 1},
                    {"name", o.name},
                    {"class", o.class_name},
                    {"shape", shape_name(o.shape)},
                    {"centre", {T.translation().x(), T.translation().y(), T.translation().z()}},
                    {"yaw_rad", o.yaw},
                    {"yaw_deg", o.yaw * 180.0 / std::numbers::pi},
                    {"quaternion_xyzw", {Eigen::Quaterniond(T.linear()).x(), Eigen::Quaterniond(T.linear()).y(),
                                         Eigen::Quaterniond(T.linear()).z(), Eigen::Quaterniond(T.linear()).w()}},
                    {"size", {o.size.x(), o.size.y(), o.size.z()}},
                    {"half_extents", {0.5 * o.size.x(), 0.5 * o.size.y(), 0.5 * o.size.z()}},
                    {"mass_kg", o.mass},
                    {"mesh", o.mesh.string()},
                    {"visible_pixels", pixels[i + 1]}});
  }
  j["objects"] = objs;
  return j.dump(2) + "\n";
}

std::vector<slam::eval::ObjectSolid> truth_solids(const Scene& scene) {
  std::vector<slam::eval::ObjectSolid> out;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    const Eigen::Vector3d c = scene.T_world_object(i).translation();
    if (o.shape == Shape::kCylinder)
      out.push_back(slam::eval::ObjectSolid::cylinder(o.name, o.class_name, c, 0.5 * o.size.x(), 0.5 * o.size.z()));
    else
      out.push_back(slam::eval::ObjectSolid::cuboid(o.name, o.class_name, c, o.yaw, o.half_extents()));
  }
  return out;
}

}  // namespace activemap::hw::sim
