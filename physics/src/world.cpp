// physics::World on Bullet (btDiscreteDynamicsWorld): docs/physics.md.
#include "activemap/physics/world.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include "bullet_eigen.hpp"
#include "map_object_shape.hpp"
#include "rigid_pose.hpp"
#include "virtual_shape.hpp"

namespace activemap::physics {
namespace {

enum class BodyKind { desk, map_object, dynamic, kinematic };

struct Body {
  BodyKind kind = BodyKind::dynamic;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btRigidBody> rigid;
  Eigen::Isometry3d T_com_model = Eigen::Isometry3d::Identity();  // Bullet's frame -> model
  double volume_m3 = 0.0;
  double mass_kg = 0.0;                                      // density x volume
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();         // principal, kg m^2
  btTransform previous = btTransform::getIdentity();         // T_world_com one step ago
  std::optional<Eigen::Isometry3d> drive_target;              // kinematic: T_world_model to reach next step()
  slam::MapObject map_object;                                // map bodies: what they were built from
  slam::TablePlane table;                                    // the desk: its plane
};

std::string id_text(BodyId id) {
  if (id == kDeskId) return "the desk";
  if (is_map_body(id)) return "map object " + std::to_string(id - kMapIdBase);
  return "body " + std::to_string(id);
}

bool same_solid(const slam::MapObject& a, const slam::MapObject& b) {
  return a.shape == b.shape && a.centre == b.centre && a.rpy == b.rpy && a.half_extents == b.half_extents;
}

slam::TablePlane checked_table(const slam::TablePlane& t) {
  const double n = t.normal.norm();
  if (!t.normal.allFinite() || !std::isfinite(t.d) || !(n > 1e-9))
    throw std::invalid_argument("physics::World: the desk plane has a non-finite or zero normal / offset");
  slam::TablePlane out;
  out.normal = t.normal / n;
  out.d = t.d / n;
  return out;
}

void check_config(const WorldConfig& c) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("physics::WorldConfig: ") + what);
  };
  require(std::isfinite(c.gravity_mps2), "gravity_mps2 must be finite");
  require(c.up_world.allFinite() && c.up_world.norm() > 1e-9, "up_world must be finite and non-zero");
  require(std::isfinite(c.fixed_step_s) && c.fixed_step_s > 0.0, "fixed_step_s must be > 0");
  require(c.max_substeps >= 1, "max_substeps must be >= 1");
  require(std::isfinite(c.desk_friction) && c.desk_friction >= 0.0, "desk_friction must be >= 0");
  require(std::isfinite(c.object_friction) && c.object_friction >= 0.0, "object_friction must be >= 0");
  require(std::isfinite(c.restitution) && c.restitution >= 0.0 && c.restitution <= 1.0,
          "restitution must be in [0, 1]");
  require(std::isfinite(c.collision_margin_m) && c.collision_margin_m >= 0.0, "collision_margin_m must be >= 0");
  require(std::isfinite(c.fall_depth_m) && c.fall_depth_m > 0.0, "fall_depth_m must be > 0");
  require(std::isfinite(c.contact_report_distance_m), "contact_report_distance_m must be finite");
}

}  // namespace

struct World::Impl {
  WorldConfig config;
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::map<BodyId, Body> bodies;
  BodyId next_virtual_id = 1;
  double accumulator_s = 0.0;
  long steps = 0;
  std::function<void(const Contact&)> contact_callback;
  double max_penetration_m = 0.0;
  std::vector<BodyId> fallen;
  std::set<std::pair<BodyId, BodyId>> touching;  // pairs in contact after the last internal step

  ~Impl() {
    for (auto& [id, body] : bodies) world.removeRigidBody(body.rigid.get());
  }

  // Bullet multiplies the two bodies' coefficients: with these per-body values a pair
  // desk-body gets desk_friction, a pair of bodies object_friction, every pair restitution.
  double body_friction() const { return std::sqrt(config.object_friction); }
  double desk_friction() const {
    const double f = body_friction();
    return f > 0.0 ? config.desk_friction / f : 0.0;
  }

