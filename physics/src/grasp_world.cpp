#include "activemap/physics/grasp_world.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "hollow_cup_shape.hpp"

namespace activemap::physics {
namespace {

constexpr int kObjectGroup = 1;
constexpr int kGripperGroup = 64;

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

btTransform bt(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(T.translation()));
}

Eigen::Isometry3d eig(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  T.translation() = eig(t.getOrigin());
  return T;
}

bool finite(const Eigen::Isometry3d& T) { return T.matrix().allFinite(); }

std::string cm(double m) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << 100.0 * m << " cm";
  return s.str();
}

}  // namespace

struct GraspWorld::Impl {
  GraspWorldOptions options;
  GripperBodies gripper;
  double desk_z = 0.0;
  double time_s = 0.0;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};

  struct Body {
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btDefaultMotionState> motion;
    std::unique_ptr<btRigidBody> body;
  };
  std::vector<std::unique_ptr<btCollisionShape>> palm_parts;  // children of a compound palm
  Body desk;
  std::vector<GraspObject> specs;
  std::vector<Body> objects;  // body null once removed
  Body palm, fingers[2];      // fingers[0] on ee +x, fingers[1] on ee -x
  std::unique_ptr<btSliderConstraint> sliders[2];
  Eigen::Vector3d palm_centre_ee{0, 0, 0};
  double open_gap = 0.0;
  double pad_front_z = 0.0;  // the pads' far end (ee z), may differ from gripper.pad_front_z_m
  Eigen::Isometry3d T_world_ee = Eigen::Isometry3d::Identity();

  ~Impl() {
    for (auto& s : sliders)
      if (s) world.removeConstraint(s.get());
    auto drop = [&](Body& b) {
      if (b.body) world.removeRigidBody(b.body.get());
    };
    for (auto& b : objects) drop(b);
    drop(palm);
    drop(fingers[0]);
    drop(fingers[1]);
    drop(desk);
  }

  Body make_body(std::unique_ptr<btCollisionShape> shape, double mass, const btTransform& T) {
    Body b;
    b.shape = std::move(shape);
    b.shape->setMargin(options.collision_margin_m);
    btVector3 inertia(0, 0, 0);
    if (mass > 0.0) b.shape->calculateLocalInertia(mass, inertia);
    b.motion = std::make_unique<btDefaultMotionState>(T);
    btRigidBody::btRigidBodyConstructionInfo info(mass, b.motion.get(), b.shape.get(), inertia);
    b.body = std::make_unique<btRigidBody>(info);
    return b;
  }

  // Pad centre of finger k (0: +x) in the ee frame at gap `gap`.
  Eigen::Vector3d pad_centre_ee(int k, double gap) const {
    const double s = k == 0 ? 1.0 : -1.0;
    return Eigen::Vector3d(s * (0.5 * gap + 0.5 * gripper.pad_thickness_m), gripper.pad_centre_y_m,
                           pad_front_z - 0.5 * gripper.pad_length_m);
  }

  Eigen::Isometry3d palm_body_pose(const Eigen::Isometry3d& T_ee) const {
    return T_ee * Eigen::Translation3d(palm_centre_ee);
  }

  void set_motor(double closing_sign) {  // +1 close, -1 open
    for (int k = 0; k < 2; ++k) {
      const double s = k == 0 ? 1.0 : -1.0;  // finger 0 closes towards -x
      sliders[k]->setPoweredLinMotor(true);
      sliders[k]->setMaxLinMotorForce(gripper.finger_force_n);
      sliders[k]->setTargetLinMotorVelocity(-s * closing_sign * gripper.finger_speed_mps);
    }
  }

  void step() {
    world.stepSimulation(options.time_step_s, 0);
    time_s += options.time_step_s;
  }

  void set_palm(const Eigen::Isometry3d& T_ee) {
    T_world_ee = T_ee;
    palm.motion->setWorldTransform(bt(palm_body_pose(T_ee)));
  }
};

