#include "activemap/hw/replay/timestamp_association.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace activemap::hw::replay {

// One-to-one association of two time-ordered lists, in order (no crossing pairs): the most
// pairs within max_dt, then the least total |dt|. TUM's associate.py (greedy, closest pair
// first) can drop frames in a cascade when the depth stream runs about half a frame off
// the colour stream (fr1: depth 12-17 ms before colour): taking the closer "later" depth
// for one colour frame steals the next one's. A dynamic programme over the colour frames
// with state = last depth index used; states whose last index is below every candidate of
// the current colour frame are equivalent for the rest and merged (few states remain).
std::vector<std::pair<size_t, size_t>> associate_in_order(const std::vector<double>& a,
                                                          const std::vector<double>& b,
                                                          double max_dt) {
  std::vector<size_t> ia(a.size()), ib(b.size());
  for (size_t i = 0; i < ia.size(); ++i) ia[i] = i;
  for (size_t j = 0; j < ib.size(); ++j) ib[j] = j;
  std::stable_sort(ia.begin(), ia.end(), [&](size_t x, size_t y) { return a[x] < a[y]; });
  std::stable_sort(ib.begin(), ib.end(), [&](size_t x, size_t y) { return b[x] < b[y]; });
  struct Node {
    size_t i, j;
    long parent;
  };
  struct State {
    long last_j;  // sorted depth index used last, -1 none
    int count;
    double cost;
    long node;  // -1 none
  };
  auto better = [](const State& x, const State& y) {
    return x.count != y.count ? x.count > y.count : x.cost < y.cost;
  };
  std::vector<Node> nodes;
  std::vector<State> states{{-1, 0, 0.0, -1}};
  size_t lo = 0;
  for (size_t si = 0; si < ia.size(); ++si) {
    const double t = a[ia[si]];
    while (lo < ib.size() && b[ib[lo]] < t - max_dt) ++lo;
    std::vector<size_t> cand;
    for (size_t sj = lo; sj < ib.size() && b[ib[sj]] <= t + max_dt; ++sj) cand.push_back(sj);
    if (cand.empty()) continue;
    // Merge the states below the first candidate.
    std::vector<State> next;
    std::optional<State> merged;
    for (const auto& s : states) {
      if (s.last_j < static_cast<long>(cand.front())) {
        if (!merged || better(s, *merged)) merged = s;
      } else {
        next.push_back(s);
      }
    }
    if (merged) {
      merged->last_j = static_cast<long>(cand.front()) - 1;
      next.push_back(*merged);
    }
    std::vector<State> grown = next;  // skipping this colour frame keeps every state
    for (size_t sj : cand) {
      std::optional<State> best;
      for (const auto& s : next)
        if (s.last_j < static_cast<long>(sj)) {
          State n{static_cast<long>(sj), s.count + 1, s.cost + std::abs(b[ib[sj]] - t), s.node};
          if (!best || better(n, *best)) best = n;
        }
      if (!best) continue;
      nodes.push_back({ia[si], ib[sj], best->node});
      best->node = static_cast<long>(nodes.size()) - 1;
      auto it = std::find_if(grown.begin(), grown.end(),
                             [&](const State& s) { return s.last_j == best->last_j; });
      if (it == grown.end())
        grown.push_back(*best);
      else if (better(*best, *it))
        *it = *best;
    }
    states = std::move(grown);
  }
  const State* best = nullptr;
  for (const auto& s : states)
    if (!best || better(s, *best)) best = &s;
  std::vector<std::pair<size_t, size_t>> out;
  for (long n = best ? best->node : -1; n >= 0; n = nodes[static_cast<size_t>(n)].parent)
    out.emplace_back(nodes[static_cast<size_t>(n)].i, nodes[static_cast<size_t>(n)].j);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace activemap::hw::replay
