#include "activemap/hw/arm/inverse_kinematics.hpp"

#include <cmath>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <numbers>
#include <random>
#include <sstream>

namespace activemap::hw::arm {
namespace {

constexpr double kLmaEps = 1e-7;              // weighted residual at which LMA stops
constexpr double kRotationWeight = 0.1;       // m per rad: orientation vs position in LMA

KDL::Frame to_kdl(const slam::Isometry3& T) {
  const Eigen::Matrix3d& R = T.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                                  R(2, 2)),
                    KDL::Vector(T.translation().x(), T.translation().y(), T.translation().z()));
}

// Upper bound of the distance from the first joint's origin to the tip (m): the sum of
// all segment offsets from the second segment with a moving joint on.
double reach_bound(const KDL::Chain& chain) {
  double bound = 0.0;
  int moving = 0;
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
    const auto& seg = chain.getSegment(s);
    if (seg.getJoint().getType() != KDL::Joint::Fixed) ++moving;
    if (moving >= 2) bound += seg.getFrameToTip().p.Norm();
  }
  return bound;
}

// Position of the first moving joint's origin in the base frame (fixed: it turns about it).
Eigen::Vector3d first_joint_origin(const KDL::Chain& chain) {
  KDL::Frame T = KDL::Frame::Identity();
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
    const auto& seg = chain.getSegment(s);
    if (seg.getJoint().getType() != KDL::Joint::Fixed) {
      const KDL::Vector o = T * seg.getJoint().JointOrigin();
      return {o.x(), o.y(), o.z()};
    }
    T = T * seg.pose(0.0);
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace

struct InverseKinematics::Solver {
  Solver(const KDL::Chain& c, int max_iter)
      : chain(c),
        lma(chain, (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, kRotationWeight, kRotationWeight, kRotationWeight)
                       .finished(),
            kLmaEps, max_iter),
        reach(reach_bound(chain)),
        shoulder(first_joint_origin(chain)),
        max_iterations(max_iter) {}
  KDL::Chain chain;  // owned copy: the solver keeps a reference to it
  KDL::ChainIkSolverPos_LMA lma;
  double reach;
  Eigen::Vector3d shoulder;
  int max_iterations;
};

bool camera_pose_reached(const ArmModel& model, const JointVector& q, const slam::Isometry3& T_world_camera,
                         const ReachTolerance& tol) {
  if (!model.within_limits(q, 1e-6)) return false;
  const slam::Isometry3 T = model.T_world_camera(q);
  return position_error_m(T, T_world_camera) <= tol.position_m &&
         rotation_error_rad(T, T_world_camera) <= tol.orientation_rad;
}

IkResult InverseKinematics::reach_camera_pose(const slam::Isometry3& T_world_camera, const JointVector& seed,
                                              const ReachTolerance& tol) {
  IkResult r = solve_world_camera(T_world_camera, seed);
  if (r.ok && !camera_pose_reached(model_, r.q, T_world_camera, tol)) {
    r.ok = false;
    r.why = "joint solution misses the pose by more than the reach tolerance";
  }
  return r;
}

InverseKinematics::InverseKinematics(const ArmModel& model, IkOptions options)
    : model_(model), options_(options), solver_(std::make_unique<Solver>(model.chain(), options.max_iterations)) {}
InverseKinematics::~InverseKinematics() = default;
InverseKinematics::InverseKinematics(InverseKinematics&&) noexcept = default;

IkResult InverseKinematics::solve_world_camera(const slam::Isometry3& T_world_camera, const JointVector& seed) {
  const slam::Isometry3 T_base_ee =
      model_.T_world_base().inverse() * T_world_camera * model_.T_ee_camera().inverse();
  return solve_base_ee(T_base_ee, seed);
}

IkResult InverseKinematics::solve_base_ee(const slam::Isometry3& T_base_ee, const JointVector& seed) {
  model_.check_size(seed);
  IkResult best;
  if (!T_base_ee.matrix().allFinite()) {
    best.why = "target pose is not finite";
    return best;
  }
  const double distance = (T_base_ee.translation() - solver_->shoulder).norm();
  if (distance > solver_->reach) {
    std::ostringstream why;
    why.precision(3);
    why << "target is " << distance << " m from the shoulder, beyond the arm's reach (" << solver_->reach
        << " m)";
    best.why = why.str();
    return best;
  }
  if (solver_->max_iterations != options_.max_iterations)
    solver_ = std::make_unique<Solver>(model_.chain(), options_.max_iterations);

  const KDL::Frame target = to_kdl(T_base_ee);
  const unsigned n = static_cast<unsigned>(model_.dof());
  KDL::JntArray q_init(n), q_out(n);
  std::mt19937_64 rng(options_.seed);
  double best_distance = std::numeric_limits<double>::infinity();
  double closest_pos = best.position_error_m, closest_rot = best.orientation_error_rad;
  int rejected_by_limits = 0;

  for (int attempt = 0; attempt <= options_.random_restarts; ++attempt) {
    const JointVector start = attempt == 0 ? seed : model_.random_within_limits(rng);
    for (unsigned i = 0; i < n; ++i) q_init(i) = start[i];
    ++best.attempts;
    solver_->lma.CartToJnt(q_init, target, q_out);  // any return code: judged below
    JointVector q(n);
    for (unsigned i = 0; i < n; ++i) q[i] = q_out(i);
    const auto q_in = model_.into_limits(q);
    const slam::Isometry3 T = model_.T_base_ee(q_in ? *q_in : q);
    const double pos_err = position_error_m(T, T_base_ee);
    const double rot_err = rotation_error_rad(T, T_base_ee);
    if (pos_err + 0.1 * rot_err < closest_pos + 0.1 * closest_rot) {
      closest_pos = pos_err;
      closest_rot = rot_err;
    }
    if (pos_err > options_.position_tolerance_m || rot_err > options_.orientation_tolerance_rad) continue;
    if (!q_in) {
      ++rejected_by_limits;
      continue;
    }
    ++best.solutions;
    const double d = model_.distance(seed, *q_in);
    if (d < best_distance) {
      best_distance = d;
      best.q = *q_in;
      best.position_error_m = pos_err;
      best.orientation_error_rad = rot_err;
      best.ok = true;
    }
    if (best.solutions >= options_.max_solutions) break;
  }
  if (!best.ok) {
    std::ostringstream why;
    why.precision(3);
    if (rejected_by_limits > 0)
      why << "every solution found (" << rejected_by_limits << ") violates the joint limits";
    else
      why << "no joint solution in " << best.attempts << " attempts (closest: " << closest_pos * 1000.0
          << " mm, " << closest_rot * 180.0 / std::numbers::pi << " deg off)";
    best.why = why.str();
    best.position_error_m = closest_pos;
    best.orientation_error_rad = closest_rot;
  }
  return best;
}

}  // namespace activemap::hw::arm