GraspWorld::GraspWorld(double desk_z, const std::vector<GraspObject>& objects, const GripperBodies& g,
                       const Eigen::Isometry3d& T_world_ee, const GraspWorldOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  if (!std::isfinite(desk_z)) throw std::invalid_argument("grasp world: the desk height is not finite");
  if (!(g.max_opening_m > 0 && g.pad_thickness_m > 0 && g.pad_width_m > 0 && g.pad_length_m > 0 &&
        g.finger_force_n > 0 && g.finger_speed_mps > 0 && g.finger_mass_kg > 0 &&
        (g.palm_max - g.palm_min).minCoeff() > 0))
    throw std::invalid_argument("grasp world: the gripper's sizes, force, speed and mass must be positive");
  if (!finite(T_world_ee)) throw std::invalid_argument("grasp world: the gripper pose is not finite");
  if (!(options.time_step_s > 0)) throw std::invalid_argument("grasp world: the time step must be positive");
  for (const auto& o : objects) {
    if (!finite(o.T_world_object) || !o.size.allFinite() || o.size.minCoeff() <= 0.0 || !(o.mass_kg > 0.0) ||
        !(o.friction >= 0.0) || o.shape == slam::ObjectShape::unknown)
      throw std::invalid_argument("grasp world: object '" + o.name +
                                  "' needs a finite pose, sizes > 0, a mass > 0, friction >= 0 and a known shape");
  }
  w.options = options;
  w.gripper = g;
  w.desk_z = desk_z;
  w.world.setGravity(btVector3(0, 0, -options.gravity_mps2));
  w.world.getSolverInfo().m_numIterations = options.solver_iterations;
  // Two friction directions per contact: with one, an object squeezed between the pads
  // creeps down under its weight even far inside the friction cone (measured: a 0.5 kg box
  // at 20 N per finger slid 5 cm in a 2 s hold; with two it stays within 0.1 mm).
  w.world.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

  // The desk: a 4 m x 4 m slab, 10 cm thick, its top at desk_z.
  w.desk = w.make_body(std::make_unique<btBoxShape>(btVector3(2.0, 2.0, 0.05)), 0.0,
                       btTransform(btQuaternion::getIdentity(), btVector3(0, 0, desk_z - 0.05)));
  w.desk.body->setFriction(options.desk_friction);
  w.world.addRigidBody(w.desk.body.get(), kObjectGroup, btBroadphaseProxy::AllFilter);

  for (const auto& o : objects) {
    std::unique_ptr<btCollisionShape> shape;
    if (o.shape == slam::ObjectShape::cylinder && o.hollow)
      shape = std::make_unique<HollowCupShape>(HollowCupSize{o.size.x(), o.size.z()}, options.collision_margin_m);
    else if (o.shape == slam::ObjectShape::cylinder)
      shape = std::make_unique<btCylinderShapeZ>(btVector3(0.5 * o.size.x(), 0.5 * o.size.x(), 0.5 * o.size.z()));
    else
      shape = std::make_unique<btBoxShape>(bt(0.5 * o.size));
    Impl::Body b = w.make_body(std::move(shape), o.mass_kg, bt(o.T_world_object));
    b.body->setFriction(o.friction);
    b.body->setActivationState(DISABLE_DEACTIVATION);
    w.world.addRigidBody(b.body.get(), kObjectGroup, btBroadphaseProxy::AllFilter);
    w.specs.push_back(o);
    w.objects.push_back(std::move(b));
  }

  // The palm: kinematic; the fingers: dynamic pads on sliders along the palm's x axis.
  w.palm_centre_ee = 0.5 * (g.palm_min + g.palm_max);
  w.pad_front_z = g.pad_front_z_m;
  w.T_world_ee = T_world_ee;
  std::unique_ptr<btCollisionShape> palm_shape;
  if (g.palm_face_min.z() < g.palm_max.z() && (g.palm_face_max - g.palm_face_min).head<2>().minCoeff() > 0.0 &&
      g.palm_face_min.z() > g.palm_min.z()) {
    // The box above the face slab, and the slab; children in the palm body's frame (its
    // centre = the whole box's centre).
    auto compound = std::make_unique<btCompoundShape>();
    w.palm_parts.push_back(std::make_unique<btBoxShape>(
        bt(0.5 * Eigen::Vector3d(g.palm_max.x() - g.palm_min.x(), g.palm_max.y() - g.palm_min.y(),
                                 g.palm_face_min.z() - g.palm_min.z()))));
    compound->addChildShape(
        btTransform(btQuaternion::getIdentity(),
                    bt(Eigen::Vector3d(0.5 * (g.palm_min.x() + g.palm_max.x()), 0.5 * (g.palm_min.y() + g.palm_max.y()),
                                       0.5 * (g.palm_min.z() + g.palm_face_min.z())) - w.palm_centre_ee)),
        w.palm_parts.back().get());
    const Eigen::Vector3d face_lo(g.palm_face_min.x(), g.palm_face_min.y(), g.palm_face_min.z());
    const Eigen::Vector3d face_hi(g.palm_face_max.x(), g.palm_face_max.y(), g.palm_max.z());
    w.palm_parts.push_back(std::make_unique<btBoxShape>(bt(0.5 * (face_hi - face_lo))));
    compound->addChildShape(btTransform(btQuaternion::getIdentity(), bt(0.5 * (face_lo + face_hi) - w.palm_centre_ee)),
                            w.palm_parts.back().get());
    palm_shape = std::move(compound);
  } else {
    palm_shape = std::make_unique<btBoxShape>(bt(0.5 * (g.palm_max - g.palm_min)));
  }
  w.palm = w.make_body(std::move(palm_shape), 0.0, bt(w.palm_body_pose(T_world_ee)));
  w.palm.body->setCollisionFlags(w.palm.body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  w.palm.body->setActivationState(DISABLE_DEACTIVATION);
  w.palm.body->setFriction(g.pad_friction);
  w.world.addRigidBody(w.palm.body.get(), kGripperGroup, btBroadphaseProxy::AllFilter & ~kGripperGroup);
  const Eigen::Vector3d pad_half(0.5 * g.pad_thickness_m, 0.5 * g.pad_width_m, 0.5 * g.pad_length_m);
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d c = w.pad_centre_ee(k, g.max_opening_m);
    w.fingers[k] = w.make_body(std::make_unique<btBoxShape>(bt(pad_half)), g.finger_mass_kg,
                               bt(T_world_ee * Eigen::Translation3d(c)));
    w.fingers[k].body->setFriction(g.pad_friction);
    w.fingers[k].body->setActivationState(DISABLE_DEACTIVATION);
    w.world.addRigidBody(w.fingers[k].body.get(), kGripperGroup, btBroadphaseProxy::AllFilter & ~kGripperGroup);
    // Slider frame in the palm: at the pads' line (x = 0), axes = the ee axes; in the pad:
    // its centre. The slider position is then the pad centre's ee x.
    const btTransform frame_palm(btQuaternion::getIdentity(),
                                 bt(Eigen::Vector3d(0.0, c.y(), c.z()) - w.palm_centre_ee));
    const btTransform frame_pad = btTransform::getIdentity();
    w.sliders[k] = std::make_unique<btSliderConstraint>(*w.palm.body, *w.fingers[k].body, frame_palm, frame_pad, true);
    const double inner = 0.5 * g.pad_thickness_m, outer = 0.5 * g.max_opening_m + 0.5 * g.pad_thickness_m;
    if (k == 0) {
      w.sliders[k]->setLowerLinLimit(inner);
      w.sliders[k]->setUpperLinLimit(outer);
    } else {
      w.sliders[k]->setLowerLinLimit(-outer);
      w.sliders[k]->setUpperLinLimit(-inner);
    }
    w.sliders[k]->setLowerAngLimit(0.0);
    w.sliders[k]->setUpperAngLimit(0.0);
    w.world.addConstraint(w.sliders[k].get(), true);
  }
  w.open_gap = g.max_opening_m;
  w.set_motor(-1.0);
  const int settle = static_cast<int>(std::ceil(options.settle_s / options.time_step_s));
  for (int i = 0; i < settle; ++i) w.step();
}

