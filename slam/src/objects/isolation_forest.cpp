#include "activemap/slam/objects/isolation_forest.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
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
// A node in 16 bytes, the two children of an internal node side by side (right = left + 1):
// `value` is the split (internal) or c(size) (external). An external node is its own child
// (left = itself, internal = 0), so a point walks exactly height_limit steps without a
// data-dependent branch and stops at its external node, having counted its edges. The trees
// are built in the same depth-first order, with the same random draws, as before.
struct Node {
  double value = 0.0;
  int32_t left = 0;
  int16_t axis = 0;
  int16_t internal = 0;
};

class Tree {
 public:
  Tree(const std::vector<Eigen::Vector3d>& pts, std::vector<int> sample, int height_limit,
       std::mt19937_64& rng)
      : height_limit_(height_limit) {
    nodes_.reserve(2 * sample.size());
    nodes_.emplace_back();
    build(pts, sample, 0, static_cast<int>(sample.size()), 0, height_limit, rng, 0);
  }

  // Path length h(x): edges to the external node plus c(size) for its unbuilt subtree.
  double path_length(const Eigen::Vector3d& x) const {
    int k = 0, edges = 0;
    for (int d = 0; d < height_limit_; ++d) {
      const Node& n = nodes_[k];
      k = n.left + ((x[n.axis] < n.value ? 0 : 1) & n.internal);
      edges += n.internal;
    }
    return static_cast<double>(edges) + nodes_[k].value;
  }

  // sums[j] += h(points[idx[j]]) for every j: eight walks at a time, whose independent chains
  // of loads overlap (one walk is a chain of height_limit dependent loads).
  void add_path_lengths(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& idx,
                        std::vector<double>* sums) const {
    constexpr size_t kLanes = 8;
    size_t j = 0;
    for (; j + kLanes <= idx.size(); j += kLanes) {
      int k[kLanes] = {}, edges[kLanes] = {};
      const Eigen::Vector3d* p[kLanes];
      for (size_t b = 0; b < kLanes; ++b) p[b] = &points[static_cast<size_t>(idx[j + b])];
      for (int d = 0; d < height_limit_; ++d)
        for (size_t b = 0; b < kLanes; ++b) {
          const Node& n = nodes_[k[b]];
          k[b] = n.left + (((*p[b])[n.axis] < n.value ? 0 : 1) & n.internal);
          edges[b] += n.internal;
        }
      for (size_t b = 0; b < kLanes; ++b) (*sums)[j + b] += static_cast<double>(edges[b]) + nodes_[k[b]].value;
    }
    for (; j < idx.size(); ++j) (*sums)[j] += path_length(points[static_cast<size_t>(idx[j])]);
  }

 private:
  void build(const std::vector<Eigen::Vector3d>& pts, std::vector<int>& idx, int begin, int end, int depth,
             int height_limit, std::mt19937_64& rng, int id) {
    nodes_[id] = Node{isolation_c(end - begin), id, 0, 0};
    if (depth >= height_limit || end - begin <= 1) return;
    // A random axis among those with a spread (all tied: the node stays external).
    Eigen::Vector3d lo = pts[idx[begin]], hi = lo;
    for (int i = begin + 1; i < end; ++i) {
      lo = lo.cwiseMin(pts[idx[i]]);
      hi = hi.cwiseMax(pts[idx[i]]);
    }
    int axes[3], n_axes = 0;
    for (int a = 0; a < 3; ++a)
      if (hi[a] > lo[a]) axes[n_axes++] = a;
    if (n_axes == 0) return;
    const int axis = axes[std::uniform_int_distribution<int>(0, n_axes - 1)(rng)];
    const double split = std::uniform_real_distribution<double>(lo[axis], hi[axis])(rng);
    const auto mid = std::partition(idx.begin() + begin, idx.begin() + end,
                                    [&](int i) { return pts[i][axis] < split; });
    const int m = static_cast<int>(mid - idx.begin());
    const int left = static_cast<int>(nodes_.size());
    nodes_.resize(nodes_.size() + 2);
    nodes_[id] = Node{split, left, static_cast<int16_t>(axis), 1};
    build(pts, idx, begin, m, depth + 1, height_limit, rng, left);
    build(pts, idx, m, end, depth + 1, height_limit, rng, left + 1);
  }

