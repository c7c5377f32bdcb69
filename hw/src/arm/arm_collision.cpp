#include "activemap/hw/arm/arm_collision.hpp"

#include <cstdlib>
#include <fcl/fcl.h>
#include <limits>
#include <map>

#include "activemap/hw/arm/stl_mesh.hpp"

namespace activemap::hw::arm {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

Geometry make_mesh(const TriangleMesh& mesh) {
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  bvh->addSubModel(points, triangles);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

bool collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionRequestd request(1, false);
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

std::vector<Eigen::Vector3d> box_corners(const Eigen::Vector3d& size) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 8; ++i)
    out.emplace_back((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(), (i & 4 ? 0.5 : -0.5) * size.z());
  return out;
}

}  // namespace

struct ArmCollision::Bodies {
  struct Body {
    std::string name;
    int link = -1;  // index into model.links(); -1: the camera (on the ee)
    int group = 0;  // actuated joints between the base and the body
    slam::Isometry3 T_link_geometry = slam::Isometry3::Identity();
    Geometry geometry;
    size_t triangles = 0;
    // For the desk test: the lowest point of a polyhedron is one of its vertices.
    std::vector<Eigen::Vector3d> vertices;  // mesh vertices / box corners (geometry frame)
    double radius = 0.0, half_length = 0.0;  // cylinder, sphere
    CollisionGeometry::Kind kind = CollisionGeometry::Kind::kMesh;
  };
  std::vector<Body> bodies;
  std::vector<std::pair<size_t, size_t>> self_pairs;
};

struct ArmCollision::World {
  std::vector<std::pair<std::string, fcl::CollisionObjectd>> obstacles;
};

ArmCollision::ArmCollision(const ArmModel& model, ArmCollisionOptions options)
    : model_(model), options_(options), bodies_(std::make_unique<Bodies>()), world_(std::make_unique<World>()) {
  struct CachedMesh {
    Geometry geometry;
    size_t triangles = 0;
    std::vector<Eigen::Vector3d> vertices;
  };
  std::map<std::string, CachedMesh> mesh_cache;  // file + scale -> geometry
  const auto& links = model_.links();
  for (size_t li = 0; li < links.size(); ++li) {
    for (const auto& c : links[li].collisions) {
      Bodies::Body b;
      b.name = links[li].name;
      b.link = static_cast<int>(li);
      b.group = links[li].moving_joints_before;
      b.T_link_geometry = c.T_link_geometry;
      switch (c.kind) {
        case CollisionGeometry::Kind::kMesh: {
          const std::string key = c.mesh.string() + "|" + std::to_string(c.mesh_scale.x()) + "," +
                                  std::to_string(c.mesh_scale.y()) + "," + std::to_string(c.mesh_scale.z());
          auto it = mesh_cache.find(key);
          if (it == mesh_cache.end()) {
            const TriangleMesh mesh =
                simplify_by_clustering(load_stl(c.mesh, c.mesh_scale), options_.mesh_cell_m);
            it = mesh_cache.emplace(key, CachedMesh{make_mesh(mesh), mesh.triangles.size(), mesh.vertices}).first;
          }
          b.geometry = it->second.geometry;
          b.triangles = it->second.triangles;
          b.vertices = it->second.vertices;
          break;
        }
        case CollisionGeometry::Kind::kBox:
          b.geometry = std::make_shared<fcl::Boxd>(c.box_size.x(), c.box_size.y(), c.box_size.z());
          b.vertices = box_corners(c.box_size);
          break;
        case CollisionGeometry::Kind::kCylinder:
          b.geometry = std::make_shared<fcl::Cylinderd>(c.radius, c.length);
          b.radius = c.radius;
          b.half_length = 0.5 * c.length;
          break;
        case CollisionGeometry::Kind::kSphere:
          b.geometry = std::make_shared<fcl::Sphered>(c.radius);
          b.radius = c.radius;
          break;
      }
      b.kind = c.kind;
      bodies_->bodies.push_back(std::move(b));
    }
  }
  if (options_.camera_body) {
    Bodies::Body b;
    b.name = "camera";
    b.link = -1;
    b.group = static_cast<int>(model_.dof());
    // The housing sits behind the optical centre (camera z < 0).
    b.T_link_geometry.translation() = Eigen::Vector3d(0.0, 0.0, -0.5 * options_.camera_body_size.z());
    b.geometry = std::make_shared<fcl::Boxd>(options_.camera_body_size.x(), options_.camera_body_size.y(),
                                             options_.camera_body_size.z());
    b.kind = CollisionGeometry::Kind::kBox;
    b.vertices = box_corners(options_.camera_body_size);
    bodies_->bodies.push_back(std::move(b));
  }
  for (size_t i = 0; i < bodies_->bodies.size(); ++i)
    for (size_t j = i + 1; j < bodies_->bodies.size(); ++j)
      if (std::abs(bodies_->bodies[i].group - bodies_->bodies[j].group) >= 2) bodies_->self_pairs.emplace_back(i, j);
  set_scene(CollisionScene{});
}