GraspWorld::~GraspWorld() = default;

size_t GraspWorld::object_count() const { return impl_->specs.size(); }
const GraspObject& GraspWorld::object(size_t i) const { return impl_->specs.at(i); }
bool GraspWorld::present(size_t i) const { return impl_->objects.at(i).body != nullptr; }
double GraspWorld::time_s() const { return impl_->time_s; }
double GraspWorld::desk_z() const { return impl_->desk_z; }
Eigen::Isometry3d GraspWorld::ee_pose() const { return impl_->T_world_ee; }

Eigen::Isometry3d GraspWorld::object_pose(size_t i) const {
  const auto& b = impl_->objects.at(i);
  if (!b.body) throw std::out_of_range("grasp world: object " + std::to_string(i) + " was removed");
  return eig(b.body->getWorldTransform());
}

double GraspWorld::lowest_z(size_t i) const {
  const Eigen::Isometry3d T = object_pose(i);
  const GraspObject& o = impl_->specs[i];
  const Eigen::Matrix3d& R = T.linear();
  if (o.shape == slam::ObjectShape::cylinder) {
    const double c = std::abs(R(2, 2));
    return T.translation().z() - 0.5 * o.size.z() * c - 0.5 * o.size.x() * std::sqrt(std::max(0.0, 1.0 - c * c));
  }
  double down = 0.0;
  for (int k = 0; k < 3; ++k) down += std::abs(R(2, k)) * 0.5 * o.size[k];
  return T.translation().z() - down;
}

