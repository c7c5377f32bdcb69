#pragma once
// Isolation forest outlier removal on an object's world-frame points (SPEC 2.4; Liu et
// al. 2012): 50 trees, subsample psi = min(256, floor(N/2)) without replacement, height
// limit ceil(log2 psi), split on a uniformly random axis at a uniform value in the node's
// range; score s(x) = 2^(-E[h(x)] / c(psi)); remove s > 0.6; skipped when N < 30.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "activemap/slam/objects/status.hpp"

namespace activemap::slam::objects {

// Average path length of an unsuccessful BST search: c(n) = 2 H(n-1) - 2 (n-1)/n with
// H(i) = ln i + 0.5772156649; c(2) = 1; c(n <= 1) = 0.
double isolation_c(double n);

struct IsolationForestOptions {
  int trees = 50;
  int max_subsample = 256;
  double threshold = 0.6;  // remove s > threshold
  int min_points = 30;     // skip below
  std::uint64_t seed = 1;  // deterministic per object: see isolation_seed
};

struct IsolationForestResult {
  Status status = Status::ok;  // skipped when N < min_points (every finite point kept)
  std::vector<double> scores;  // per input point; NaN for non-finite points or when skipped
  std::vector<char> keep;      // per input point: 1 = inlier (non-finite points: 0)
  int removed = 0;
};

IsolationForestResult isolation_forest(const std::vector<Eigen::Vector3d>& points,
                                       const IsolationForestOptions& options = {});

// A fitted forest (issue 18): the trees isolation_forest builds, kept to score points it was not
// fitted on (an object's new points, mapping/incremental_isolation.hpp). fit() draws exactly what
// isolation_forest draws, so fit(P).scores(P) equals isolation_forest(P).scores.
class IsolationForestModel {
 public:
  IsolationForestModel();
  ~IsolationForestModel();
  IsolationForestModel(const IsolationForestModel&);
  IsolationForestModel& operator=(const IsolationForestModel&);
  IsolationForestModel(IsolationForestModel&&) noexcept;
  IsolationForestModel& operator=(IsolationForestModel&&) noexcept;

  // The forest of the finite points; empty() when isolation_forest would skip them (fewer
  // than max(4, min_points) finite points, or no trees).
  static IsolationForestModel fit(const std::vector<Eigen::Vector3d>& points,
                                  const IsolationForestOptions& options = {});
  bool empty() const;
  int subsample() const;  // psi
  // s(x) per point; NaN for a non-finite point or an empty model.
  std::vector<double> scores(const std::vector<Eigen::Vector3d>& points) const;

 private:
  struct Trees;
  std::shared_ptr<const Trees> trees_;  // immutable once fitted: copies share it
};

// The kept points.
std::vector<Eigen::Vector3d> remove_isolation_outliers(const std::vector<Eigen::Vector3d>& points,
                                                       const IsolationForestOptions& options = {});

// A per-object seed from a run seed and an object id (splitmix64 mix).
std::uint64_t isolation_seed(std::uint64_t run_seed, std::uint64_t object_id);

}  // namespace activemap::slam::objects
