#include "activemap/hw/arm/urdf_chain_builder.hpp"

#include "activemap/slam/io/input_limits.hpp"
#include "activemap/slam/io/regular_file.hpp"

#include <algorithm>
#include <cmath>
#include <console_bridge/console.h>
#include <functional>
#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>
#include <set>
#include <sstream>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

namespace activemap::hw::arm {
namespace fs = std::filesystem;

namespace {

// Collects urdfdom's console_bridge messages so that parse errors reach the ArmError.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

slam::Isometry3 to_eigen(const urdf::Pose& p) {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

Eigen::Vector3d to_eigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// T_parent_child of a joint outside the chain, frozen at value 0 clamped into its limits.
slam::Isometry3 frozen_joint_transform(const urdf::Joint& j) {
  slam::Isometry3 T = to_eigen(j.parent_to_joint_origin_transform);
  double value = 0.0;
  if (j.limits && (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::PRISMATIC))
    value = std::clamp(0.0, j.limits->lower, j.limits->upper);
  const Eigen::Vector3d axis = to_eigen(j.axis);
  if (value != 0.0 && axis.norm() > 0.0) {
    if (j.type == urdf::Joint::PRISMATIC) {
      T.translate(value * axis.normalized());
    } else if (j.type == urdf::Joint::REVOLUTE) {
      T.rotate(Eigen::AngleAxisd(value, axis.normalized()));
    }
  }
  return T;
}

std::vector<CollisionGeometry> collisions_of(const urdf::Link& link, const fs::path& urdf_dir) {
  std::vector<CollisionGeometry> out;
  for (const auto& c : link.collision_array) {
    if (!c || !c->geometry) continue;
    CollisionGeometry g;
    g.T_link_geometry = to_eigen(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*c->geometry);
        g.kind = CollisionGeometry::Kind::kMesh;
        g.mesh = resolve_urdf_mesh(m.filename, urdf_dir);
        if (g.mesh.empty())
          throw ArmError("link '" + link.name + "': collision mesh '" + m.filename +
                         "' has no STL of the same base name near " + urdf_dir.string() +
                         " (looked in ../meshes, meshes/, the URDF folder)");
        g.mesh_scale = to_eigen(m.scale);
        break;
      }
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        g.kind = CollisionGeometry::Kind::kBox;
        g.box_size = to_eigen(b.dim);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        g.kind = CollisionGeometry::Kind::kCylinder;
        g.radius = cy.radius;
        g.length = cy.length;
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(*c->geometry);
        g.kind = CollisionGeometry::Kind::kSphere;
        g.radius = s.radius;
        break;
      }
    }
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace

fs::path resolve_urdf_mesh(const std::string& uri, const fs::path& urdf_dir) {
  std::string rel = uri;
  bool from_package = false;
  if (rel.rfind("package://", 0) == 0) {
    rel = rel.substr(10);
    const auto slash = rel.find('/');  // drop the package name
    rel = slash == std::string::npos ? rel : rel.substr(slash + 1);
    from_package = true;
  } else if (rel.rfind("file://", 0) == 0) {
    rel = rel.substr(7);
  }
  const fs::path p(rel);
  const std::string stem = p.stem().string();
  std::vector<fs::path> dirs;
  if (p.is_absolute()) dirs.push_back(p.parent_path());
  if (from_package) dirs.push_back(urdf_dir.parent_path() / p.parent_path());  // pkg root = ../
  dirs.push_back(urdf_dir / p.parent_path());
  dirs.push_back(urdf_dir.parent_path() / "meshes");
  dirs.push_back(urdf_dir / "meshes");
  dirs.push_back(urdf_dir);
  std::error_code ec;
  for (const auto& d : dirs) {
    if (!fs::is_directory(d, ec)) continue;
    for (const char* ext : {".STL", ".stl", ".Stl"}) {
      const fs::path candidate = d / (stem + ext);
      if (fs::is_regular_file(candidate, ec)) return fs::weakly_canonical(candidate, ec);
    }
    // Case-insensitive fallback over the folder.
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (lower(e.path().filename().string()) == lower(stem + ".stl")) return e.path();
    }
  }
  return {};
}

ArmDescription build_arm_description(const fs::path& urdf_file, const std::string& base_link,
                                     const std::string& tip_link) {
  std::error_code ec;
  if (urdf_file.empty()) throw ArmError("no URDF file given");
  if (!fs::exists(urdf_file, ec)) throw ArmError("URDF file not found: " + urdf_file.string());
  std::string xml;
  try {
    xml = slam::io::read_regular_file(urdf_file, slam::io::kMaxTextFileBytes, "a URDF file");
  } catch (const slam::io::FileInputError& e) {
    throw ArmError(std::string("URDF ") + e.what());
  }

  urdf::ModelInterfaceSharedPtr model;
  {
    CapturingOutput capture;
    console_bridge::useOutputHandler(&capture);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {  // urdfdom throws on some malformed numbers
      console_bridge::restorePreviousOutputHandler();
      throw ArmError("cannot parse URDF " + urdf_file.string() + ": " + e.what());
    }
    console_bridge::restorePreviousOutputHandler();
    if (!model)
      throw ArmError("cannot parse URDF " + urdf_file.string() +
                     (capture.text().empty() ? std::string() : ": " + capture.text()));
  }

  ArmDescription d;
  d.urdf = fs::weakly_canonical(urdf_file, ec);
  d.robot_name = model->getName();
  const auto root = model->getRoot();
  if (!root) throw ArmError("URDF " + urdf_file.string() + " has no root link");
  d.base_link = base_link.empty() ? root->name : base_link;
  d.tip_link = tip_link;
  const auto base = model->getLink(d.base_link);
  if (!base) throw ArmError("URDF " + urdf_file.string() + ": no link named '" + d.base_link + "'");
  const auto tip = model->getLink(tip_link);
  if (!tip) throw ArmError("URDF " + urdf_file.string() + ": no link named '" + tip_link + "'");

  // Walk up from the tip to the base, then build the chain root to tip.
  std::vector<urdf::LinkConstSharedPtr> path;  // tip ... first link below base
  for (urdf::LinkConstSharedPtr l = tip; l && l->name != d.base_link; l = l->getParent()) {
    if (!l->parent_joint || !l->getParent())
      throw ArmError("URDF " + urdf_file.string() + ": link '" + tip_link + "' is not below '" +
                     d.base_link + "'");
    path.push_back(l);
  }
  std::reverse(path.begin(), path.end());

  const fs::path urdf_dir = d.urdf.parent_path();
  LinkInfo base_info;
  base_info.name = d.base_link;
  base_info.segment = -1;
  base_info.collisions = collisions_of(*base, urdf_dir);
  d.links.push_back(std::move(base_info));

  int moving = 0;
  for (const auto& l : path) {
    const urdf::Joint& j = *l->parent_joint;
    const KDL::Frame F_parent_joint = to_kdl(j.parent_to_joint_origin_transform);
    switch (j.type) {
      case urdf::Joint::FIXED:
        d.chain.addSegment(KDL::Segment(l->name, KDL::Joint(j.name, KDL::Joint::Fixed), F_parent_joint));
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS: {
        const KDL::Vector axis_joint(j.axis.x, j.axis.y, j.axis.z);
        if (axis_joint.Norm() < 1e-9)
          throw ArmError("joint '" + j.name + "' has a zero axis");
        const KDL::Vector axis_parent = F_parent_joint.M * axis_joint;
        d.chain.addSegment(KDL::Segment(
            l->name, KDL::Joint(j.name, F_parent_joint.p, axis_parent, KDL::Joint::RotAxis), F_parent_joint));
        JointInfo info;
        info.name = j.name;
        info.type = j.type == urdf::Joint::CONTINUOUS ? JointType::kContinuous : JointType::kRevolute;
        if (j.limits) {
          info.lower = j.limits->lower;
          info.upper = j.limits->upper;
          if (j.limits->velocity > 0.0) info.velocity_limit = j.limits->velocity;
        }
        if (info.type == JointType::kRevolute && !(info.upper > info.lower))
          throw ArmError("revolute joint '" + j.name + "' has no valid <limit lower upper>");
        d.joints.push_back(info);
        ++moving;
        break;
      }
      default:
        throw ArmError("joint '" + j.name + "' on the chain " + d.base_link + " -> " + tip_link +
                       " is neither revolute, continuous nor fixed (unsupported)");
    }
    LinkInfo li;
    li.name = l->name;
    li.segment = static_cast<int>(d.chain.getNrOfSegments()) - 1;
    li.moving_joints_before = moving;
    li.collisions = collisions_of(*l, urdf_dir);
    d.links.push_back(std::move(li));
  }
  if (d.joints.empty())
    throw ArmError("chain " + d.base_link + " -> " + tip_link + " has no actuated joint");

  // Links hanging off the chain (not on the path): attach them, frozen, to their chain link.
  std::set<std::string> on_chain;
  for (const auto& li : d.links) on_chain.insert(li.name);
  const size_t n_chain_links = d.links.size();
  for (size_t i = 0; i < n_chain_links; ++i) {
    const LinkInfo anchor = d.links[i];
    const auto link = model->getLink(anchor.name);
    std::function<void(const urdf::Link&, const slam::Isometry3&)> attach =
        [&](const urdf::Link& parent, const slam::Isometry3& T_anchor_parent) {
          for (const auto& child : parent.child_links) {
            if (!child || on_chain.count(child->name)) continue;
            const slam::Isometry3 T_anchor_child = T_anchor_parent * frozen_joint_transform(*child->parent_joint);
            LinkInfo li;
            li.name = child->name;
            li.segment = anchor.segment;
            li.T_segment_link = T_anchor_child;
            li.moving_joints_before = anchor.moving_joints_before;
            li.in_chain = false;
            li.collisions = collisions_of(*child, urdf_dir);
            d.links.push_back(std::move(li));
            attach(*child, T_anchor_child);
          }
        };
    attach(*link, slam::Isometry3::Identity());
  }
  return d;
}

}  // namespace activemap::hw::arm