  Body& get(BodyId id) {
    auto it = bodies.find(id);
    if (it == bodies.end()) throw std::out_of_range("physics::World: no " + id_text(id));
    return it->second;
  }
  const Body& get(BodyId id) const { return const_cast<Impl*>(this)->get(id); }
  Body& get_virtual(BodyId id) {
    Body& b = get(id);
    if (b.kind != BodyKind::dynamic && b.kind != BodyKind::kinematic)
      throw std::out_of_range("physics::World: " + id_text(id) + " is not a virtual body");
    return b;
  }

  void insert(BodyId id, Body&& body, double friction) {
    body.rigid->setUserIndex(id);
    body.rigid->setFriction(friction);
    body.rigid->setRestitution(std::sqrt(config.restitution));
    body.previous = body.rigid->getWorldTransform();
    world.addRigidBody(body.rigid.get());
    bodies[id] = std::move(body);
  }

  void erase(BodyId id) {
    auto it = bodies.find(id);
    if (it == bodies.end()) return;
    world.removeRigidBody(it->second.rigid.get());
    bodies.erase(it);
  }

  void wake_all() {
    for (auto& [id, body] : bodies)
      if (body.kind == BodyKind::dynamic) body.rigid->activate(true);
  }

  Body make_static(BodyKind kind, std::unique_ptr<btCollisionShape> shape, const btTransform& T_world_body) {
    Body body;
    body.kind = kind;
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
    info.m_startWorldTransform = T_world_body;
    body.rigid = std::make_unique<btRigidBody>(info);
    body.shapes.push_back(std::move(shape));
    return body;
  }

  void set_desk(const slam::TablePlane& table) {
    const slam::TablePlane t = checked_table(table);
    auto it = bodies.find(kDeskId);
    if (it != bodies.end() && it->second.table.normal == t.normal && it->second.table.d == t.d) return;
    erase(kDeskId);
    auto shape = std::make_unique<btStaticPlaneShape>(to_bt(t.normal), -t.d);
    Body body = make_static(BodyKind::desk, std::move(shape), btTransform::getIdentity());
    body.table = t;
    insert(kDeskId, std::move(body), desk_friction());
    wake_all();
  }

  // One kinematic body's motion over the internal steps of one step() call.
  struct Drive {
    BodyId id;
    Eigen::Isometry3d from, to;  // T_world_model
  };

  // Puts a driven body at fraction s of its way (s = 1: exactly the target). Bullet sets
  // a kinematic body's velocities in stepSimulation (btRigidBody::saveKinematicState)
  // from its interpolation transform (where it was) to its world transform (where it is
  // now), divided by the step: so the previous pose stays the interpolation transform.
  void place_driven(const Drive& d, double s) {
    auto it = bodies.find(d.id);
    if (it == bodies.end()) return;  // removed by a contact callback meanwhile
    Body& b = it->second;
    Eigen::Isometry3d T = d.to;
    if (s < 1.0) {
      T.linear() = Eigen::Quaterniond(d.from.linear())
                       .slerp(s, Eigen::Quaterniond(d.to.linear()))
                       .toRotationMatrix();
      T.translation() = (1.0 - s) * d.from.translation() + s * d.to.translation();
    }
    const btTransform t = to_bt(T * b.T_com_model.inverse());
    const btTransform was = b.rigid->getWorldTransform();
    const double h = config.fixed_step_s;
    b.rigid->setInterpolationWorldTransform(was);
    b.rigid->setWorldTransform(t);
    btVector3 v, w;
    btTransformUtil::calculateVelocity(was, t, h, v, w);
    b.rigid->setLinearVelocity(v);
    b.rigid->setAngularVelocity(w);
    world.updateSingleAabb(b.rigid.get());
  }