void GraspWorld::remove_object(size_t i) {
  auto& b = impl_->objects.at(i);
  if (!b.body) return;
  impl_->world.removeRigidBody(b.body.get());
  b = Impl::Body{};
}

void GraspWorld::set_object_pose(size_t i, const Eigen::Isometry3d& T) {
  auto& b = impl_->objects.at(i);
  if (!b.body) throw std::out_of_range("grasp world: object " + std::to_string(i) + " was removed");
  if (!finite(T)) throw std::invalid_argument("grasp world: the object pose is not finite");
  b.body->setWorldTransform(bt(T));
  b.body->setInterpolationWorldTransform(bt(T));
  b.motion->setWorldTransform(bt(T));
  b.body->setLinearVelocity(btVector3(0, 0, 0));
  b.body->setAngularVelocity(btVector3(0, 0, 0));
}

void GraspWorld::move_ee(const Eigen::Isometry3d& target, double speed_mps) {
  if (!finite(target) || !(speed_mps > 0.0)) throw std::invalid_argument("grasp world: bad gripper target or speed");
  Impl& w = *impl_;
  const Eigen::Isometry3d from = w.T_world_ee;
  const double dist = (target.translation() - from.translation()).norm();
  const Eigen::Quaterniond q0(from.linear()), q1(target.linear());
  const double angle = q0.angularDistance(q1);
  const double duration = std::max(dist / speed_mps, angle / 0.5);  // turns at 0.5 rad/s
  const int n = std::max(1, static_cast<int>(std::ceil(duration / w.options.time_step_s)));
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q0.slerp(s, q1).toRotationMatrix();
    T.translation() = (1.0 - s) * from.translation() + s * target.translation();
    w.set_palm(T);
    w.step();
  }
}

void GraspWorld::teleport_ee(const Eigen::Isometry3d& T) {
  if (!finite(T)) throw std::invalid_argument("grasp world: the gripper pose is not finite");
  Impl& w = *impl_;
  w.set_palm(T);
  const btTransform palm = bt(w.palm_body_pose(T));
  w.palm.body->setWorldTransform(palm);
  w.palm.body->setInterpolationWorldTransform(palm);
  for (int k = 0; k < 2; ++k) {
    const btTransform pad = bt(T * Eigen::Translation3d(w.pad_centre_ee(k, w.open_gap)));
    auto& f = *w.fingers[k].body;
    f.setWorldTransform(pad);
    f.setInterpolationWorldTransform(pad);
    w.fingers[k].motion->setWorldTransform(pad);
    f.setLinearVelocity(btVector3(0, 0, 0));
    f.setAngularVelocity(btVector3(0, 0, 0));
  }
  w.set_motor(-1.0);
}

void GraspWorld::close_fingers(double duration_s) {
  impl_->set_motor(1.0);
  wait(duration_s);
}

void GraspWorld::set_open_gap(double gap_m) {
  Impl& w = *impl_;
  if (!std::isfinite(gap_m)) throw std::invalid_argument("grasp world: the opening is not finite");
  w.open_gap = std::clamp(gap_m, 1e-3, w.gripper.max_opening_m);
  const double outer = 0.5 * w.open_gap + 0.5 * w.gripper.pad_thickness_m;
  w.sliders[0]->setUpperLinLimit(outer);
  w.sliders[1]->setLowerLinLimit(-outer);
}

