#include "activemap/slam/mapping/on_table_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>

#include "activemap/slam/geometry/voxel_key.hpp"

namespace activemap::slam {
namespace {

// Model points on a hash grid of `cell` m for nearest-neighbour queries within one cell.
class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector3d>& pts, double cell) : pts_(pts), cell_(cell) {
    for (size_t i = 0; i < pts.size(); ++i) cells_[key(pts[i])].push_back(static_cast<int>(i));
  }
  // Index of the nearest point within `cell` of p (-1: none), and its squared distance.
  int nearest(const Eigen::Vector3d& p, double* d2) const {
    const VoxelKey k = key(p);
    int best = -1;
    double best_d2 = cell_ * cell_;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(VoxelKey{k.x + dx, k.y + dy, k.z + dz});
          if (it == cells_.end()) continue;
          for (int i : it->second) {
            const double d = (pts_[static_cast<size_t>(i)] - p).squaredNorm();
            if (d < best_d2) {
              best_d2 = d;
              best = i;
            }
          }
        }
    *d2 = best_d2;
    return best;
  }

 private:
  VoxelKey key(const Eigen::Vector3d& p) const { return VoxelKey::of(p, 1.0 / cell_); }
  const std::vector<Eigen::Vector3d>& pts_;
  double cell_;
  std::unordered_map<VoxelKey, std::vector<int>, VoxelKeyHash> cells_;
};

}  // namespace

OnTableAlignment align_on_table(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& model,
                                const Eigen::Vector3d& table_normal, const OnTableAlignmentOptions& o) {
  OnTableAlignment out;
  if (!(table_normal.norm() > 0.0) || !table_normal.allFinite()) {
    out.why = "no table normal";
    return out;
  }
  if (static_cast<int>(source.size()) < o.min_pairs || static_cast<int>(model.size()) < o.min_pairs) {
    out.why = "too few points (" + std::to_string(source.size()) + " seen, " + std::to_string(model.size()) +
              " in the model)";
    return out;
  }
  const Eigen::Vector3d n = table_normal.normalized();
  // Table-plane basis (u, v, n).
  const Eigen::Vector3d a = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = (a - a.dot(n) * n).normalized();
  const Eigen::Vector3d v = n.cross(u);
  std::vector<Eigen::Vector3d> src;
  const size_t step = std::max<size_t>(1, source.size() / static_cast<size_t>(std::max(1, o.max_source_points)));
  for (size_t i = 0; i < source.size(); i += step)
    if (source[i].allFinite()) src.push_back(source[i]);
  const PointGrid grid(model, o.max_pair_m);

  Isometry3 T = Isometry3::Identity();
  struct Pair {
    double d2;
    Eigen::Vector2d s, m;
  };
  std::vector<Pair> pairs;
  for (int it = 0; it < o.iterations; ++it) {
    pairs.clear();
    for (const auto& p : src) {
      const Eigen::Vector3d q = T * p;
      double d2 = 0.0;
      const int j = grid.nearest(q, &d2);
      if (j < 0) continue;
      const Eigen::Vector3d& m = model[static_cast<size_t>(j)];
      pairs.push_back({d2, {q.dot(u), q.dot(v)}, {m.dot(u), m.dot(v)}});
    }
    const size_t keep = static_cast<size_t>(std::floor(o.trim * static_cast<double>(pairs.size())));
    if (static_cast<int>(keep) < o.min_pairs) {
      out.why = "too few pairs within " + std::to_string(o.max_pair_m) + " m (" + std::to_string(keep) + ")";
      return out;
    }
    std::nth_element(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(keep - 1), pairs.end(),
                     [](const Pair& a, const Pair& b) { return a.d2 < b.d2; });
    pairs.resize(keep);
    Eigen::Vector2d ms = Eigen::Vector2d::Zero(), mm = Eigen::Vector2d::Zero();
    for (const auto& pr : pairs) {
      ms += pr.s;
      mm += pr.m;
    }
    ms /= static_cast<double>(keep);
    mm /= static_cast<double>(keep);
    double sin_sum = 0.0, cos_sum = 0.0;
    for (const auto& pr : pairs) {
      const Eigen::Vector2d a = pr.s - ms, b = pr.m - mm;
      sin_sum += a.x() * b.y() - a.y() * b.x();
      cos_sum += a.dot(b);
    }
    const double theta = std::atan2(sin_sum, cos_sum);
    const Eigen::Matrix2d R2 = Eigen::Rotation2Dd(theta).toRotationMatrix();
    const Eigen::Vector2d t2 = mm - R2 * ms;
    // The increment in the world: a turn about n through the plane origin, then the shift.
    Isometry3 dT = Isometry3::Identity();
    dT.linear() = Eigen::AngleAxisd(theta, n).toRotationMatrix();
    dT.translation() = t2.x() * u + t2.y() * v;
    T = dT * T;
    double rms = 0.0;
    for (const auto& pr : pairs) rms += (R2 * pr.s + t2 - pr.m).squaredNorm();
    out.rms_m = std::sqrt(rms / static_cast<double>(keep));
    out.pairs = static_cast<int>(keep);
    if (t2.norm() < 1e-6 && std::abs(theta) < 1e-5) break;
  }
  // Shift and turn of the whole motion, measured at the source's centroid.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : src) c += p;
  c /= static_cast<double>(src.size());
  const Eigen::Vector3d d = T * c - c;
  out.shift_m = (d - d.dot(n) * n).norm();
  out.turn_rad = std::abs(Eigen::AngleAxisd(T.linear()).angle());
  out.T_model_source = T;
  if (out.shift_m > o.max_shift_m || out.turn_rad > o.max_turn_rad) {
    out.why = "the alignment moves the view by " + std::to_string(out.shift_m) + " m and " +
              std::to_string(out.turn_rad * 180.0 / std::numbers::pi) + " deg: beyond the limits";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace activemap::slam