  void internal_step(const std::vector<Drive>& drives = {}, double s = 1.0) {
    const double h = config.fixed_step_s;
    for (auto& [id, body] : bodies) body.previous = body.rigid->getWorldTransform();
    for (const Drive& d : drives) place_driven(d, s);
    world.stepSimulation(h, 0, h);  // exactly one step of h
    ++steps;
    report_contacts();
    remove_fallen();
  }

  void report_contacts() {
    std::set<std::pair<BodyId, BodyId>> now;
    std::vector<Contact> contacts;
    const int n = dispatcher.getNumManifolds();
    for (int i = 0; i < n; ++i) {
      const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
      const BodyId id0 = m->getBody0()->getUserIndex();
      const BodyId id1 = m->getBody1()->getUserIndex();
      for (int j = 0; j < m->getNumContacts(); ++j) {
        const btManifoldPoint& p = m->getContactPoint(j);
        const double distance = p.getDistance();
        max_penetration_m = std::max(max_penetration_m, -distance);
        // Touching, or a speculative point (still apart) the solver pushed on this step.
        if (!(distance < config.contact_report_distance_m) && !(p.getAppliedImpulse() > 0.0)) continue;
        // Bullet's normal on body 1 points from 1 towards 0; ours from a (lower id) to b.
        Contact c;
        const Eigen::Vector3d n1 = to_eigen(p.m_normalWorldOnB);
        if (id1 < id0) {
          c.a = id1, c.b = id0, c.normal_world = n1;
        } else {
          c.a = id0, c.b = id1, c.normal_world = -n1;
        }
        c.point_world = 0.5 * (to_eigen(p.getPositionWorldOnA()) + to_eigen(p.getPositionWorldOnB()));
        c.depth_m = std::max(0.0, -distance);
        c.impulse_Ns = p.getAppliedImpulse();
        const auto key = std::make_pair(c.a, c.b);
        c.is_new = !touching.count(key);
        now.insert(key);
        if (contact_callback) contacts.push_back(c);
      }
    }
    touching = std::move(now);
    // Called once Bullet's manifolds are no longer being read: the callback may remove
    // bodies (not step the world).
    for (const Contact& c : contacts) contact_callback(c);
  }

  void remove_fallen() {
    std::vector<BodyId> gone;
    const auto desk = bodies.find(kDeskId);
    for (const auto& [id, body] : bodies) {
      if (body.kind != BodyKind::dynamic) continue;
      const Eigen::Vector3d com = to_eigen(body.rigid->getWorldTransform().getOrigin());
      const double height = desk != bodies.end() ? desk->second.table.height_at(com) : config.up_world.dot(com);
      if (height < -config.fall_depth_m) gone.push_back(id);
    }
    for (BodyId id : gone) {
      erase(id);
      fallen.push_back(id);
    }
  }
};

World::World(const WorldConfig& config) {
  check_config(config);
  impl_ = std::make_unique<Impl>();
  impl_->config = config;
  impl_->config.up_world.normalize();
  impl_->world.setGravity(to_bt(-config.gravity_mps2 * impl_->config.up_world));
  // Contact points are kept from gContactBreakingThreshold (2 cm) apart, not from a
  // fraction of each shape's size: Bullet's solver treats points at a positive distance
  // as speculative (the bodies may close the gap in one step, no more), so a box hitting
  // the desk at 2 m/s (8 mm per 1/240 s step) stops at the surface instead of sinking in.
  // Several contact points per pair and step (perturbed orientations), not one: a box
  // landing on an edge or tumbling gets its next corner caught before it sinks in.
  impl_->collision_config.setConvexConvexMultipointIterations(3, 3);
  impl_->collision_config.setPlaneConvexMultipointIterations(3, 3);
  impl_->dispatcher.setDispatcherFlags(impl_->dispatcher.getDispatcherFlags() &
                                       ~btCollisionDispatcher::CD_USE_RELATIVE_CONTACT_BREAKING_THRESHOLD);
}

World::~World() = default;