void GraspWorld::set_pad_front(double pad_front_z_m) {
  Impl& w = *impl_;
  if (!std::isfinite(pad_front_z_m)) throw std::invalid_argument("grasp world: the pad position is not finite");
  w.pad_front_z = pad_front_z_m;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d c = w.pad_centre_ee(k, w.open_gap);
    const btTransform frame_palm(btQuaternion::getIdentity(),
                                 bt(Eigen::Vector3d(0.0, c.y(), c.z()) - w.palm_centre_ee));
    w.sliders[k]->setFrames(frame_palm, btTransform::getIdentity());
  }
}

void GraspWorld::open_fingers(double duration_s) {
  impl_->set_motor(-1.0);
  wait(duration_s);
}

void GraspWorld::wait(double duration_s) {
  Impl& w = *impl_;
  const int n = static_cast<int>(std::ceil(std::max(0.0, duration_s) / w.options.time_step_s));
  for (int i = 0; i < n; ++i) {
    w.set_palm(w.T_world_ee);
    w.step();
  }
}

double GraspWorld::finger_gap_m() const {
  const Impl& w = *impl_;
  const Eigen::Isometry3d T_ee_world = w.T_world_ee.inverse();
  const double x0 = (T_ee_world * eig(w.fingers[0].body->getWorldTransform().getOrigin())).x();
  const double x1 = (T_ee_world * eig(w.fingers[1].body->getWorldTransform().getOrigin())).x();
  return (x0 - x1) - w.gripper.pad_thickness_m;
}

bool GraspWorld::between_fingers(size_t i) const {
  const Impl& w = *impl_;
  const auto& ob = w.objects.at(i);
  if (!ob.body) return false;
  bool touch[2] = {false, false};
  const int n = w.dispatcher.getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* pm = w.dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* a = pm->getBody0();
    const btCollisionObject* b = pm->getBody1();
    if (a != ob.body.get() && b != ob.body.get()) continue;
    const btCollisionObject* other = a == ob.body.get() ? b : a;
    for (int k = 0; k < 2; ++k) {
      if (other != w.fingers[k].body.get()) continue;
      for (int c = 0; c < pm->getNumContacts(); ++c)
        if (pm->getContactPoint(c).getDistance() < 0.002) touch[k] = true;
    }
  }
  if (!touch[0] || !touch[1]) return false;
  const Eigen::Isometry3d T_ee_world = w.T_world_ee.inverse();
  const double x = (T_ee_world * object_pose(i).translation()).x();
  const double x0 = (T_ee_world * eig(w.fingers[0].body->getWorldTransform().getOrigin())).x();
  const double x1 = (T_ee_world * eig(w.fingers[1].body->getWorldTransform().getOrigin())).x();
  return x < x0 && x > x1;
}

GraspTrialResult run_grasp_trial(GraspWorld& world, size_t target, const GraspTrialPoses& poses,
                                 const GraspTrialOptions& options) {
  if (target >= world.object_count() || !world.present(target))
    throw std::out_of_range("grasp trial: no object " + std::to_string(target) + " in the world");
  GraspTrialResult r;
  world.set_open_gap(poses.open_gap_m > 0.0 ? poses.open_gap_m : 1e9);
  if (poses.pad_front_z_m) world.set_pad_front(*poses.pad_front_z_m);
  world.teleport_ee(poses.T_world_ee_pregrasp);
  world.wait(0.1);
  world.move_ee(poses.T_world_ee_grasp, options.approach_speed_mps);
  world.close_fingers(options.close_s);
  world.move_ee(poses.T_world_ee_lift, options.approach_speed_mps);
  world.wait(options.hold_s);
  r.lift_m = world.lowest_z(target) - world.desk_z();
  r.between_fingers = world.between_fingers(target);
  r.finger_gap_m = world.finger_gap_m();
  r.success = r.between_fingers && r.lift_m >= options.min_lift_m;
  if (!r.success) {
    if (!r.between_fingers && r.finger_gap_m < 0.003)
      r.why = "the fingers closed on nothing";
    else if (!r.between_fingers)
      r.why = "the object is not between the fingers (" + cm(r.lift_m) + " above the desk)";
    else
      r.why = "the object slipped: " + cm(r.lift_m) + " above the desk after the hold (need " +
              cm(options.min_lift_m) + ")";
  }
  return r;
}

}  // namespace activemap::physics
