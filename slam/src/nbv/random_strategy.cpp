// `random`: the step's reachable candidates in a uniformly random order (seeded by the
// strategy seed and the step, so the same seed and candidates give the same views).
#include <random>

#include "strategies.hpp"

namespace activemap::slam::nbv::detail {
namespace {
class RandomStrategy final : public Strategy {
 public:
  explicit RandomStrategy(const StrategyOptions& o) : o_(o) {}
  std::string name() const override { return "random"; }
  bool uses_candidates() const override { return true; }
  StrategyStep propose(const StrategyContext& ctx) override {
    StrategyStep s;
    if (budget_spent(ctx, o_.max_steps, &s)) return s;
    const size_t n = ctx.candidates.size();
    std::vector<size_t> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = i;
    // Fisher-Yates with an explicit draw (no std::shuffle: its draws are library-defined).
    std::mt19937_64 rng(o_.seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(ctx.step) + 1);
    for (size_t i = n; i > 1; --i) {
      const size_t j = static_cast<size_t>(rng() % i);
      std::swap(order[i - 1], order[j]);
    }
    for (size_t i : order) {
      ViewProposal p;
      p.T_world_camera = ctx.candidates[i];
      p.candidate = static_cast<int>(i);
      s.ranked.push_back(p);
    }
    if (s.ranked.empty()) s.why = "no candidate views";
    return s;
  }

 private:
  StrategyOptions o_;
};
}  // namespace

std::unique_ptr<Strategy> make_random_strategy(const StrategyOptions& o) { return std::make_unique<RandomStrategy>(o); }

}  // namespace activemap::slam::nbv::detail