void World::set_desk(const slam::TablePlane& table) { impl_->set_desk(table); }

void World::sync_map(const slam::ObjectMap& map) {
  Impl& w = *impl_;
  // Check everything (and build the new shapes) before touching the world.
  checked_table(map.table);
  std::set<BodyId> wanted;
  std::vector<std::pair<const slam::MapObject*, std::unique_ptr<btCollisionShape>>> changed;
  for (const auto& o : map.objects) {
    if (o.id < 0 || o.id >= kMapIdBase)
      throw std::invalid_argument("physics::World::sync_map: map object id " + std::to_string(o.id) +
                                  " outside [0, " + std::to_string(kMapIdBase) + ")");
    const BodyId id = map_body_id(o.id);
    if (!wanted.insert(id).second)
      throw std::invalid_argument("physics::World::sync_map: map object id " + std::to_string(o.id) + " twice");
    auto shape = map_object_shape(o, w.config.collision_margin_m);
    auto it = w.bodies.find(id);
    if (it != w.bodies.end() && same_solid(it->second.map_object, o)) continue;
    changed.emplace_back(&o, std::move(shape));
  }
  w.set_desk(map.table);
  bool any = !changed.empty();
  std::vector<BodyId> stale;
  for (const auto& [id, body] : w.bodies)
    if (body.kind == BodyKind::map_object && !wanted.count(id)) stale.push_back(id);
  for (BodyId id : stale) w.erase(id);
  any = any || !stale.empty();
  for (auto& [o, shape] : changed) {
    const BodyId id = map_body_id(o->id);
    w.erase(id);
    Body body = w.make_static(BodyKind::map_object, std::move(shape), to_bt(o->T_world_object()));
    body.map_object = *o;
    body.volume_m3 = o->volume();
    w.insert(id, std::move(body), w.body_friction());
  }
  if (any) w.wake_all();
}

