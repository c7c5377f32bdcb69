#include "activemap/slam/objects/isolation_forest.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace activemap::slam::objects {

double isolation_c(double n) {
  if (n <= 1.0) return 0.0;
  if (n == 2.0) return 1.0;  // SPEC 2.4 (the formula itself would give 0.154)
  const double harmonic = std::log(n - 1.0) + 0.5772156649;
  return 2.0 * harmonic - 2.0 * (n - 1.0) / n;
}

std::uint64_t isolation_seed(std::uint64_t run_seed, std::uint64_t object_id) {
  std::uint64_t z = run_seed + 0x9E3779B97F4A7C15ull * (object_id + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

namespace {
struct Node {
  int axis = -1;       // -1: external node
  double split = 0.0;  // left: x[axis] < split
  int left = -1, right = -1;
  int size = 0;         // points that reached an external node
  double leaf_c = 0.0;  // c(size), precomputed for external nodes
};

class Tree {
 public:
  Tree(const std::vector<Eigen::Vector3d>& pts, std::vector<int> sample, int height_limit,
       std::mt19937_64& rng) {
    nodes_.reserve(2 * sample.size());
    build(pts, sample, 0, static_cast<int>(sample.size()), 0, height_limit, rng);
  }

  // Path length h(x): edges to the external node plus c(size) for its unbuilt subtree.
  double path_length(const Eigen::Vector3d& x) const {
    int k = 0;
    double e = 0.0;
    while (nodes_[k].axis >= 0) {
      k = x[nodes_[k].axis] < nodes_[k].split ? nodes_[k].left : nodes_[k].right;
      e += 1.0;
    }
    return e + nodes_[k].leaf_c;
  }

 private:
  int build(const std::vector<Eigen::Vector3d>& pts, std::vector<int>& idx, int begin, int end,
            int depth, int height_limit, std::mt19937_64& rng) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back(Node{});
    nodes_[id].size = end - begin;
    nodes_[id].leaf_c = isolation_c(end - begin);
    if (depth >= height_limit || end - begin <= 1) return id;
    // A random axis among those with a spread (all tied: the node stays external).
    Eigen::Vector3d lo = pts[idx[begin]], hi = lo;
    for (int i = begin + 1; i < end; ++i) {
      lo = lo.cwiseMin(pts[idx[i]]);
      hi = hi.cwiseMax(pts[idx[i]]);
    }
    int axes[3], n_axes = 0;
    for (int a = 0; a < 3; ++a)
      if (hi[a] > lo[a]) axes[n_axes++] = a;
    if (n_axes == 0) return id;
    nodes_[id].leaf_c = 0.0;  // internal
    const int axis = axes[std::uniform_int_distribution<int>(0, n_axes - 1)(rng)];
    const double split = std::uniform_real_distribution<double>(lo[axis], hi[axis])(rng);
    const auto mid = std::partition(idx.begin() + begin, idx.begin() + end,
                                    [&](int i) { return pts[i][axis] < split; });
    const int m = static_cast<int>(mid - idx.begin());
    nodes_[id].axis = axis;
    nodes_[id].split = split;
    const int l = build(pts, idx, begin, m, depth + 1, height_limit, rng);
    nodes_[id].left = l;
    const int r = build(pts, idx, m, end, depth + 1, height_limit, rng);
    nodes_[id].right = r;
    return id;
  }

  std::vector<Node> nodes_;
};
}  // namespace

IsolationForestResult isolation_forest(const std::vector<Eigen::Vector3d>& points,
                                       const IsolationForestOptions& options) {
  IsolationForestResult r;
  const size_t n_all = points.size();
  r.scores.assign(n_all, std::nan(""));
  r.keep.assign(n_all, 0);
  std::vector<int> finite;
  finite.reserve(n_all);
  for (size_t i = 0; i < n_all; ++i)
    if (points[i].allFinite()) {
      finite.push_back(static_cast<int>(i));
      r.keep[i] = 1;
    }
  r.removed = static_cast<int>(n_all - finite.size());
  const int n = static_cast<int>(finite.size());
  if (n < options.min_points || n < 4 || options.trees <= 0) {
    r.status = Status::skipped;
    return r;
  }
  const int psi = std::max(2, std::min(options.max_subsample, n / 2));
  const int height_limit = static_cast<int>(std::ceil(std::log2(static_cast<double>(psi))));
  std::mt19937_64 rng(options.seed);
  std::vector<Tree> trees;
  trees.reserve(options.trees);
  std::vector<int> pool = finite;
  for (int t = 0; t < options.trees; ++t) {
    // Subsample psi points without replacement (partial Fisher-Yates).
    for (int i = 0; i < psi; ++i) {
      std::uniform_int_distribution<int> pick(i, n - 1);
      std::swap(pool[i], pool[pick(rng)]);
    }
    trees.emplace_back(points, std::vector<int>(pool.begin(), pool.begin() + psi), height_limit,
                       rng);
  }
  const double c_psi = isolation_c(psi);
  for (int i : finite) {
    double sum = 0.0;
    for (const Tree& tree : trees) sum += tree.path_length(points[i]);
    const double eh = sum / static_cast<double>(trees.size());
    const double s = std::exp2(-eh / c_psi);
    r.scores[i] = s;
    if (s > options.threshold) {
      r.keep[i] = 0;
      ++r.removed;
    }
  }
  return r;
}

std::vector<Eigen::Vector3d> remove_isolation_outliers(const std::vector<Eigen::Vector3d>& points,
                                                       const IsolationForestOptions& options) {
  const IsolationForestResult r = isolation_forest(points, options);
  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    if (r.keep[i]) out.push_back(points[i]);
  return out;
}

}  // namespace activemap::slam::objects
