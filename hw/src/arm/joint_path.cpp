#include "activemap/hw/arm/joint_path.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace activemap::hw::arm {

JointVector interpolate(const ArmModel& model, const JointVector& from, const JointVector& to, double s) {
  return model.wrap(from + std::clamp(s, 0.0, 1.0) * model.delta(from, to));
}

JointVector sample_path(const ArmModel& model, const JointPath& path, double t_s) {
  if (path.empty()) throw ArmError("sample_path: empty path");
  if (t_s <= path.t_s.front()) return path.q.front();
  if (t_s >= path.t_s.back()) return path.q.back();
  const auto it = std::upper_bound(path.t_s.begin(), path.t_s.end(), t_s);
  const size_t i = static_cast<size_t>(it - path.t_s.begin());  // t_s[i-1] <= t < t_s[i]
  const double span = path.t_s[i] - path.t_s[i - 1];
  const double s = span > 0.0 ? (t_s - path.t_s[i - 1]) / span : 1.0;
  return interpolate(model, path.q[i - 1], path.q[i], s);
}

PathResult plan_joint_path(const ArmModel& model, const ArmCollision* collision, const JointVector& from,
                           const JointVector& to, const PathOptions& options) {
  model.check_size(from);
  model.check_size(to);
  PathResult result;
  if (!model.within_limits(from) || !model.within_limits(to)) {
    result.why = model.within_limits(from) ? "goal joints are outside the joint limits"
                                           : "start joints are outside the joint limits";
    return result;
  }
  if (options.velocity_scale <= 0.0 || options.check_step_m <= 0.0 || options.fk_step_rad <= 0.0) {
    result.why = "path options must be positive";
    return result;
  }
  const JointVector d = model.delta(from, to);
  double duration = 0.0;  // s: the slowest joint at its (scaled) velocity limit
  for (size_t i = 0; i < model.dof(); ++i)
    duration = std::max(duration, std::abs(d[i]) / (options.velocity_scale * model.joints()[i].velocity_limit));
  const double max_step = d.cwiseAbs().maxCoeff();
  const int n_fine = std::max(1, static_cast<int>(std::ceil(max_step / options.fk_step_rad)));

  auto check = [&](const JointVector& q, double t) {
    if (!collision) return true;
    const CollisionReport r = collision->check(q);
    if (!r.collides) return true;
    if (result.blocked_at_s < 0.0) {
      result.blocked_at_s = t;
      result.collision = r;
    }
    return false;
  };

  JointPath& path = result.path;
  path.t_s.push_back(0.0);
  path.q.push_back(model.wrap(from));
  bool free = check(from, 0.0);
  Eigen::Vector3d p_prev = model.T_base_ee(from).translation();
  double travel_since_check = 0.0;
  JointVector q_last_check = from;
  for (int k = 1; k <= n_fine && free; ++k) {
    const double s = static_cast<double>(k) / n_fine;
    const JointVector q = interpolate(model, from, to, s);
    const Eigen::Vector3d p = model.T_base_ee(q).translation();
    travel_since_check += (p - p_prev).norm();
    path.ee_travel_m += (p - p_prev).norm();
    p_prev = p;
    const bool last = k == n_fine;
    if (last || travel_since_check >= options.check_step_m ||
        model.delta(q_last_check, q).cwiseAbs().maxCoeff() >= options.max_check_joint_step_rad) {
      path.t_s.push_back(s * duration);
      path.q.push_back(q);
      free = check(q, s * duration);
      travel_since_check = 0.0;
      q_last_check = q;
    }
  }
  if (!free) {
    std::ostringstream why;
    why.precision(3);
    why << "collision " << result.blocked_at_s << " s into the path: " << result.collision.str();
    result.why = why.str();
    return result;
  }
  result.ok = true;
  return result;
}

}  // namespace activemap::hw::arm