BodyId World::add_virtual_body(const VirtualBodyShape& shape, double density_kgpm3,
                               const Eigen::Isometry3d& T_world_body, bool kinematic) {
  Impl& w = *impl_;
  if (!is_rigid_pose(T_world_body))
    throw std::invalid_argument("physics::World::add_virtual_body: the pose is not a finite rigid transform");
  if (!std::isfinite(density_kgpm3) || !(density_kgpm3 > 0.0))
    throw std::invalid_argument("physics::World::add_virtual_body: density must be > 0 kg/m^3");
  BuiltShape built = build_virtual_shape(shape, w.config.collision_margin_m);
  Body body;
  body.kind = kinematic ? BodyKind::kinematic : BodyKind::dynamic;
  body.T_com_model = built.T_model_com.inverse();
  body.volume_m3 = built.volume_m3;
  body.mass_kg = density_kgpm3 * built.volume_m3;
  body.inertia = density_kgpm3 * built.principal_moments;
  const double mass = kinematic ? 0.0 : body.mass_kg;
  const btVector3 inertia = kinematic ? btVector3(0, 0, 0) : to_bt(body.inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, built.root(), inertia);
  info.m_startWorldTransform = to_bt(T_world_body * built.T_model_com);
  body.rigid = std::make_unique<btRigidBody>(info);
  if (kinematic) {
    body.rigid->setCollisionFlags(body.rigid->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    body.rigid->setActivationState(DISABLE_DEACTIVATION);
  } else if (built.inner_radius_m > 0.0) {
    // Swept-sphere CCD when a step moves the body by more than its inner radius.
    body.rigid->setCcdMotionThreshold(built.inner_radius_m);
    body.rigid->setCcdSweptSphereRadius(0.8 * built.inner_radius_m);
  }
  body.shapes = std::move(built.parts);
  const BodyId id = w.next_virtual_id++;
  w.insert(id, std::move(body), w.body_friction());
  return id;
}

void World::remove_body(BodyId id) {
  impl_->get_virtual(id);
  impl_->erase(id);
  impl_->wake_all();
}

void World::set_body_pose(BodyId id, const Eigen::Isometry3d& T_world_body) {
  Body& b = impl_->get_virtual(id);
  if (!is_rigid_pose(T_world_body))
    throw std::invalid_argument("physics::World::set_body_pose: the pose is not a finite rigid transform");
  const btTransform t = to_bt(T_world_body * b.T_com_model.inverse());
  b.rigid->setWorldTransform(t);
  b.rigid->setInterpolationWorldTransform(t);
  b.rigid->setLinearVelocity(btVector3(0, 0, 0));
  b.rigid->setAngularVelocity(btVector3(0, 0, 0));
  b.rigid->setInterpolationLinearVelocity(btVector3(0, 0, 0));
  b.rigid->setInterpolationAngularVelocity(btVector3(0, 0, 0));
  b.previous = t;
  b.drive_target.reset();
  impl_->world.updateSingleAabb(b.rigid.get());
  impl_->wake_all();
}

void World::drive_kinematic(BodyId id, const Eigen::Isometry3d& T_world_body_target) {
  Body& b = impl_->get(id);
  if (b.kind != BodyKind::kinematic)
    throw std::invalid_argument("physics::World::drive_kinematic: " + id_text(id) + " is not a kinematic body");
  if (!is_rigid_pose(T_world_body_target))
    throw std::invalid_argument("physics::World::drive_kinematic: the target is not a finite rigid transform");
  b.drive_target = T_world_body_target;
}

void World::push(BodyId id, const Eigen::Vector3d& delta_v_mps) {
  Body& b = impl_->get(id);
  if (b.kind != BodyKind::dynamic)
    throw std::invalid_argument("physics::World::push: " + id_text(id) + " is not a dynamic body");
  if (!delta_v_mps.allFinite()) throw std::invalid_argument("physics::World::push: the velocity change is not finite");
  b.rigid->activate(true);
  b.rigid->setLinearVelocity(b.rigid->getLinearVelocity() + btVector3(delta_v_mps.x(), delta_v_mps.y(), delta_v_mps.z()));
  impl_->wake_all();
}

bool World::has_body(BodyId id) const { return impl_->bodies.count(id) > 0; }

std::vector<BodyId> World::virtual_bodies() const {
  std::vector<BodyId> ids;
  for (const auto& [id, body] : impl_->bodies)
    if (body.kind == BodyKind::dynamic || body.kind == BodyKind::kinematic) ids.push_back(id);
  return ids;
}

void World::step(double dt_s) {
  Impl& w = *impl_;
  if (!std::isfinite(dt_s) || dt_s < 0.0)
    throw std::invalid_argument("physics::World::step: dt must be finite and >= 0, got " + std::to_string(dt_s));
  const double h = w.config.fixed_step_s;
  w.max_penetration_m = 0.0;
  w.fallen.clear();
  w.accumulator_s += dt_s;
  // The tiny tolerance keeps e.g. 4 x (1/240) from becoming 3 steps by rounding.
  long n = static_cast<long>(std::floor(w.accumulator_s / h + 1e-9));
  if (n > w.config.max_substeps) {
    n = w.config.max_substeps;
    w.accumulator_s = n * h;  // the rest is dropped: the world runs slower than the clock
  }
  // The kinematic targets given since the last step() that ran: taken now, so that a
  // target given by a contact callback during these steps waits for the next call.
  std::vector<Impl::Drive> drives;
  if (n > 0) {
    for (auto& [id, body] : w.bodies) {
      if (!body.drive_target) continue;
      drives.push_back({id, to_eigen(body.rigid->getWorldTransform()) * body.T_com_model, *body.drive_target});
      body.drive_target.reset();
    }
  }
  for (long i = 0; i < n; ++i) w.internal_step(drives, static_cast<double>(i + 1) / static_cast<double>(n));
  // Arrived: a kinematic body stands still until its next target (Bullet would keep the
  // last step's velocity, and the solver would push with it).
  for (const Impl::Drive& d : drives) {
    auto it = w.bodies.find(d.id);
    if (it == w.bodies.end()) continue;
    btRigidBody& r = *it->second.rigid;
    r.setInterpolationWorldTransform(r.getWorldTransform());
    r.setLinearVelocity(btVector3(0, 0, 0));
    r.setAngularVelocity(btVector3(0, 0, 0));
    r.setInterpolationLinearVelocity(btVector3(0, 0, 0));
    r.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  }
  w.accumulator_s = std::max(0.0, w.accumulator_s - n * h);
}

double World::time_s() const { return impl_->steps * impl_->config.fixed_step_s; }
long World::internal_steps() const { return impl_->steps; }

Eigen::Isometry3d World::T_world_body(BodyId id) const {
  const Body& b = impl_->get(id);
  if (b.kind != BodyKind::dynamic && b.kind != BodyKind::kinematic) return T_world_body_latest(id);
  const double alpha = std::clamp(impl_->accumulator_s / impl_->config.fixed_step_s, 0.0, 1.0);
  const Eigen::Isometry3d A = to_eigen(b.previous);
  const Eigen::Isometry3d B = to_eigen(b.rigid->getWorldTransform());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(A.linear()).slerp(alpha, Eigen::Quaterniond(B.linear())).toRotationMatrix();
  T.translation() = (1.0 - alpha) * A.translation() + alpha * B.translation();
  return T * b.T_com_model;
}

Eigen::Isometry3d World::T_world_body_latest(BodyId id) const {
  const Body& b = impl_->get(id);
  if (b.kind == BodyKind::desk) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b.table.normal).toRotationMatrix();
    T.translation() = -b.table.d * b.table.normal;
    return T;
  }
  return to_eigen(b.rigid->getWorldTransform()) * b.T_com_model;
}