  int height_limit_;
  std::vector<Node> nodes_;
};
}  // namespace

struct IsolationForestModel::Trees {
  std::vector<Tree> trees;
  int psi = 0;
  double c_psi = 0.0;
};

IsolationForestModel::IsolationForestModel() = default;
IsolationForestModel::~IsolationForestModel() = default;
IsolationForestModel::IsolationForestModel(const IsolationForestModel&) = default;
IsolationForestModel& IsolationForestModel::operator=(const IsolationForestModel&) = default;
IsolationForestModel::IsolationForestModel(IsolationForestModel&&) noexcept = default;
IsolationForestModel& IsolationForestModel::operator=(IsolationForestModel&&) noexcept = default;

bool IsolationForestModel::empty() const { return !trees_ || trees_->trees.empty(); }
int IsolationForestModel::subsample() const { return trees_ ? trees_->psi : 0; }

IsolationForestModel IsolationForestModel::fit(const std::vector<Eigen::Vector3d>& points,
                                               const IsolationForestOptions& options) {
  IsolationForestModel m;
  std::vector<int> finite;
  finite.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite()) finite.push_back(static_cast<int>(i));
  const int n = static_cast<int>(finite.size());
  if (n < options.min_points || n < 4 || options.trees <= 0) return m;
  auto f = std::make_shared<Trees>();
  f->psi = std::max(2, std::min(options.max_subsample, n / 2));
  f->c_psi = isolation_c(f->psi);
  const int height_limit = static_cast<int>(std::ceil(std::log2(static_cast<double>(f->psi))));
  std::mt19937_64 rng(options.seed);
  f->trees.reserve(options.trees);
  std::vector<int> pool = std::move(finite);
  for (int t = 0; t < options.trees; ++t) {
    // Subsample psi points without replacement (partial Fisher-Yates).
    for (int i = 0; i < f->psi; ++i) {
      std::uniform_int_distribution<int> pick(i, n - 1);
      std::swap(pool[i], pool[pick(rng)]);
    }
    f->trees.emplace_back(points, std::vector<int>(pool.begin(), pool.begin() + f->psi), height_limit, rng);
  }
  m.trees_ = std::move(f);
  return m;
}

std::vector<double> IsolationForestModel::scores(const std::vector<Eigen::Vector3d>& points) const {
  std::vector<double> out(points.size(), std::nan(""));
  if (empty()) return out;
  std::vector<int> finite;
  finite.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite()) finite.push_back(static_cast<int>(i));
  // Tree by tree (one tree stays in the cache), each point's sum in tree order.
  std::vector<double> sums(finite.size(), 0.0);
  for (const Tree& tree : trees_->trees) tree.add_path_lengths(points, finite, &sums);
  for (size_t j = 0; j < finite.size(); ++j) {
    const double eh = sums[j] / static_cast<double>(trees_->trees.size());
    out[static_cast<size_t>(finite[j])] = std::exp2(-eh / trees_->c_psi);
  }
  return out;
}

IsolationForestResult isolation_forest(const std::vector<Eigen::Vector3d>& points,
                                       const IsolationForestOptions& options) {
  IsolationForestResult r;
  const size_t n_all = points.size();
  r.keep.assign(n_all, 0);
  size_t n_finite = 0;
  for (size_t i = 0; i < n_all; ++i)
    if (points[i].allFinite()) {
      r.keep[i] = 1;
      ++n_finite;
    }
  r.removed = static_cast<int>(n_all - n_finite);
  const IsolationForestModel model = IsolationForestModel::fit(points, options);
  if (model.empty()) {
    r.scores.assign(n_all, std::nan(""));
    r.status = Status::skipped;
    return r;
  }
  r.scores = model.scores(points);
  for (size_t i = 0; i < n_all; ++i)
    if (r.keep[i] && r.scores[i] > options.threshold) {
      r.keep[i] = 0;
      ++r.removed;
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
