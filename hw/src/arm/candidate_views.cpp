#include "activemap/hw/arm/candidate_views.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "activemap/hw/arm/wrist_reach.hpp"

namespace activemap::hw::arm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Spot {
  double radius, elevation, azimuth;  // m, rad, rad
};

std::vector<Spot> grid_spots(const ViewSamplingOptions& o) {
  std::vector<Spot> out;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> phase(0.0, o.azimuth_step_deg * kDeg);
  const int n_az = std::max(1, static_cast<int>(std::round(360.0 / o.azimuth_step_deg)));
  const int n_el = std::max(1, o.elevation_steps);
  for (double r : o.radii_m) {
    for (int e = 0; e < n_el; ++e) {
      const double el = n_el == 1 ? o.elevation_min_deg
                                  : o.elevation_min_deg + (o.elevation_max_deg - o.elevation_min_deg) * e / (n_el - 1);
      const double az0 = phase(rng);
      for (int a = 0; a < n_az; ++a) out.push_back({r, el * kDeg, az0 + 2.0 * std::numbers::pi * a / n_az});
    }
  }
  return out;
}

std::vector<Spot> random_spots(const ViewSamplingOptions& o) {
  std::vector<Spot> out;
  if (o.radii_m.empty()) return out;
  const auto [rmin, rmax] = std::minmax_element(o.radii_m.begin(), o.radii_m.end());
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> r(*rmin, *rmax), el(o.elevation_min_deg * kDeg, o.elevation_max_deg * kDeg),
      az(0.0, 2.0 * std::numbers::pi);
  for (int i = 0; i < o.random_samples; ++i) {
    const double rr = r(rng), ee = el(rng), aa = az(rng);
    out.push_back({rr, ee, aa});
  }
  return out;
}

}  // namespace

std::vector<CandidateView> sample_candidate_views(InverseKinematics& ik, const ArmCollision& collision,
                                                  const Eigen::Vector3d& target, const JointVector& seed,
                                                  const ViewSamplingOptions& options, CandidateStats* stats) {
  CandidateStats local;
  CandidateStats& st = stats ? *stats : local;
  st = CandidateStats{};
  std::vector<CandidateView> views;
  const auto spots = options.random ? random_spots(options) : grid_spots(options);
  const ScopedIkRestarts restarts(ik, options.ik_restarts);
  const WristReach wrist(ik.model());  // rejects, before IK, poses no joints can reach
  for (const Spot& s : spots) {
    if (options.max_views > 0 && views.size() >= options.max_views) break;
    ++st.sampled;
    const Eigen::Vector3d eye =
        target + s.radius * Eigen::Vector3d(std::cos(s.elevation) * std::cos(s.azimuth),
                                            std::cos(s.elevation) * std::sin(s.azimuth), std::sin(s.elevation));
    CandidateView v;
    if (!slam::camera_look_at(eye, target, &v.T_world_camera)) continue;
    if (options.wrist_prefilter && wrist.certainly_unreachable(v.T_world_camera)) {  // IK would fail after every restart
      ++st.unreachable;
      continue;
    }
    const IkResult r = ik.reach_camera_pose(v.T_world_camera, seed, options.reach);
    if (!r.ok) {
      ++st.unreachable;
      continue;
    }
    if (collision.in_collision(r.q)) {
      ++st.colliding;
      continue;
    }
    v.q = r.q;
    v.target = target;
    v.radius_m = s.radius;
    v.elevation_rad = s.elevation;
    v.azimuth_rad = s.azimuth;
    v.joint_distance = ik.model().distance(seed, r.q);
    views.push_back(std::move(v));
    ++st.kept;
  }
  return views;
}

}  // namespace activemap::hw::arm