Eigen::Vector3d World::linear_velocity(BodyId id) const {
  return to_eigen(impl_->get(id).rigid->getLinearVelocity());
}

Eigen::Vector3d World::angular_velocity(BodyId id) const {
  return to_eigen(impl_->get(id).rigid->getAngularVelocity());
}

Eigen::Vector3d World::centre_of_mass_world(BodyId id) const {
  const Body& b = impl_->get(id);
  if (b.kind == BodyKind::desk) return T_world_body_latest(id).translation();
  return to_eigen(b.rigid->getWorldTransform().getOrigin());
}

double World::mass_kg(BodyId id) const { return impl_->get(id).mass_kg; }
double World::volume_m3(BodyId id) const { return impl_->get(id).volume_m3; }

double World::kinetic_energy_J() const {
  double e = 0.0;
  for (const auto& [id, b] : impl_->bodies) {
    if (b.kind != BodyKind::dynamic) continue;
    const Eigen::Vector3d v = to_eigen(b.rigid->getLinearVelocity());
    const Eigen::Vector3d w = to_eigen(b.rigid->getAngularVelocity());
    const Eigen::Matrix3d R = to_eigen(b.rigid->getWorldTransform()).linear();
    const Eigen::Matrix3d I_world = R * b.inertia.asDiagonal() * R.transpose();
    e += 0.5 * b.mass_kg * v.squaredNorm() + 0.5 * w.dot(I_world * w);
  }
  return e;
}

double World::potential_energy_J() const {
  double e = 0.0;
  for (const auto& [id, b] : impl_->bodies)
    if (b.kind == BodyKind::dynamic)
      e += b.mass_kg * impl_->config.gravity_mps2 *
           impl_->config.up_world.dot(to_eigen(b.rigid->getWorldTransform().getOrigin()));
  return e;
}

void World::on_contact(std::function<void(const Contact&)> callback) {
  impl_->contact_callback = std::move(callback);
}

double World::max_penetration_m() const { return impl_->max_penetration_m; }
const std::vector<BodyId>& World::fallen_bodies() const { return impl_->fallen; }

}  // namespace activemap::physics
