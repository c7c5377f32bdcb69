#pragma once
// The isolation forest of one map object, fitted once and reused (issue 18). The mapper refits
// an object at every keyframe that sees it; SPEC 2.4's forest, fitted afresh on all its points
// each time and scoring every one, was a third of the mapper's cost on objects seen from all
// around (8000 points). Here the forest (objects/isolation_forest.hpp, the same trees and
// seed) is fitted on the object's points and kept; a later call scores only the points it has
// not scored yet and keeps the earlier points' scores. It is fitted again when the points no
// longer look like those it was fitted on:
//   - they grew by more than `refit_growth` times since the fit (the subsample of psi points
//     no longer stands for them; psi itself grows with N up to 256 points), or
//   - more than `refit_outside_fraction` of the new points (and at least `refit_outside_min`)
//     lie outside the fitted points' bounding box grown by `outside_margin_m`: a view of a
//     side not seen before, whose points an old forest would isolate in few splits and
//     reject as outliers.
// Between fits the result is that of a forest fitted on a subset of the points (all of them
// when it was fitted, most of them later), which scores the newer points as a forest on all of
// them would up to the subsample's noise. Deterministic: the fits use the options' seed.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "activemap/slam/objects/isolation_forest.hpp"

namespace activemap::slam {

struct IncrementalIsolationOptions {
  objects::IsolationForestOptions forest;
  double refit_growth = 2.0;
  double refit_outside_fraction = 0.05;
  int refit_outside_min = 10;
  double outside_margin_m = 0.005;
};

class IncrementalIsolation {
 public:
  // The points of `points` whose score is at most options.forest.threshold, in their order
  // (all finite points when fewer than forest.min_points: the forest's skip rule; non-finite
  // points are dropped). Scores points not seen before, fitting the forest first when a rule
  // above says so.
  std::vector<Eigen::Vector3d> inliers(const std::vector<Eigen::Vector3d>& points,
                                       const IncrementalIsolationOptions& options);
  // Forgets the forest and the scores (the object's points moved or merged).
  void reset();

  int fits() const { return fits_; }               // forests fitted so far
  size_t scored_last() const { return scored_last_; }  // points scored by the last call
  bool fitted_last() const { return fitted_last_; }    // the last call fitted a forest

 private:
  struct PointBits {
    uint64_t x = 0, y = 0, z = 0;
    bool operator==(const PointBits& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct PointBitsHash {
    size_t operator()(const PointBits& b) const;
  };
  static PointBits bits_of(const Eigen::Vector3d& p);
  // Fits on the points, caches and returns their scores.
  std::vector<double> fit(const std::vector<Eigen::Vector3d>& points, const IncrementalIsolationOptions& options);

  objects::IsolationForestModel model_;
  size_t fitted_points_ = 0;
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero(), hi_ = Eigen::Vector3d::Zero();
  std::unordered_map<PointBits, double, PointBitsHash> scores_;
  int fits_ = 0;
  size_t scored_last_ = 0;
  bool fitted_last_ = false;
};

}  // namespace activemap::slam