ArmCollision::~ArmCollision() = default;
ArmCollision::ArmCollision(ArmCollision&&) noexcept = default;

void ArmCollision::set_scene(const CollisionScene& scene) {
  scene_ = scene;
  world_->obstacles.clear();
  const double m = options_.obstacle_margin_m;
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& o = scene.obstacles[i];
    Geometry g;
    if (o.shape == Obstacle::Shape::kBox)
      g = std::make_shared<fcl::Boxd>(o.size.x() + 2 * m, o.size.y() + 2 * m, o.size.z() + 2 * m);
    else
      g = std::make_shared<fcl::Cylinderd>(0.5 * std::max(o.size.x(), o.size.y()) + m, o.size.z() + 2 * m);
    const std::string name = o.name.empty() ? "obstacle " + std::to_string(i) : o.name;
    world_->obstacles.emplace_back(name, fcl::CollisionObjectd(g, o.T_world_obstacle));
  }
}

CollisionReport ArmCollision::check(const JointVector& q) const {
  const std::vector<slam::Isometry3> T_base_links = model_.T_base_links(q);
  const slam::Isometry3 T_world_camera = model_.T_world_camera(q);
  std::vector<fcl::CollisionObjectd> objects;
  objects.reserve(bodies_->bodies.size());
  for (const auto& b : bodies_->bodies) {
    const slam::Isometry3 T_world_link =
        b.link < 0 ? T_world_camera : model_.T_world_base() * T_base_links[static_cast<size_t>(b.link)];
    objects.emplace_back(b.geometry, T_world_link * b.T_link_geometry);
  }
  CollisionReport report;
  auto hit = [&](size_t body, const std::string& other) {
    report.collides = true;
    report.first = bodies_->bodies[body].name;
    report.second = other;
    return report;
  };
  if (scene_.has_desk) {
    // The desk is a plane: a body hits it when its lowest point is below it (analytic;
    // FCL's mesh-halfspace traversal visits every triangle and costs ~20x more).
    const double desk_z = scene_.desk_height + options_.desk_margin_m;
    for (size_t i = 0; i < objects.size(); ++i) {
      const auto& b = bodies_->bodies[i];
      if (b.group == 0) continue;  // stands on the desk
      const fcl::Transform3d& T = objects[i].getTransform();
      const Eigen::RowVector3d r = T.linear().row(2);
      double lowest = std::numeric_limits<double>::infinity();
      if (b.kind == CollisionGeometry::Kind::kCylinder)
        lowest = T.translation().z() - b.half_length * std::abs(r.z()) -
                 b.radius * std::sqrt(std::max(0.0, 1.0 - r.z() * r.z()));
      else if (b.kind == CollisionGeometry::Kind::kSphere)
        lowest = T.translation().z() - b.radius;
      else
        for (const auto& v : b.vertices) lowest = std::min(lowest, r.dot(v));
      if (b.kind != CollisionGeometry::Kind::kCylinder && b.kind != CollisionGeometry::Kind::kSphere)
        lowest += T.translation().z();
      if (lowest < desk_z) return hit(i, "desk");
    }
  }
  for (const auto& [name, obstacle] : world_->obstacles)
    for (size_t i = 0; i < objects.size(); ++i)
      if (collide(objects[i], obstacle)) return hit(i, name);
  if (options_.self_collision)
    for (const auto& [i, j] : bodies_->self_pairs)
      if (collide(objects[i], objects[j])) return hit(i, bodies_->bodies[j].name);
  return report;
}

std::vector<std::string> ArmCollision::body_names() const {
  std::vector<std::string> out;
  for (const auto& b : bodies_->bodies) out.push_back(b.name);
  return out;
}

std::vector<std::pair<std::string, std::string>> ArmCollision::self_pairs() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [i, j] : bodies_->self_pairs) out.emplace_back(bodies_->bodies[i].name, bodies_->bodies[j].name);
  return out;
}

size_t ArmCollision::triangle_count() const {
  size_t n = 0;
  for (const auto& b : bodies_->bodies) n += b.triangles;
  return n;
}

}  // namespace activemap::hw::arm
