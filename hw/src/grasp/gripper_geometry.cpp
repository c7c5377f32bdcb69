#include "activemap/hw/grasp/gripper_geometry.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "activemap/hw/arm/stl_mesh.hpp"

namespace activemap::hw::grasp {
using namespace arm;
namespace {

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool empty() const { return !(lo.x() <= hi.x()); }
};

// Bounding box, in the ee frame, of every collision mesh of link `i` at joints q; with
// face_depth > 0, of the vertices within face_depth of the box's +z face (a second pass).
Box link_box_in_ee(const ArmModel& model, size_t i, const std::vector<slam::Isometry3>& T_base_links,
                   const slam::Isometry3& T_ee_base, double face_depth = 0.0, double face_z = 0.0) {
  Box box;
  const LinkInfo& link = model.links()[i];
  for (const auto& c : link.collisions) {
    if (c.kind != CollisionGeometry::Kind::kMesh) continue;
    const TriangleMesh mesh = load_stl(c.mesh, c.mesh_scale);
    const slam::Isometry3 T = T_ee_base * T_base_links[i] * c.T_link_geometry;
    for (const auto& v : mesh.vertices) {
      const Eigen::Vector3d p = T * v;
      if (face_depth <= 0.0 || p.z() >= face_z - face_depth) box.add(p);
    }
  }
  return box;
}

}  // namespace

GripperGeometry gripper_geometry(const ArmModel& model) {
  const JointVector q = model.home();
  const auto T_base_links = model.T_base_links(q);
  const slam::Isometry3 T_ee_base = model.T_base_ee(q).inverse();
  std::vector<Box> tips;
  Box palm, palm_face;
  for (size_t i = 0; i < model.links().size(); ++i) {
    const LinkInfo& link = model.links()[i];
    if (link.name.find("finger_tip") != std::string::npos) {
      tips.push_back(link_box_in_ee(model, i, T_base_links, T_ee_base));
      continue;
    }
    const bool hand_mesh = std::any_of(link.collisions.begin(), link.collisions.end(), [](const CollisionGeometry& c) {
      return c.kind == CollisionGeometry::Kind::kMesh && c.mesh.stem().string().find("hand") != std::string::npos;
    });
    if (hand_mesh) {
      palm = link_box_in_ee(model, i, T_base_links, T_ee_base);
      palm_face = link_box_in_ee(model, i, T_base_links, T_ee_base, 0.01, palm.hi.z());
    }
  }
  if (tips.size() != 2 || tips[0].empty() || tips[1].empty())
    throw ArmError("gripper: the URDF needs exactly two finger-tip links with meshes (found " +
                   std::to_string(tips.size()) + ")");
  if (palm.empty()) throw ArmError("gripper: no hand link with a 'hand' mesh in the URDF");
  if (tips[0].lo.x() < tips[1].lo.x()) std::swap(tips[0], tips[1]);  // tips[0] on ee +x
  GripperGeometry g;
  g.max_opening_m = tips[0].lo.x() - tips[1].hi.x();
  if (!(g.max_opening_m > 0.0)) throw ArmError("gripper: the finger tips overlap along the closing axis");
  g.pad_thickness_m = 0.5 * ((tips[0].hi.x() - tips[0].lo.x()) + (tips[1].hi.x() - tips[1].lo.x()));
  // The distal link is curved: its box is thick. The pad that touches an object is its
  // inner face; keep a thin slab of it (at most 1.5 cm) as the pad.
  g.pad_thickness_m = std::min(g.pad_thickness_m, 0.015);
  g.pad_width_m = std::max(tips[0].hi.y() - tips[0].lo.y(), tips[1].hi.y() - tips[1].lo.y());
  g.pad_centre_y_m = 0.25 * (tips[0].hi.y() + tips[0].lo.y() + tips[1].hi.y() + tips[1].lo.y());
  g.pad_front_z_m = std::max(tips[0].hi.z(), tips[1].hi.z());
  g.pad_length_m = g.pad_front_z_m - std::min(tips[0].lo.z(), tips[1].lo.z());
  g.palm_min = palm.lo;
  g.palm_max = palm.hi;
  g.palm_face_min = palm_face.lo;
  g.palm_face_max = palm_face.hi;
  return g;
}

arm::ArmModel preshaped_model(const arm::ArmModel& model, double finger_q) {
  ArmDescription d = model.description();
  // Proximal finger links: T_segment_finger(q) = T_segment_finger(0) * Rz(q); the links below
  // them (the distal tips) move with them: T_segment_tip(q) = T_segment_finger(q) *
  // T_segment_finger(0)^-1 * T_segment_tip(0).
  const std::vector<LinkInfo> frozen = d.links;
  for (auto& link : d.links) {
    if (link.in_chain || link.name.find("finger") == std::string::npos) continue;
    const bool tip = link.name.find("finger_tip") != std::string::npos;
    std::string proximal = link.name;
    if (tip) proximal.replace(proximal.find("finger_tip"), 10, "finger");
    const auto it = std::find_if(frozen.begin(), frozen.end(), [&](const LinkInfo& l) { return l.name == proximal; });
    if (it == frozen.end()) throw ArmError("gripper: no proximal finger link '" + proximal + "'");
    const slam::Isometry3 T0 = it->T_segment_link;
    const slam::Isometry3 Tq = T0 * Eigen::AngleAxisd(finger_q, Eigen::Vector3d::UnitZ());
    link.T_segment_link = Tq * T0.inverse() * link.T_segment_link;
  }
  ArmModelOptions o;
  o.base_link = d.base_link;
  o.tip_link = d.tip_link;
  o.T_world_base = model.T_world_base();
  o.T_ee_camera = model.T_ee_camera();
  o.home = model.home();
  return ArmModel(std::move(d), o);
}

double finger_joint_for_opening(const arm::ArmModel& model, double opening_m) {
  auto opening_at = [&](double q) { return gripper_geometry(preshaped_model(model, q)).max_opening_m; };
  if (opening_m >= opening_at(0.0)) return 0.0;
  double lo = 0.0, hi = 1.2;  // opening(lo) >= opening_m
  if (opening_at(hi) >= opening_m) return hi;
  for (int i = 0; i < 12; ++i) {  // 0.3 mrad
    const double mid = 0.5 * (lo + hi);
    (opening_at(mid) >= opening_m ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace activemap::hw::grasp
